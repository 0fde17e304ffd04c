#pragma once
// Memetic local search on the symmetric working problem: 2-opt and Or-opt (segments of 1–3 nodes,
// inserted in either orientation) over neighbour lists, with a queue of active nodes (don't-look
// bits) and an array tour with position lookup. Asymmetric matrices reach it through the 2n-node
// embedding (ga_symmetric_tsp.hpp), where segment reversals are exact, so no move is ever priced
// with the wrong direction.
#include <vector>

#include "solvers/tour/ga/ga_symmetric_tsp.hpp"

namespace robotour {

class LocalSearch {
 public:
  explicit LocalSearch(const SymmetricTsp& tsp);
  // Improves `tour` (a permutation of the tsp's nodes) to a 2-opt + Or-opt local optimum and
  // returns the total gain (≥ 0). Deterministic.
  double optimize(std::vector<int>& tour);

 private:
  int succ(int v) const { return tour_[static_cast<std::size_t>(next_pos(pos_[static_cast<std::size_t>(v)]))]; }
  int pred(int v) const { return tour_[static_cast<std::size_t>(prev_pos(pos_[static_cast<std::size_t>(v)]))]; }
  int next_pos(int p) const { return p + 1 == n_ ? 0 : p + 1; }
  int prev_pos(int p) const { return p == 0 ? n_ - 1 : p - 1; }
  double d(int a, int b) const { return tsp_.dist(a, b); }

  void reverse_path(int from, int to);
  void exchange(int x1, int x2, int y1, int y2);
  void move_segment(int s1, int s2, int c, int dn, bool keep_orientation);
  void activate(int v);
  double try_two_opt(int a);
  double try_or_opt(int a);

  const SymmetricTsp& tsp_;
  int n_ = 0;
  std::vector<int> tour_, pos_, queue_;
  std::vector<char> queued_;
  std::size_t head_ = 0, size_ = 0;
};

}  // namespace robotour
