#pragma once
// Optimal configurations for a fixed point order: dynamic programming over the layered graph whose
// layer t holds the nodes of the t-th cluster of the order (docs/sequencer.md). A closed tour runs the DP
// once per node of its smallest cluster, so the cost is O(n · k³) for clusters of k nodes; the
// n · k² costs it reads are read once per decode, not once per start node.
#include <cstddef>
#include <vector>

#include "solvers/tour/tour_problem.hpp"

namespace robotour {

// The cheapest node choice for `order` (a permutation of the clusters, see check_cluster_order).
// Returns the tour with order as given, the chosen nodes and their cost (+inf if every choice
// uses a forbidden transfer).
Tour decode_nodes(const TourProblem& problem, const std::vector<int>& order);

// The same DP with the per-cluster node lists prepared once, for solvers that decode many orders.
class ClusterDecoder {
 public:
  explicit ClusterDecoder(const TourProblem& problem);
  // Writes the best node of every position of order[0..m) into nodes_out and returns the cost.
  double decode(const std::vector<int>& order, std::vector<int>& nodes_out);

 private:
  void read_layer_costs(const std::vector<int>& order, int shift);
  double layered_dp(const std::vector<int>& order, int shift, int start_index, std::vector<int>* nodes_out);

  const TourProblem& problem_;
  std::vector<std::vector<int>> nodes_of_;
  std::vector<double> best_, next_best_;   // DP values of the current and the next layer
  std::vector<std::vector<int>> parent_;   // parent_[t][i]: index in layer t−1 of node i's predecessor
  std::vector<int> candidate_;             // node choice of the current start node
  // Costs between consecutive layers of the order being decoded: block t (from block_start_[t])
  // holds layer t−1 → t as [index in t][index in t−1]; block m the closing layer m−1 → 0 as
  // [index in 0][index in m−1].
  std::vector<double> costs_;
  std::vector<std::size_t> block_start_;
};

}  // namespace robotour
