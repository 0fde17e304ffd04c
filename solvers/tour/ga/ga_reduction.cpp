// Dummy-node reduction of open paths and fixed starts to plain cycles, and the way back.
#include "solvers/tour/ga/ga_reduction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace robotour {

ClosedReduction reduce_to_closed(const TourProblem& original) {
  ClosedReduction r;
  if (original.closed) {
    r.closed = original;
    r.closed.start_cluster = -1;
    return r;
  }
  const int n = original.n_nodes();
  const int m = original.n_clusters();
  r.dummy_cluster = m;
  TourProblem& c = r.closed;
  c.closed = true;
  c.start_cluster = -1;
  c.cost = Eigen::MatrixXd::Zero(n + 1, n + 1);
  c.cost.topLeftCorner(n, n) = original.cost;
  c.cluster.resize(static_cast<std::size_t>(n + 1));
  for (int v = 0; v < n; ++v) c.cluster[static_cast<std::size_t>(v)] = original.cluster_of(v);
  c.cluster[static_cast<std::size_t>(n)] = m;
  if (original.start_cluster >= 0) {
    const bool symmetric = original.symmetric();
    double largest = 0.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (i != j && std::isfinite(original.cost(i, j))) largest = std::max(largest, std::abs(original.cost(i, j)));
    const double bonus = 2.0 * (n + 1) * std::max(largest, 1.0) + 1.0;
    for (int v = 0; v < n; ++v) {
      const bool is_start = original.cluster_of(v) == original.start_cluster;
      if (symmetric) {
        c.cost(n, v) = c.cost(v, n) = is_start ? -bonus : 0.0;
      } else {
        c.cost(n, v) = is_start ? 0.0 : std::numeric_limits<double>::infinity();
      }
    }
    if (symmetric) r.offset = bonus;
  }
  return r;
}

std::vector<int> original_order(const ClosedReduction& r, const TourProblem& original, const std::vector<int>& cycle) {
  std::vector<int> order;
  const int k = static_cast<int>(cycle.size());
  if (r.dummy_cluster < 0) {
    order = cycle;
    const int first = original.start_cluster >= 0 ? original.start_cluster : 0;
    const auto it = std::find(order.begin(), order.end(), first);
    if (it != order.end()) std::rotate(order.begin(), it, order.end());
    return order;
  }
  const int d = static_cast<int>(std::find(cycle.begin(), cycle.end(), r.dummy_cluster) - cycle.begin());
  // Read forwards from the dummy unless only the backward neighbour is the start (a symmetric
  // matrix: both directions are the same path).
  bool forward = true;
  if (original.start_cluster >= 0 && original.symmetric())
    forward = cycle[static_cast<std::size_t>((d + 1) % k)] == original.start_cluster;
  for (int t = 1; t < k; ++t) {
    const int idx = forward ? (d + t) % k : (d - t + k) % k;
    order.push_back(cycle[static_cast<std::size_t>(idx)]);
  }
  return order;
}

std::vector<int> reduced_cycle(const ClosedReduction& r, const std::vector<int>& order) {
  if (r.dummy_cluster < 0) return order;
  std::vector<int> cycle;
  cycle.reserve(order.size() + 1);
  cycle.push_back(r.dummy_cluster);
  cycle.insert(cycle.end(), order.begin(), order.end());
  return cycle;
}

}  // namespace robotour
