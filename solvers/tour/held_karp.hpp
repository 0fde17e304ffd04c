#pragma once
// Exact sequencing by Held–Karp dynamic programming over (visited clusters, last node), aware of
// clusters (GTSP), open paths and fixed starts. Exponential: it exists to check the GA in tests and
// to solve tiny tasks outright.
#include <cstdint>

#include "solvers/tour/tour_problem.hpp"

namespace robotour {

// Work estimate (DP transitions) of held_karp on this problem; held_karp refuses more than
// kHeldKarpMaxWork or more than kHeldKarpMaxClusters clusters.
double held_karp_work(const TourProblem& problem);
inline constexpr double kHeldKarpMaxWork = 4e8;
inline constexpr int kHeldKarpMaxClusters = 20;

// The optimal tour (canonical rotation for closed tours; cost +inf when no finite tour exists).
// Throws std::invalid_argument when the problem is too big (see above) or invalid.
Tour held_karp(const TourProblem& problem);

}  // namespace robotour
