// EAX single-strategy crossover: AB-cycle decomposition, child assembly, subtour merging.
#include "solvers/tour/ga/ga_eax.hpp"

#include <algorithm>
#include <limits>

namespace robotour {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
std::size_t u(int i) { return static_cast<std::size_t>(i); }  // index of a node / position

// Adjacency of a tour: links[2v], links[2v+1] = predecessor and successor of v.
void tour_to_links(const std::vector<int>& tour, std::vector<int>& links) {
  const std::size_t n = tour.size();
  for (std::size_t i = 0; i < n; ++i) {
    const int v = tour[i];
    links[2 * u(v)] = tour[(i + n - 1) % n];
    links[2 * u(v) + 1] = tour[(i + 1) % n];
  }
}
}  // namespace

EaxCrossover::EaxCrossover(const SymmetricTsp& tsp) : tsp_(tsp), n_(tsp.n) {
  const std::size_t n = u(n_);
  link_a_.resize(2 * n), link_b_.resize(2 * n), link_.resize(2 * n);
  rest_a_.resize(2 * n), rest_b_.resize(2 * n), n_rest_a_.resize(n), n_rest_b_.resize(n);
  pos_even_.assign(n, -1), pos_odd_.assign(n, -1), comp_.assign(n, -1), member_next_.resize(n), pos_a_.resize(n);
}

void EaxCrossover::links_to_tour(const std::vector<int>& links, std::vector<int>& tour) const {
  tour.resize(u(n_));
  int prev = -1, cur = 0;
  for (int i = 0; i < n_; ++i) {
    tour[u(i)] = cur;
    const int next = links[2 * u(cur)] != prev ? links[2 * u(cur)] : links[2 * u(cur) + 1];
    prev = cur;
    cur = next;
  }
}

// Random decomposition of (A ∪ B) \ (A ∩ B) into AB-cycles: walk alternately along unused A- and
// B-edges; whenever the walk returns to a node at the same parity, the loop is an AB-cycle.
void EaxCrossover::build_ab_cycles(GaRng& rng) {
  cycle_nodes_.clear();
  cycle_start_.assign(1, 0);
  candidates_.clear();
  for (int v = 0; v < n_; ++v) {
    n_rest_a_[u(v)] = n_rest_b_[u(v)] = 0;
    const int b0 = link_b_[2 * u(v)], b1 = link_b_[2 * u(v) + 1];
    const int a0 = link_a_[2 * u(v)], a1 = link_a_[2 * u(v) + 1];
    for (int a : {a0, a1})
      if (a != b0 && a != b1) rest_a_[2 * u(v) + u(n_rest_a_[u(v)]++)] = a;
    for (int b : {b0, b1})
      if (b != a0 && b != a1) rest_b_[2 * u(v) + u(n_rest_b_[u(v)]++)] = b;
    if (n_rest_a_[u(v)] > 0) candidates_.push_back(v);
  }
  const auto take = [&](std::vector<int>& rest, std::vector<int>& count, int v) {
    const int k = count[u(v)];
    const int pick = k == 1 ? 0 : rng.below(k);
    const int w = rest[2 * u(v) + u(pick)];
    rest[2 * u(v) + u(pick)] = rest[2 * u(v) + u(k - 1)];
    --count[u(v)];
    // The same edge, seen from w.
    const int kw = count[u(w)];
    for (int i = 0; i < kw; ++i)
      if (rest[2 * u(w) + u(i)] == v) {
        rest[2 * u(w) + u(i)] = rest[2 * u(w) + u(kw - 1)];
        --count[u(w)];
        break;
      }
    return w;
  };
  while (!candidates_.empty()) {
    const int ci = rng.below(static_cast<int>(candidates_.size()));
    const int start = candidates_[u(ci)];
    if (n_rest_a_[u(start)] == 0) {
      candidates_[u(ci)] = candidates_.back();
      candidates_.pop_back();
      continue;
    }
    path_.assign(1, start);
    pos_even_[u(start)] = 0;
    while (true) {
      const int k = static_cast<int>(path_.size()) - 1;
      const int cur = path_.back();
      if (k == 0 && n_rest_a_[u(cur)] == 0) {
        pos_even_[u(cur)] = -1;
        break;
      }
      const int w = k % 2 == 0 ? take(rest_a_, n_rest_a_, cur) : take(rest_b_, n_rest_b_, cur);
      const int pos = k + 1;
      std::vector<int>& seen = pos % 2 == 0 ? pos_even_ : pos_odd_;
      if (seen[u(w)] < 0) {
        seen[u(w)] = pos;
        path_.push_back(w);
        continue;
      }
      // Closed an AB-cycle path_[i..k] + w (= path_[i]); store it starting with an A-edge.
      const int i = seen[u(w)];
      const int first = i % 2 == 0 ? i : i + 1;
      const int len = pos - i;
      for (int t = 0; t < len; ++t) cycle_nodes_.push_back(path_[u(i + (first - i + t) % len)]);
      cycle_start_.push_back(static_cast<int>(cycle_nodes_.size()));
      for (int t = i + 1; t <= k; ++t) (t % 2 == 0 ? pos_even_ : pos_odd_)[u(path_[u(t)])] = -1;
      path_.resize(u(i + 1));
    }
  }
}

