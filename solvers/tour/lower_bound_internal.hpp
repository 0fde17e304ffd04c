#pragma once
// What the lower bounds' files (tour_lower_bound.cpp, priced_lower_bound.cpp,
// priced_cluster_bound.cpp) share: when the bound is the DP optimum itself, and the index cast of
// their vectors. Not for other files.
#include <algorithm>
#include <cstddef>

#include "solvers/tour/held_karp.hpp"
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

}  // namespace robotour::lower_bound_detail
