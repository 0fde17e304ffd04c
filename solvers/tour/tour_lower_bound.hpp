#pragma once
// A certified lower bound on every tour of a sequencing problem (docs/lower_bounds.md), from the
// Held–Karp 1-tree bound (one_tree_bound.hpp) of a symmetric graph derived from it:
//  - open paths and fixed starts: the GA's dummy-node reduction (ga_reduction.hpp); its closed
//    problem's tours are the original's shifted by the reduction's offset, which is added back;
//  - clusters (IK branches × tool rotations): the cluster-level graph whose edge costs the least
//    over the two clusters' node pairs; any clustered tour costs at least its cluster order's
//    tour in that graph. Up to kNoonBeanMaxNodes nodes also the Noon–Bean transform (an
//    asymmetric TSP over the nodes that enters and leaves each cluster at one node), and the
//    larger bound counts; with symmetric costs also the cluster graph under node multipliers,
//    which forbid a cluster to enter by one node and leave by another (tour_lower_bound.cpp);
//  - asymmetric costs: the 2n-node transform (in-node i, out-node i', i–i' at −M, i' – j at
//    c(i, j), no in–in or out–out edge); every asymmetric tour maps to a Hamiltonian cycle of
//    cost (its cost − n·M), so the 1-tree bound + n·M is a bound for any M;
//  - up to kExactBoundClusters clusters with a cheap DP: the optimum itself (Held–Karp DP).
// The bound is only as valid as the costs: the problem must hold, for every pair, its cost or a
// value below it (the engine's bound problem: exact transfer times where solved, the velocity-
// limit bound elsewhere).
#include <limits>
#include <string>

#include "solvers/tour/one_tree_bound.hpp"
#include "solvers/tour/tour_problem.hpp"

namespace robotour {

inline constexpr int kExactBoundClusters = 12;

struct TourBound {
  // ≤ the cost of every tour (+inf: no finite tour exists; −inf: no bound was computed).
  double value = -std::numeric_limits<double>::infinity();
  // "exact" (DP optimum), "1-tree", "1-tree, 2n transform", "cluster 1-tree",
  // "cluster 1-tree, 2n transform", "cluster 1-tree, node multipliers", "Noon-Bean 1-tree, 2n
  // transform", or "none" (the cluster graph would cost too much).
  std::string method = "none";
  int iterations = 0;  // subgradient iterations
  int nodes = 0;       // nodes of the graph the 1-trees were built on
};

// At most this many node-pair costs are read to build a cluster-level graph (about 5 s at
// 10⁸); a larger clustered problem gets method "none".
inline constexpr double kClusterGraphMaxPairs = 1e8;
// The Noon–Bean bound's graph has twice the nodes; above this many its O(nodes²) evaluations
// (16·10⁷ at the limit, ~10 s) would outweigh the sequencing it measures.
inline constexpr int kNoonBeanMaxNodes = 4000;

// Up to `exact_max_clusters` clusters (and a cheap DP) the bound is the DP optimum; 0 = always
// the 1-tree bound (tests). Throws std::invalid_argument for an invalid problem.
TourBound tour_lower_bound(const TourProblem& problem, const AscentSettings& settings = {},
                           int exact_max_clusters = kExactBoundClusters);

}  // namespace robotour
