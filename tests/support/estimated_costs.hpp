#pragma once
// A sparse copy of a dense problem with most pairs priced by lower estimates, as a sparse job's
// bound problem is: shared by the lower-bound tests and the priced-bound benchmark.
#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

#include "solvers/tour/sparse_costs.hpp"
#include "solvers/tour/tour_problem.hpp"

namespace robotour::test_support {

// A sparse copy of a symmetric dense problem: each node's `listed` nearest partners at their
// cost (both ways), every other pair at `estimate` × its cost, floored by `floor` × its cost.
inline TourProblem with_estimates(const TourProblem& dense, int listed, double estimate, double floor) {
  const int n = dense.n_nodes();
  std::vector<ListedCost> pairs;
  for (int a = 0; a < n; ++a) {
    std::vector<std::pair<double, int>> row;
    for (int b = 0; b < n; ++b)
      if (b != a) row.emplace_back(dense.cost(a, b), b);
    std::sort(row.begin(), row.end());
    for (int k = 0; k < listed && k < n - 1; ++k) {
      pairs.emplace_back(a, row[k].second, row[k].first);
      pairs.emplace_back(row[k].second, a, row[k].first);
    }
  }
  const Eigen::MatrixXd cost = dense.cost;
  SparseCosts costs = make_sparse_costs(n, pairs, [cost, estimate](int a, int b) { return estimate * cost(a, b); }, {},
                                        cost.maxCoeff(), true);
  costs.unlisted_floor = [cost, floor](int a, int b) { return floor * cost(a, b); };
  TourProblem p;
  p.sparse = std::make_shared<const SparseCosts>(std::move(costs));
  return p;
}

}  // namespace robotour::test_support
