#pragma once
// Random (generalised) TSP instances shared by the sequencer tests: `clusters` clusters of 1 to
// `max_nodes` nodes, weights uniform in [1, 100), a fraction `forbidden_rate` of the transfers
// forbidden (+inf), symmetric or not.
#include <Eigen/Core>
#include <limits>
#include <random>

#include "solvers/tour/tour_problem.hpp"

namespace robotour::test_support {

inline TourProblem random_tour_problem(std::mt19937& rng, int clusters, int max_nodes, bool symmetric,
                                       double forbidden_rate) {
  std::uniform_int_distribution<int> size(1, max_nodes);
  std::uniform_real_distribution<double> weight(1.0, 100.0), coin(0.0, 1.0);
  TourProblem p;
  for (int c = 0; c < clusters; ++c)
    for (int k = size(rng); k > 0; --k) p.cluster.push_back(c);
  const int n = static_cast<int>(p.cluster.size());
  p.cost = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j || (symmetric && j < i)) continue;
      const double w = coin(rng) < forbidden_rate ? std::numeric_limits<double>::infinity() : weight(rng);
      p.cost(i, j) = w;
      if (symmetric) p.cost(j, i) = w;
    }
  return p;
}

}  // namespace robotour::test_support
