#pragma once
// Optimal configurations for a fixed point order: dynamic programming over the layered graph whose
// layer t holds the nodes of the t-th cluster of the order (docs/sequencer.md). A closed tour runs the DP
// once per node of its smallest cluster, so the cost is O(n · k³) for clusters of k nodes; the
// n · k² costs it reads are read once per decode, not once per start node, and kept by cluster
// pair for the next orders.
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "solvers/tour/tour_problem.hpp"

namespace robotour {

// The cheapest node choice for `order` (a permutation of the clusters, see check_cluster_order).
// Returns the tour with order as given, the chosen nodes and their cost (+inf if every choice
// uses a forbidden transfer).
Tour decode_nodes(const TourProblem& problem, const std::vector<int>& order);

// The same DP with the per-cluster node lists prepared once, for solvers that decode many orders.
// It caches the costs it reads, so the problem's costs must not change while it lives.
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
  // Costs between two clusters, cached by the pair: block (from, to) at store_[block_of_[key]]
  // holds from → to as [index in to][index in from]. block_start_[t] is the block of layers
  // t−1 → t of the order being decoded, block_start_[m] that of the closing m−1 → 0 (kNoBlock:
  // none, an open tour or one cluster). The cache is dropped when it passes kMaxCachedCosts
  // (16 MiB per decoder, one per GA island).
  static constexpr std::size_t kMaxCachedCosts = std::size_t{1} << 21;
  static constexpr std::size_t kNoBlock = static_cast<std::size_t>(-1);
  std::vector<double> store_;
  std::unordered_map<std::uint64_t, std::size_t> block_of_;
  std::vector<std::size_t> block_start_;
};

}  // namespace robotour
