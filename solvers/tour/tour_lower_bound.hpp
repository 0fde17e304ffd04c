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
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "solvers/tour/one_tree_bound.hpp"
#include "solvers/tour/tour_problem.hpp"

namespace robotour {

inline constexpr int kExactBoundClusters = 12;

struct TourBound {
  // ≤ the cost of every tour (+inf: no finite tour exists; −inf: no bound was computed).
  double value = -std::numeric_limits<double>::infinity();
  // "exact" (DP optimum), "1-tree", "1-tree, 2n transform", "cluster 1-tree",
  // "cluster 1-tree, 2n transform", "cluster 1-tree, node multipliers", "Noon-Bean 1-tree, 2n
  // transform", "1-tree, pairs priced", "cluster 1-tree, pairs priced", "cluster 1-tree,
  // configurations branched" or "cluster 1-tree, pairs priced, configurations branched"
  // (priced_lower_bound), or "none" (the cluster graph would cost too much).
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

// Exact costs on request for pairs a sparse problem prices by an estimate (its `unlisted`
// function): for each (a, b) asked for, a value with estimate ≤ value ≤ the true cost of a → b
// and of b → a (the problem is symmetric), or NaN where none is known (the estimate stays).
using ExactCosts = std::function<std::vector<double>(const std::vector<std::pair<int, int>>& pairs)>;

// The priced bound's rounds: each is a 1-tree bound, then the exact costs of the estimated pairs
// that could enter its 1-tree. From the third round on, a round that raises the bound by less
// than this fraction ends them (it would take many such rounds to matter).
inline constexpr double kPricedBoundLeastGain = 1e-4;

struct PricedBound {
  TourBound bound;          // the largest of the rounds' bounds
  int rounds = 0;           // 1-tree bounds computed
  std::size_t priced = 0;   // pairs whose exact cost was asked for
  bool settled = false;     // the last round's 1-tree took no estimated pair
  std::vector<double> values;  // each round's bound
  // Clustered problems: leaves split by the configuration branching after the rounds
  // (branched_cluster_bound.hpp), whose bound counts where it is the larger.
  int branched_leaves = 0;
};

// The Held–Karp bound of a sparse problem (closed, symmetric, no fixed start) whose unlisted
// pairs are lower estimates, with the estimates that could enter its
// 1-tree replaced by exact costs round after round (docs/lower_bounds.md, "Pricing the 1-tree's
// estimated pairs"): every round's graph is still ≤ the true costs, so each round's value is a
// bound, and the largest counts. Each round starts the ascent from the last one's penalties; the
// first is tour_lower_bound's bound to the bit. A clustered problem prices the node pairs behind
// its cluster graph instead (priced_cluster_bound.hpp). Any other problem, or an empty `exact`,
// gets tour_lower_bound. `max_rounds`: at most this many rounds (a job's sequence.bound_rounds,
// GaSettings::bound_rounds); 0 or 1 prices nothing.
PricedBound priced_lower_bound(const TourProblem& problem, const ExactCosts& exact, int max_rounds,
                               const AscentSettings& settings = {}, int exact_max_clusters = kExactBoundClusters);

}  // namespace robotour
