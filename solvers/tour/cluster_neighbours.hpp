#pragma once
// Cluster-level neighbour lists of a tour problem: for every cluster, the k clusters joined to it
// by the cheapest node pair in either direction (ties by cluster id). A dense problem ranks every
// other cluster; a sparse one (sparse_costs.hpp) ranks only the clusters of its nodes' listed
// partners, so the lists cost O(listed pairs) instead of O(n²).
#include <vector>

#include "solvers/tour/tour_problem.hpp"

namespace robotour {

// m × k row-major (k ≤ m − 1). A sparse cluster with fewer than k candidate clusters is padded
// with the next clusters by id (cyclically), ranked with the others by their cost.
std::vector<int> cluster_neighbour_lists(const TourProblem& problem, const std::vector<std::vector<int>>& members, int k);

}  // namespace robotour
