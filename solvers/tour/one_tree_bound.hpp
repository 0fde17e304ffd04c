#pragma once
// The Held–Karp lower bound of a symmetric TSP (docs/lower_bounds.md): minimum 1-trees under node
// penalties π, raised by subgradient optimisation. For every π, w(π) = (minimum 1-tree weight
// under the costs c(a, b) + π_a + π_b) − 2·Σπ is ≤ the cost of every Hamiltonian cycle, because
// a cycle is a 1-tree whose penalties sum to exactly 2·Σπ. The ascent only searches for a good π;
// whichever π it ends with, the reported value is w(π) computed on the COMPLETE graph.
//  - 1-tree: LKH's minimum 1-tree (a minimum spanning tree plus, at the leaf where it is largest,
//    the cheapest edge outside the tree): for a leaf l of a minimum spanning tree, the tree
//    without l is a minimum spanning tree of the other nodes and l's tree edge is its cheapest,
//    so this is a 1-tree with special node l, and the largest over the leaves is the best.
//  - ascent: LKH's rule (Helsgaun 2000, after Held–Wolfe–Crowder and Volgenant–Jonker):
//    π += T·(0.7·v + 0.3·v_previous) with v = degree − 2; periods of P iterations, T doubled
//    in the initial phase while w improves, then halved with P after every period. The
//    Held–Wolfe–Crowder step T = λ·(U − w)/|v|² needs an upper bound U; the bound is computed
//    before and apart from the GA, so the rule that needs none is used.
//  - sparse ascent: above `complete_ascent_max_nodes` nodes the 1-trees of the ascent are taken on
//    the candidate edges (plus the complete graph's minimum spanning tree at π = 0, so the edge
//    set is connected). That is not a lower bound by itself (a subgraph's trees weigh more); the
//    final w(best π) on the complete graph is, at O(n²) cost evaluations.
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace robotour {

struct BoundGraph {
  int n = 0;
  // Symmetric; for the bound to hold, ≤ the true cost of every pair (+inf: no such edge).
  std::function<double(int, int)> cost;
  // Optional: per node, the edges the sparse ascent uses (either direction; any order).
  std::vector<std::vector<int>> candidates;
  // Optional: a cheaper value ≤ cost(a, b). Prim on the complete graph skips cost(a, b) where
  // this value already fails to improve a key (rounding is monotone, so the cost would fail
  // too): the same trees, bit for bit, with fewer cost evaluations.
  std::function<double(int, int)> floor;
};

struct AscentSettings {
  // An iteration is one minimum 1-tree: O(n²) cost evaluations on the complete graph.
  int max_iterations = 1000;
  // LKH's initial period is n / 2 (at least 100). Capped at 100: on pcb1173 and pr2392 that
  // gives the same bound (within 0.4 %) in a fifth to a tenth of the iterations, so the ascent
  // ends by its own rule long before max_iterations (bench/log/tsp.md, "lower bounds and the
  // certified gap").
  int max_initial_period = 100;
  // Above this many nodes the ascent runs on the candidate edges (the final value never does).
  int complete_ascent_max_nodes = 400;
  // Candidates per node when the graph gives none (the nearest by cost): LKH's default of 5
  // α-nearest is comparable to 10 nearest by cost.
  int candidates = 10;
  // Clustered symmetric problems: rounds of the node-multiplier ascent (tour_lower_bound.cpp,
  // docs/lower_bounds.md "Clusters, one node in and out"), each a cluster graph and its 1-tree
  // bound; 0 = the cluster graph alone.
  int cluster_rounds = 100;
};

struct OneTreeBound {
  // ≤ the cost of every Hamiltonian cycle (+inf: the finite edges do not connect the nodes, so
  // none exists; −inf below 3 nodes).
  double value = -std::numeric_limits<double>::infinity();
  int iterations = 0;      // 1-trees of the ascent
  bool is_tour = false;    // the best 1-tree is a Hamiltonian cycle: the value is its cost, optimal
};

// The minimum 1-tree behind a bound's value: its node penalties π and its edges (node pairs).
// Callers that refine the graph from the tree (the node multipliers of tour_lower_bound.cpp) ask
// for it; it costs one more complete-graph 1-tree.
struct OneTreeWitness {
  std::vector<double> penalties;
  std::vector<std::pair<int, int>> edges;
  // The complete-graph 1-tree at the ascent's best penalties, where π = 0 or the start gave the
  // value instead (else the same as above): where the ascent was heading, e.g. which estimated
  // pairs hold it back (priced_lower_bound.cpp).
  std::vector<double> ascent_penalties;
  std::vector<std::pair<int, int>> ascent_edges;
};

// Throws std::invalid_argument for n < 0, a missing cost function or a start of the wrong size.
// `witness` (optional) receives the 1-tree of the value when that is finite. `start` (optional):
// the ascent's first penalties instead of π = 0, e.g. those of a bound on a graph that differs
// in a few costs (priced_lower_bound.cpp); any π gives a bound.
OneTreeBound held_karp_bound(const BoundGraph& graph, const AscentSettings& settings = {},
                             OneTreeWitness* witness = nullptr, const std::vector<double>* start = nullptr);

}  // namespace robotour
