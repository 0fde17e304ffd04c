// Dummy-node reduction of open paths and fixed starts to plain cycles, and the way back.
#include "solvers/tour/ga/ga_reduction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace robotour {

namespace {

// The dummy's transfers of the dense reduction below, listed in sparse costs: the original's
// pairs are copied, the dummy is listed to and from every node and joins every neighbour list
// (its transfers are the cheapest there are, as in a dense matrix), so memory stays O(listed + n).
void reduce_sparse(const TourProblem& original, ClosedReduction& r) {
  const SparseCosts& s = *original.sparse;
  const int n = s.n;
  std::vector<ListedCost> pairs;
  pairs.reserve(s.listed() + 2 * static_cast<std::size_t>(n));
  for (int a = 0; a < n; ++a)
    for (std::size_t i = s.row_start[static_cast<std::size_t>(a)]; i < s.row_start[static_cast<std::size_t>(a) + 1]; ++i)
      pairs.emplace_back(a, s.column[i], s.cost[i]);
  const bool symmetric = original.symmetric();
  const double bonus = 2.0 * (n + 1) * std::max(s.largest, 1.0) + 1.0;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int v = 0; v < n; ++v) {
    const bool is_start = original.start_cluster >= 0 && original.cluster_of(v) == original.start_cluster;
    if (original.start_cluster < 0) {
      pairs.emplace_back(n, v, 0.0), pairs.emplace_back(v, n, 0.0);
    } else if (symmetric) {
      pairs.emplace_back(n, v, is_start ? -bonus : 0.0), pairs.emplace_back(v, n, is_start ? -bonus : 0.0);
    } else {
      pairs.emplace_back(n, v, is_start ? 0.0 : kInf), pairs.emplace_back(v, n, 0.0);
    }
  }
  // The bonus edges are costs of the reduced problem like any other (as in a dense matrix).
  double largest = s.largest;
  if (original.start_cluster >= 0 && symmetric) r.offset = bonus, largest = std::max(largest, bonus);
  std::vector<std::vector<int>> neighbours = s.neighbours;
  for (auto& row : neighbours) row.push_back(n);
  std::vector<int> all(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) all[static_cast<std::size_t>(v)] = v;
  neighbours.push_back(std::move(all));
  r.closed.sparse = std::make_shared<const SparseCosts>(
      make_sparse_costs(n + 1, std::move(pairs), s.unlisted, std::move(neighbours), largest, s.symmetric));
}

}  // namespace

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
  c.cluster.resize(static_cast<std::size_t>(n + 1));
  for (int v = 0; v < n; ++v) c.cluster[static_cast<std::size_t>(v)] = original.cluster_of(v);
  c.cluster[static_cast<std::size_t>(n)] = m;
  if (original.sparse) {
    reduce_sparse(original, r);
    return r;
  }
  c.cost = Eigen::MatrixXd::Zero(n + 1, n + 1);
  c.cost.topLeftCorner(n, n) = original.cost;
  if (original.start_cluster >= 0) {
    const bool symmetric = original.symmetric();
    const double largest = original.largest_finite();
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