// link_ = A with cycle's A-edges removed and B-edges added; returns the change in length.
double EaxCrossover::apply_cycle(int c) {
  const int begin = cycle_start_[u(c)], end = cycle_start_[u(c) + 1];
  const int len = end - begin;
  double delta = 0.0;
  const auto node = [&](int j) { return cycle_nodes_[u(begin + (j % len))]; };
  const auto drop = [&](int x, int y) {
    int* l = &link_[2 * u(x)];
    if (l[0] == y) l[0] = -1;
    else l[1] = -1;
  };
  const auto add = [&](int x, int y) {
    int* l = &link_[2 * u(x)];
    if (l[0] == -1) l[0] = y;
    else l[1] = y;
  };
  for (int j = 0; j < len; ++j) touched_.push_back(node(j));
  for (int j = 0; j < len; j += 2) {
    drop(node(j), node(j + 1)), drop(node(j + 1), node(j));
    delta -= d(node(j), node(j + 1));
  }
  for (int j = 1; j < len; j += 2) {
    add(node(j), node(j + 1)), add(node(j + 1), node(j));
    delta += d(node(j), node(j + 1));
  }
  return delta;
}

// Labels the subtours of link_ without walking the whole tour: the cycle's A-edges cut A (an array
// tour) into segments of consecutive positions, and each subtour is a chain of whole segments
// joined by the cycle's B-edges, so the subtours and their sizes come from the segment ends alone.
// Only the nodes of subtours other than the largest are labelled and listed (comp_, labelled_);
// every unlabelled node belongs to the largest. Cost O(r log r + size of the small subtours) for
// r cut edges, not O(n): at 10⁴ cities this is what makes a child cheap.
int EaxCrossover::label_subtours(int c) {
  const int begin = cycle_start_[u(c)], end = cycle_start_[u(c) + 1];
  const std::vector<int>& a = *tour_a_;
  cuts_.clear();
  for (int j = begin; j < end; j += 2) {
    const int px = pos_a_[u(cycle_nodes_[u(j)])], py = pos_a_[u(cycle_nodes_[u(j + 1 < end ? j + 1 : begin)])];
    cuts_.push_back(py == (px + 1) % n_ ? px : py);  // the edge between positions t and t+1
  }
  std::sort(cuts_.begin(), cuts_.end());
  const int r = static_cast<int>(cuts_.size());
  const auto lo = [&](int k) { return (cuts_[u(k)] + 1) % n_; };
  const auto hi = [&](int k) { return cuts_[u((k + 1) % r)]; };
  const auto length = [&](int k) { return (hi(k) - lo(k) + n_) % n_ + 1; };
  const auto segment_of = [&](int node) {
    const int p = pos_a_[u(node)];
    const int i = static_cast<int>(std::lower_bound(cuts_.begin(), cuts_.end(), p) - cuts_.begin());
    return i == 0 || i == r ? r - 1 : i - 1;
  };
  seg_comp_.assign(u(r), -1);
  comp_size_.clear();
  for (int s0 = 0; s0 < r; ++s0) {
    if (seg_comp_[u(s0)] >= 0) continue;
    const int id = static_cast<int>(comp_size_.size());
    comp_size_.push_back(0);
    int s = s0, enter = a[u(lo(s0))], prev = -1;
    while (true) {
      seg_comp_[u(s)] = id;
      const int len = length(s);
      comp_size_[u(id)] += len;
      int exit = enter, next;
      if (len == 1) {
        next = link_[2 * u(exit)] != prev ? link_[2 * u(exit)] : link_[2 * u(exit) + 1];
      } else {
        const bool at_lo = enter == a[u(lo(s))];
        exit = a[u(at_lo ? hi(s) : lo(s))];
        const int inner = a[u(at_lo ? (hi(s) - 1 + n_) % n_ : (lo(s) + 1) % n_)];
        next = link_[2 * u(exit)] != inner ? link_[2 * u(exit)] : link_[2 * u(exit) + 1];
      }
      prev = exit;
      enter = next;
      s = segment_of(next);
      if (seg_comp_[u(s)] >= 0) break;
    }
  }
  const int n_comp = static_cast<int>(comp_size_.size());
  const int largest = static_cast<int>(std::max_element(comp_size_.begin(), comp_size_.end()) - comp_size_.begin());
  comp_head_.assign(u(n_comp), -1);
  comp_tail_.assign(u(n_comp), -1);
  for (int k = 0; k < r; ++k) {
    const int id = seg_comp_[u(k)];
    if (id == largest) continue;
    for (int p = lo(k), t = length(k); t > 0; --t, p = (p + 1) % n_) {
      const int v = a[u(p)];
      comp_[u(v)] = id;
      labelled_.push_back(v);
      member_next_[u(v)] = -1;
      if (comp_tail_[u(id)] >= 0) member_next_[u(comp_tail_[u(id)])] = v;
      else comp_head_[u(id)] = v;
      comp_tail_[u(id)] = v;
    }
  }
  return largest;
}

