// 2-opt + Or-opt with neighbour lists and don't-look bits on an array tour.
#include "solvers/tour/local_search.hpp"

#include <utility>

namespace robotour {

LocalSearch::LocalSearch(const SymmetricTsp& tsp) : tsp_(tsp), n_(tsp.n) {
  tour_.resize(static_cast<std::size_t>(n_));
  pos_.resize(static_cast<std::size_t>(n_));
  queue_.resize(static_cast<std::size_t>(n_));
  queued_.resize(static_cast<std::size_t>(n_));
}

// Reverses the path from → … → to (following succ). Reversing the complementary path gives the
// same cycle, so the shorter of the two is reversed.
void LocalSearch::reverse_path(int from, int to) {
  int i = pos_[static_cast<std::size_t>(from)], j = pos_[static_cast<std::size_t>(to)];
  int len = (j - i + n_) % n_ + 1;
  if (2 * len > n_) {
    const int old_i = i;
    i = next_pos(j);
    j = prev_pos(old_i);
    len = n_ - len;
  }
  for (int s = 0; s < len / 2; ++s) {
    const int a = tour_[static_cast<std::size_t>(i)], b = tour_[static_cast<std::size_t>(j)];
    tour_[static_cast<std::size_t>(i)] = b;
    tour_[static_cast<std::size_t>(j)] = a;
    pos_[static_cast<std::size_t>(b)] = i;
    pos_[static_cast<std::size_t>(a)] = j;
    i = next_pos(i);
    j = prev_pos(j);
  }
}

// Replaces edges {x1,x2}, {y1,y2} by {x1,y1}, {x2,y2}; x2 follows x1 and y2 follows y1 in one
// common direction (either orientation of the array).
void LocalSearch::exchange(int x1, int x2, int y1, int y2) {
  if (succ(x1) == x2) reverse_path(x2, y1);
  else reverse_path(x1, y2);
}

// Moves the segment s1 → … → s2 between c and dn = succ(c) as three sequential exchanges:
// giving c, s2 … s1, dn, then (keep_orientation) c, s1 … s2, dn.
void LocalSearch::move_segment(int s1, int s2, int c, int dn, bool keep_orientation) {
  const int p = pred(s1), nx = succ(s2);
  exchange(p, s1, c, dn);   // edges (p,c), (s1,dn)
  exchange(p, c, nx, s2);   // edges (p,nx), (c,s2)
  if (keep_orientation && s1 != s2) exchange(c, s2, s1, dn);
}

void LocalSearch::activate(int v) {
  if (queued_[static_cast<std::size_t>(v)]) return;
  queued_[static_cast<std::size_t>(v)] = 1;
  queue_[(head_ + size_) % static_cast<std::size_t>(n_)] = v;
  ++size_;
}

double LocalSearch::try_two_opt(int a) {
  const int* nb = tsp_.neighbours_of(a);
  for (int dir = 0; dir < 2; ++dir) {
    const int b = dir == 0 ? succ(a) : pred(a);
    const double dab = d(a, b);
    for (int t = 0; t < tsp_.k; ++t) {
      const int c = nb[t];
      const double g1 = dab - d(a, c);
      if (g1 <= tsp_.epsilon) break;
      const int dn = dir == 0 ? succ(c) : pred(c);
      if (c == b || dn == a) continue;
      const double gain = g1 + d(c, dn) - d(b, dn);
      if (gain <= tsp_.epsilon) continue;
      if (dir == 0) exchange(a, b, c, dn);
      else exchange(b, a, dn, c);
      activate(a), activate(b), activate(c), activate(dn);
      return gain;
    }
  }
  return 0.0;
}

double LocalSearch::try_or_opt(int a) {
  for (int len = 1; len <= 3 && len + 2 < n_; ++len) {
    for (int side = 0; side < (len == 1 ? 1 : 2); ++side) {
      // The segment either starts (side 0) or ends (side 1) at a.
      int s1 = a, s2 = a;
      for (int t = 1; t < len; ++t) {
        if (side == 0) s2 = succ(s2);
        else s1 = pred(s1);
      }
      const int mid = len == 3 ? succ(s1) : s1;
      const int p = pred(s1), nx = succ(s2);
      const double removal = d(p, s1) + d(s2, nx) - d(p, nx);
      if (removal <= tsp_.epsilon) continue;
      const auto inside = [&](int v) { return v == s1 || v == s2 || v == mid; };
      for (int end = 0; end < (len == 1 ? 1 : 2); ++end) {
        const int e = end == 0 ? s1 : s2;
        const int* nb = tsp_.neighbours_of(e);
        for (int t = 0; t < tsp_.k; ++t) {
          const int c = nb[t];
          if (d(e, c) >= removal - tsp_.epsilon) break;
          if (inside(c)) continue;
          for (int where = 0; where < 2; ++where) {
            // Insert between (lo, hi) = (c, succ c) or (pred c, c) with e next to c.
            const int lo = where == 0 ? c : pred(c);
            const int hi = where == 0 ? succ(c) : c;
            if (inside(lo) || inside(hi)) continue;
            // e next to lo means e is the segment's head in the lo → hi direction.
            const bool head_is_s1 = (where == 0) == (e == s1);
            const int first = head_is_s1 ? s1 : s2, last = head_is_s1 ? s2 : s1;
            const double insertion = d(lo, first) + d(last, hi) - d(lo, hi);
            const double gain = removal - insertion;
            if (gain <= tsp_.epsilon) continue;
            move_segment(s1, s2, lo, hi, head_is_s1);
            activate(p), activate(nx), activate(s1), activate(s2), activate(lo), activate(hi);
            return gain;
          }
        }
      }
    }
  }
  return 0.0;
}

double LocalSearch::optimize(std::vector<int>& tour) {
  if (n_ < 5) return 0.0;  // every cycle of ≤ 4 nodes is 2-opt optimal or trivially so
  tour_ = tour;
  for (int i = 0; i < n_; ++i) pos_[static_cast<std::size_t>(tour_[static_cast<std::size_t>(i)])] = i;
  double total = 0.0;
  // Don't-look bits only re-activate the ends of changed edges, so a pass can end with improving
  // moves left at nodes it never revisited; passes over all nodes repeat until one finds nothing.
  double pass_gain;
  do {
    pass_gain = 0.0;
    head_ = size_ = 0;
    std::fill(queued_.begin(), queued_.end(), 0);
    for (int v : tour_) activate(v);
    while (size_ > 0) {
      const int a = queue_[head_];
      head_ = (head_ + 1) % static_cast<std::size_t>(n_);
      --size_;
      queued_[static_cast<std::size_t>(a)] = 0;
      double gain = try_two_opt(a);
      if (gain <= 0.0) gain = try_or_opt(a);
      pass_gain += gain;
    }
    total += pass_gain;
  } while (pass_gain > 0.0);
  tour = tour_;
  return total;
}

}  // namespace robotour
