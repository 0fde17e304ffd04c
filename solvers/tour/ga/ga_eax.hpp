#pragma once
// Edge assembly crossover (EAX, Nagata & Kobayashi), single-AB-cycle strategy ("EAX-1AB"/"Rand"):
// the union of two parent tours minus their common edges splits into AB-cycles (alternating edges
// of A and B); each child is A with one AB-cycle's A-edges replaced by its B-edges, and the
// subtours this creates are merged greedily by the cheapest 2-opt-style reconnection found over
// the neighbour lists. A child costs time in the size of its AB-cycle and of its small subtours
// (children are undone, not copied), not in n; only the parents' set-up is O(n). It works on the symmetric working problem (ga_symmetric_tsp.hpp).
#include <vector>

#include "solvers/tour/ga/ga_rng.hpp"
#include "solvers/tour/ga/ga_symmetric_tsp.hpp"

namespace robotour {

class EaxCrossover {
 public:
  explicit EaxCrossover(const SymmetricTsp& tsp);
  // Builds up to `n_children` children of receiver `a` and donor `b` and returns the change in
  // length of the best one (negative = better than a); the best child's tour goes to `child`.
  // Returns 0 with `child` untouched when the parents have no AB-cycle (identical tours).
  double cross(const std::vector<int>& a, const std::vector<int>& b, int n_children, GaRng& rng,
               std::vector<int>& child);

 private:
  void build_ab_cycles(GaRng& rng);
  double apply_cycle(int cycle);
  int label_subtours(int cycle);
  double merge_subtours(int cycle);
  void undo_child();
  void links_to_tour(const std::vector<int>& links, std::vector<int>& tour) const;
  double d(int x, int y) const { return tsp_.dist(x, y); }

  const SymmetricTsp& tsp_;
  int n_;
  std::vector<int> link_a_, link_b_, link_;     // adjacency: two neighbours per node
  std::vector<int> rest_a_, rest_b_;            // per node up to 2 unused non-common edges
  std::vector<int> n_rest_a_, n_rest_b_;
  std::vector<int> cycle_nodes_, cycle_start_;  // AB-cycles: nodes c0 c1 … ; edge (c_j, c_j+1) is A for even j
  std::vector<int> path_, pos_even_, pos_odd_, candidates_;
  std::vector<int> comp_, member_next_, comp_head_, comp_tail_, comp_size_;
  const std::vector<int>* tour_a_ = nullptr;     // receiver A as an array tour, and its positions
  std::vector<int> pos_a_, cuts_, seg_comp_;     // A's positions; cut positions; subtour of each segment
  std::vector<int> labelled_, touched_;          // nodes to reset in comp_ / link_ after a child
};

}  // namespace robotour