// Joins the subtours of link_ into one tour, smallest subtour first, each time by the cheapest
// exchange of an edge (x, x') of the subtour with an edge (y, y') outside it, for y among x's
// neighbours (their neighbours, then every y, when no neighbour lies outside). Returns the added
// length. The largest
// subtour is never the one merged away, so it needs no member list.
double EaxCrossover::merge_subtours(int c) {
  const int largest = label_subtours(c);
  const auto comp_of = [&](int v) { return comp_[u(v)] >= 0 ? comp_[u(v)] : largest; };
  int n_comp = static_cast<int>(comp_size_.size());
  double added = 0.0;
  while (n_comp > 1) {
    int smallest = -1;
    for (int k = 0; k < static_cast<int>(comp_size_.size()); ++k)
      if (k != largest && comp_size_[u(k)] > 0 && (smallest < 0 || comp_size_[u(k)] < comp_size_[u(smallest)])) smallest = k;
    double best = kInf;
    int bx = -1, bx2 = -1, by = -1, by2 = -1;
    // Each distance once: the planar form computes every d() from the coordinates, so x's two
    // link lengths are computed once per x (dx), not once per candidate y (a 10k-city profile
    // had this lambda at 25 % of the run).
    double dx[2] = {0.0, 0.0};
    const auto links_of = [&](int x) {
      dx[0] = d(x, link_[2 * u(x)]);
      dx[1] = d(x, link_[2 * u(x) + 1]);
    };
    const auto consider = [&](int x, int y) {
      const double dxy = d(x, y);
      const int y0 = link_[2 * u(y)], y1 = link_[2 * u(y) + 1];
      const double dy0 = d(y, y0), dy1 = d(y, y1);
      for (int i = 0; i < 2; ++i) {
        const int x2 = link_[2 * u(x) + u(i)];
        const double base = dxy - dx[i];
        const double delta0 = base + d(x2, y0) - dy0;
        if (delta0 < best) best = delta0, bx = x, bx2 = x2, by = y, by2 = y0;
        const double delta1 = base + d(x2, y1) - dy1;
        if (delta1 < best) best = delta1, bx = x, bx2 = x2, by = y, by2 = y1;
      }
    };
    for (int x = comp_head_[u(smallest)]; x >= 0; x = member_next_[u(x)]) {
      const int* nb = tsp_.neighbours_of(x);
      links_of(x);
      for (int t = 0; t < tsp_.k; ++t)
        if (comp_of(nb[t]) != smallest) consider(x, nb[t]);
    }
    // A subtour that holds all its nodes' neighbours (a tight group): try the neighbours'
    // neighbours before the O(n) scan of every node.
    if (bx < 0)
      for (int x = comp_head_[u(smallest)]; x >= 0; x = member_next_[u(x)]) {
        const int* nb = tsp_.neighbours_of(x);
        links_of(x);
        for (int t = 0; t < tsp_.k; ++t) {
          const int* nb2 = tsp_.neighbours_of(nb[t]);
          for (int t2 = 0; t2 < tsp_.k; ++t2)
            if (comp_of(nb2[t2]) != smallest) consider(x, nb2[t2]);
        }
      }
    if (bx < 0)
      for (int x = comp_head_[u(smallest)]; x >= 0; x = member_next_[u(x)]) {
        links_of(x);
        for (int y = 0; y < n_; ++y)
          if (comp_of(y) != smallest) consider(x, y);
      }
    const auto relink = [&](int x, int from, int to) {
      int* l = &link_[2 * u(x)];
      if (l[0] == from) l[0] = to;
      else l[1] = to;
      touched_.push_back(x);
    };
    relink(bx, bx2, by), relink(bx2, bx, by2), relink(by, by2, bx), relink(by2, by, bx2);
    added += best;
    const int target = comp_of(by);
    for (int x = comp_head_[u(smallest)]; x >= 0; x = member_next_[u(x)]) comp_[u(x)] = target == largest ? -1 : target;
    if (target != largest) {
      member_next_[u(comp_tail_[u(target)])] = comp_head_[u(smallest)];
      comp_tail_[u(target)] = comp_tail_[u(smallest)];
    }
    comp_size_[u(target)] += comp_size_[u(smallest)];
    comp_size_[u(smallest)] = 0;
    --n_comp;
  }
  for (int v : labelled_) comp_[u(v)] = -1;
  labelled_.clear();
  return added;
}

