#pragma once
// The source paper's comparison tours (docs/sequencer.md): the matrices of minimum Euclidean distance in
// task space and minimum angular travel Σ|Δq| in joint space, which the engine sequences and then
// times on the transfer-time matrix; and the nearest-neighbour construction that seeds the GA.
#include <Eigen/Core>
#include <vector>

#include "solvers/tour/tour_problem.hpp"

namespace robotour {

// Cluster-level straight-line distances |p_i − p_j| between task points.
Eigen::MatrixXd euclidean_matrix(const std::vector<Eigen::Vector3d>& points);

// Node-level joint-space travel Σ_k |q_i,k − q_j,k| between configurations (Eigen vectors of
// one size, any number of joints).
template <class Config>
Eigen::MatrixXd angular_travel_matrix(const std::vector<Config>& configs) {
  const auto n = static_cast<Eigen::Index>(configs.size());
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j)
      d(i, j) = d(j, i) =
          (configs[static_cast<std::size_t>(i)] - configs[static_cast<std::size_t>(j)]).cwiseAbs().sum();
  return d;
}

// Greedy nearest-neighbour cluster order from `first_cluster` (the start cluster when the problem
// fixes one): from the current node, go to the cheapest node of any unvisited cluster.
std::vector<int> nearest_neighbour_order(const TourProblem& problem, int first_cluster);

}  // namespace robotour
