#pragma once
// Candidate successors of every configuration for the sparse transfer matrix (docs/sequencer.md):
// nearly every edge of a good tour joins near neighbours, so only these pairs are solved exactly.
//  1. pool: for configuration a, its `preselect` nearest configurations of other points in
//     scaled joint space (the caller scales q_j by 1 / q̇_max,j, so distance ≈ time at full
//     speed), plus every configuration of its `task_neighbours` nearest task points; built with a
//     k-d tree, never by looking at all n² pairs;
//  2. the caller prices the pool with a cheap estimate of the transfer time;
//  3. selection: the `successors` best by estimate, plus the best-estimated configuration of
//     each task neighbour, then closed under reversal (b → a whenever a → b).
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "solvers/tour/nearest_points.hpp"

namespace robotour {

struct CandidateOptions {
  int successors = 8;       // K
  int preselect = 24;       // joint-space neighbours priced per configuration (≥ K)
  int task_neighbours = 4;  // nearest task points whose best configuration always joins
};

struct CandidatePool {
  std::vector<std::vector<int>> nodes;        // per configuration: the configurations to price
  std::vector<std::vector<int>> task_points;  // per configuration: its nearest other task points
  std::size_t pairs() const;
};

// joint_scaled: point c is configuration c in scaled joint space (one coordinate per joint);
// point_of[c]: its task point; points: the task points. Throws std::invalid_argument for
// inconsistent sizes or K < 1.
CandidatePool candidate_pool(const NearestPoints& joint_scaled, const std::vector<int>& point_of,
                             const std::vector<Eigen::Vector3d>& points, const CandidateOptions& options);
template <class JointPoint>
CandidatePool candidate_pool(const std::vector<JointPoint>& joint_scaled, const std::vector<int>& point_of,
                             const std::vector<Eigen::Vector3d>& points, const CandidateOptions& options) {
  return candidate_pool(NearestPoints(joint_scaled), point_of, points, options);
}

// estimates[c][i] prices pool.nodes[c][i] (+inf: infeasible). The sorted, unique directed pairs.
std::vector<std::pair<int, int>> select_candidates(const CandidatePool& pool,
                                                   const std::vector<std::vector<double>>& estimates,
                                                   const std::vector<int>& point_of, const CandidateOptions& options);

}  // namespace robotour