// Puts link_ back to A at every node the last child touched.
void EaxCrossover::undo_child() {
  for (int v : touched_) link_[2 * u(v)] = link_a_[2 * u(v)], link_[2 * u(v) + 1] = link_a_[2 * u(v) + 1];
  touched_.clear();
}

double EaxCrossover::cross(const std::vector<int>& a, const std::vector<int>& b, int n_children, GaRng& rng,
                           std::vector<int>& child) {
  tour_to_links(a, link_a_);
  tour_to_links(b, link_b_);
  tour_a_ = &a;
  for (int i = 0; i < n_; ++i) pos_a_[u(a[u(i)])] = i;
  build_ab_cycles(rng);
  const int n_cycles = static_cast<int>(cycle_start_.size()) - 1;
  if (n_cycles == 0) return 0.0;
  std::vector<int> picks(u(n_cycles));
  for (int c = 0; c < n_cycles; ++c) picks[u(c)] = c;
  rng.shuffle(picks);
  const int tries = std::min(n_children, n_cycles);
  double best = kInf;
  int best_cycle = -1;
  link_ = link_a_;
  touched_.clear();
  for (int t = 0; t < tries; ++t) {
    double delta = apply_cycle(picks[u(t)]);
    delta += merge_subtours(picks[u(t)]);
    undo_child();
    if (delta < best) {
      best = delta;
      best_cycle = picks[u(t)];
    }
  }
  // Rebuild the best child (the merge is deterministic, so this is the same tour).
  apply_cycle(best_cycle);
  merge_subtours(best_cycle);
  links_to_tour(link_, child);
  undo_child();
  return best;
}

}  // namespace robotour
