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
  link_a_.resize(2 * n), link_b_.resize(2 * n), link_.resize(2 * n), best_links_.resize(2 * n);
  rest_a_.resize(2 * n), rest_b_.resize(2 * n), n_rest_a_.resize(n), n_rest_b_.resize(n);
  pos_even_.assign(n, -1), pos_odd_.assign(n, -1), comp_.resize(n), member_next_.resize(n);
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

// Joins the subtours of link_ into one tour, smallest subtour first, each time by the cheapest
// exchange of an edge (x, x') of the subtour with an edge (y, y') outside it, for y among x's
// neighbours (every y when no neighbour lies outside). Returns the added length.
double EaxCrossover::merge_subtours() {
  // Label subtours; each keeps its members as a singly linked list (member_next_) so that merging
  // two subtours is a relabel of the smaller one plus a list splice.
  std::fill(comp_.begin(), comp_.end(), -1);
  comp_head_.clear();
  comp_tail_.clear();
  comp_size_.clear();
  for (int s = 0; s < n_; ++s) {
    if (comp_[u(s)] >= 0) continue;
    const int id = static_cast<int>(comp_size_.size());
    int prev = -1, cur = s, size = 0, last = -1;
    do {
      comp_[u(cur)] = id;
      if (last >= 0) member_next_[u(last)] = cur;
      last = cur;
      ++size;
      const int next = link_[2 * u(cur)] != prev ? link_[2 * u(cur)] : link_[2 * u(cur) + 1];
      prev = cur;
      cur = next;
    } while (cur != s);
    member_next_[u(last)] = -1;
    comp_head_.push_back(s);
    comp_tail_.push_back(last);
    comp_size_.push_back(size);
  }
  int n_comp = static_cast<int>(comp_size_.size());
  double added = 0.0;
  while (n_comp > 1) {
    int smallest = -1;
    for (int c = 0; c < static_cast<int>(comp_size_.size()); ++c)
      if (comp_size_[u(c)] > 0 && (smallest < 0 || comp_size_[u(c)] < comp_size_[u(smallest)])) smallest = c;
    double best = kInf;
    int bx = -1, bx2 = -1, by = -1, by2 = -1;
    const auto consider = [&](int x, int y) {
      for (int i = 0; i < 2; ++i) {
        const int x2 = link_[2 * u(x) + u(i)];
        for (int j = 0; j < 2; ++j) {
          const int y2 = link_[2 * u(y) + u(j)];
          const double delta = d(x, y) + d(x2, y2) - d(x, x2) - d(y, y2);
          if (delta < best) best = delta, bx = x, bx2 = x2, by = y, by2 = y2;
        }
      }
    };
    for (int x = comp_head_[u(smallest)]; x >= 0; x = member_next_[u(x)]) {
      const int* nb = tsp_.neighbours_of(x);
      for (int t = 0; t < tsp_.k; ++t)
        if (comp_[u(nb[t])] != smallest) consider(x, nb[t]);
    }
    if (bx < 0)
      for (int x = comp_head_[u(smallest)]; x >= 0; x = member_next_[u(x)])
        for (int y = 0; y < n_; ++y)
          if (comp_[u(y)] != smallest) consider(x, y);
    const auto relink = [&](int x, int from, int to) {
      int* l = &link_[2 * u(x)];
      if (l[0] == from) l[0] = to;
      else l[1] = to;
    };
    relink(bx, bx2, by), relink(bx2, bx, by2), relink(by, by2, bx), relink(by2, by, bx2);
    added += best;
    const int target = comp_[u(by)];
    for (int x = comp_head_[u(smallest)]; x >= 0; x = member_next_[u(x)]) comp_[u(x)] = target;
    member_next_[u(comp_tail_[u(target)])] = comp_head_[u(smallest)];
    comp_tail_[u(target)] = comp_tail_[u(smallest)];
    comp_size_[u(target)] += comp_size_[u(smallest)];
    comp_size_[u(smallest)] = 0;
    --n_comp;
  }
  return added;
}

double EaxCrossover::cross(const std::vector<int>& a, const std::vector<int>& b, int n_children, GaRng& rng,
                           std::vector<int>& child) {
  tour_to_links(a, link_a_);
  tour_to_links(b, link_b_);
  build_ab_cycles(rng);
  const int n_cycles = static_cast<int>(cycle_start_.size()) - 1;
  if (n_cycles == 0) return 0.0;
  std::vector<int> picks(u(n_cycles));
  for (int c = 0; c < n_cycles; ++c) picks[u(c)] = c;
  rng.shuffle(picks);
  const int tries = std::min(n_children, n_cycles);
  double best = kInf;
  for (int t = 0; t < tries; ++t) {
    link_ = link_a_;
    double delta = apply_cycle(picks[u(t)]);
    delta += merge_subtours();
    if (delta < best) {
      best = delta;
      best_links_ = link_;
    }
  }
  links_to_tour(best_links_, child);
  return best;
}

}  // namespace robotour
