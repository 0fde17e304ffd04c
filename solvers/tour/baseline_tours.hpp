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

// Node-level joint-space travel Σ_k |q_i,k − q_j,k| between configurations.
Eigen::MatrixXd angular_travel_matrix(const std::vector<Eigen::Vector3d>& configs);

// Greedy nearest-neighbour cluster order from `first_cluster` (the start cluster when the problem
// fixes one): from the current node, go to the cheapest node of any unvisited cluster.
std::vector<int> nearest_neighbour_order(const TourProblem& problem, int first_cluster);

}  // namespace robotour
