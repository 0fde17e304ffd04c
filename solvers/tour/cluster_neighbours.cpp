// Cheapest-node-pair ranking of clusters, over all clusters (dense) or the listed partners (sparse).
#include "solvers/tour/cluster_neighbours.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

namespace robotour {

std::vector<int> cluster_neighbour_lists(const TourProblem& p, const std::vector<std::vector<int>>& members, int k) {
  const int m = static_cast<int>(members.size());
  if (k < 0 || (m > 0 && k > m - 1)) throw std::invalid_argument("cluster_neighbour_lists: need 0 ≤ k < clusters");
  const auto link = [&](int a, int b) {
    double best = std::numeric_limits<double>::infinity();
    for (int u : members[static_cast<std::size_t>(a)])
      for (int v : members[static_cast<std::size_t>(b)]) best = std::min({best, p.at(u, v), p.at(v, u)});
    return best;
  };
  std::vector<int> lists(static_cast<std::size_t>(m) * static_cast<std::size_t>(k));
  std::vector<std::pair<double, int>> by_cost;
  std::vector<int> candidates;
  std::vector<char> seen(static_cast<std::size_t>(m), 0);
  for (int a = 0; a < m; ++a) {
    by_cost.clear();
    candidates.clear();
    if (p.sparse) {
      for (int u : members[static_cast<std::size_t>(a)])
        for (int v : p.sparse->neighbours[static_cast<std::size_t>(u)]) {
          const int b = p.cluster_of(v);
          if (b != a && !seen[static_cast<std::size_t>(b)]) seen[static_cast<std::size_t>(b)] = 1, candidates.push_back(b);
        }
      for (int b = (a + 1) % m; static_cast<int>(candidates.size()) < k; b = (b + 1) % m)
        if (b != a && !seen[static_cast<std::size_t>(b)]) seen[static_cast<std::size_t>(b)] = 1, candidates.push_back(b);
      for (int b : candidates) seen[static_cast<std::size_t>(b)] = 0;
    } else {
      for (int b = 0; b < m; ++b)
        if (b != a) candidates.push_back(b);
    }
    for (int b : candidates) by_cost.emplace_back(link(a, b), b);
    std::partial_sort(by_cost.begin(), by_cost.begin() + k, by_cost.end());
    for (int t = 0; t < k; ++t)
      lists[static_cast<std::size_t>(a) * static_cast<std::size_t>(k) + static_cast<std::size_t>(t)] =
          by_cost[static_cast<std::size_t>(t)].second;
  }
  return lists;
}

}  // namespace robotour
