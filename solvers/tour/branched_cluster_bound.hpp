#pragma once
// A bound on a symmetric clustered problem that branches on the configurations of its points
// (docs/lower_bounds.md, "Branching on the configurations"). The cluster graph (the least cost
// over two clusters' node pairs) lets a tour enter a point by one configuration and leave it by
// another; where its 1-tree does that at point A, A's configurations are split in two, one part
// holding the configuration of each of the two edges, and each part is bounded on its own. Every
// tour visits one configuration per point, so it lies in exactly one leaf of the split tree, and
// the least bound over the open leaves is a bound on every tour. The search expands the open
// leaf of least bound first, so that least bound only rises, and stops at a work limit.
#include <limits>

#include "solvers/tour/one_tree_bound.hpp"
#include "solvers/tour/tour_problem.hpp"

namespace robotour {

// Work of one search, in node-pair reads and 1-tree edge evaluations (about 4 s on the shared
// 2-core machine). More work gains less and less: on a 50-point six-axis sub-instance 3.7616,
// 3.8095, 3.8385 at 10⁸, 10⁹, 4·10⁹ (bench/log/tsp.md, "Branching on the configurations").
inline constexpr double kBranchedBoundWork = 4e9;
// The costs are cached as floats rounded down: 120 MB at this many node pairs.
inline constexpr double kBranchedBoundMaxPairs = 3e7;

struct BranchedBound {
  // ≤ the cost of every tour (−inf: not computed, e.g. one node per cluster or too many pairs).
  double value = -std::numeric_limits<double>::infinity();
  double root = -std::numeric_limits<double>::infinity();  // the unsplit cluster graph's bound
  int expanded = 0;    // leaves split
  int iterations = 0;  // 1-trees of all ascents
  // The least open leaf had nothing left to split: its 1-tree is served by one configuration per
  // point (if that 1-tree is a tour, the value is the optimum), or, rarely, an edge still pays
  // where neither end can be split by the edge's own configurations.
  bool exhausted = false;
};

// `problem`: closed, no fixed start, symmetric costs, each ≤ the true cost of its pair (a sparse
// problem's unlisted pairs at their lower estimates); several nodes in some cluster. `work`: the
// search's limit (a test's small instances end long before it). Deterministic: one thread, ties
// broken by creation order.
BranchedBound branched_cluster_bound(const TourProblem& problem, const AscentSettings& settings = {},
                                     double work = kBranchedBoundWork);

}  // namespace robotour
