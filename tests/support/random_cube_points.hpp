#pragma once
// Points drawn uniformly from the cube [-1, 1]³, for the sparse matrix's building blocks
// (test_transfer_candidates, test_nearest_points, test_sparse_symmetric_tsp).
#include <Eigen/Core>

#include <cstddef>
#include <random>
#include <vector>

namespace robotour::test_support {

inline std::vector<Eigen::Vector3d> random_points(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> p(static_cast<std::size_t>(n));
  for (auto& x : p) x = {u(rng), u(rng), u(rng)};
  return p;
}

}  // namespace robotour::test_support
