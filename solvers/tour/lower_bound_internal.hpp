#pragma once
// What the lower bounds' files (tour_lower_bound.cpp, priced_lower_bound.cpp,
// priced_cluster_bound.cpp) share: when the bound is the DP optimum itself, the index cast of
// their vectors, and a pricing round. Not for other files.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

#include "solvers/tour/held_karp.hpp"
#include "solvers/tour/sparse_costs.hpp"
#include "solvers/tour/tour_lower_bound.hpp"
#include "solvers/tour/tour_problem.hpp"

namespace robotour::lower_bound_detail {

// The DP optimum is the bound when it costs fewer transitions than this (~0.1 s).
inline constexpr double kExactBoundWork = 2e7;

// Whether the bound is the DP optimum: up to three clusters always (the optimum is trivial),
// else up to `exact_max_clusters` (and the DP's own limit) when the DP is cheap.
inline bool exact_bound_is_cheap(const TourProblem& problem, int exact_max_clusters) {
  const int m = problem.n_clusters();
  return m <= 3 || (m <= std::min(exact_max_clusters, kHeldKarpMaxClusters) && held_karp_work(problem) <= kExactBoundWork);
}

inline std::size_t u(int i) { return static_cast<std::size_t>(i); }

// The listed pairs of `costs` as (from, to, cost) triples, the list a priced bound's rounds add
// their priced pairs to.
inline std::vector<ListedCost> listed_costs(const SparseCosts& costs) {
  std::vector<ListedCost> listed;
  listed.reserve(costs.listed());
  for (int a = 0; a < costs.n; ++a)
    for (std::size_t s = costs.row_start[u(a)]; s < costs.row_start[u(a) + 1]; ++s)
      listed.emplace_back(a, costs.column[s], costs.cost[s]);
  return listed;
}

// One pricing round of a priced bound: the exact costs of the node pairs `ask` (sorted, each
// once), counted in `priced` and added both ways to the listed costs and the neighbour lists (a
// pair without a path, priced NaN, stays an estimate). Returns whether any pair was added.
inline bool add_priced_pairs(const std::vector<std::pair<int, int>>& ask, const ExactCosts& exact,
                             std::vector<ListedCost>& listed, std::vector<std::vector<int>>& neighbours,
                             std::size_t& priced) {
  const std::vector<double> price = exact(ask);
  if (price.size() != ask.size()) throw std::invalid_argument("priced_lower_bound: one exact cost per pair asked for");
  priced += ask.size();
  bool changed = false;
  for (std::size_t k = 0; k < ask.size(); ++k) {
    if (std::isnan(price[k])) continue;
    const auto [a, b] = ask[k];
    listed.emplace_back(a, b, price[k]);
    listed.emplace_back(b, a, price[k]);
    neighbours[u(a)].push_back(b);
    neighbours[u(b)].push_back(a);
    changed = true;
  }
  return changed;
}

}  // namespace robotour::lower_bound_detail
