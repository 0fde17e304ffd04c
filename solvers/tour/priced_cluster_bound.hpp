#pragma once
// The priced bound of a sparse clustered problem (docs/lower_bounds.md, "Pricing the cluster
// graph's estimated pairs"): the cluster-level graph (tour_lower_bound.hpp) whose edge A–B costs
// the least over the two clusters' node pairs, where most node pairs are lower estimates. Round
// after round, the estimated node pairs that could still give an edge of the graph's 1-tree
// its cost are replaced by exact costs; every round's graph is still ≤ the true costs, so each
// round's value is a bound, and the largest counts.
#include "solvers/tour/tour_lower_bound.hpp"

namespace robotour {

// Each round prices at most this many node pairs per cluster pair, the cheapest estimates
// first: a cluster pair of two 32-configuration points has 1,024 node pairs, most of them above
// the least exact cost once a few are priced, and the next round asks again for the ones still
// below it. On the 100-point six-axis job the first round asked for 1,171 pairs with this cap
// and the rounds for 1,966 in all (bench/log/tsp.md, "The six-axis gap: bound or GA").
inline constexpr int kPricedPairsPerClusterPair = 32;

// `problem`: sparse, closed, symmetric, clustered (some cluster with two nodes or more), no fixed
// start, unlisted pairs priced by lower estimates. The first round is tour_lower_bound's bound to
// the bit, the last the same bound (node multipliers included) on the priced costs, and the
// rounds between them Held–Karp bounds of the priced cluster graph.
PricedBound priced_cluster_bound(const TourProblem& problem, const ExactCosts& exact, int max_rounds,
                                 const AscentSettings& settings, int exact_max_clusters);

}  // namespace robotour
