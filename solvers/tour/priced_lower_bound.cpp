// priced_lower_bound (tour_lower_bound.hpp): the Held–Karp bound of a sparse problem, its
// estimated pairs that could enter the 1-tree priced exactly round after round.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include "solvers/tour/forest_path_maximum.hpp"
#include "solvers/tour/lower_bound_internal.hpp"
#include "solvers/tour/one_tree_bound.hpp"
#include "solvers/tour/priced_cluster_bound.hpp"
#include "solvers/tour/sparse_costs.hpp"
#include "solvers/tour/tour_lower_bound.hpp"

namespace robotour {

namespace {

using lower_bound_detail::exact_bound_is_cheap;
using lower_bound_detail::add_priced_pairs;
using lower_bound_detail::listed_costs;
using lower_bound_detail::u;
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

PricedBound priced_lower_bound(const TourProblem& problem, const ExactCosts& exact, int max_rounds,
                               const AscentSettings& settings, int exact_max_clusters) {
  problem.validate();
  PricedBound out;
  const int m = problem.n_clusters();
  const bool dp = exact_bound_is_cheap(problem, exact_max_clusters);
  if (!exact || max_rounds <= 0 || dp || !problem.sparse || !problem.sparse->unlisted || !problem.closed ||
      problem.start_cluster >= 0 || !problem.symmetric()) {
    out.bound = tour_lower_bound(problem, settings, exact_max_clusters);
    out.rounds = 1;
    return out;
  }
  if (!problem.one_node_per_cluster()) return priced_cluster_bound(problem, exact, max_rounds, settings, exact_max_clusters);
  const SparseCosts& base = *problem.sparse;
  const int n = problem.n_nodes();
  std::vector<int> node_of(u(m));
  for (int v = 0; v < n; ++v) node_of[u(problem.cluster_of(v))] = v;
  std::vector<ListedCost> listed = listed_costs(base);
  std::vector<std::vector<int>> neighbours = base.neighbours;
  neighbours.resize(u(n));
  std::vector<double> penalties;  // the last round's, the next ascent's start
  out.bound.method = "1-tree";
  out.bound.nodes = m;
  for (int round = 0; round < max_rounds; ++round) {
    SparseCosts costs = make_sparse_costs(n, listed, base.unlisted, neighbours, base.largest, true);
    costs.unlisted_floor = base.unlisted_floor;
    BoundGraph g;
    g.n = m;
    g.cost = [&costs, &node_of](int a, int b) { return costs.at(node_of[u(a)], node_of[u(b)]); };
    if (costs.unlisted_floor)
      g.floor = [&costs, &node_of](int a, int b) { return costs.floor_at(node_of[u(a)], node_of[u(b)]); };
    g.candidates.resize(u(m));
    for (int v = 0; v < n; ++v)
      for (int w : neighbours[u(v)]) g.candidates[u(problem.cluster_of(v))].push_back(problem.cluster_of(w));
    OneTreeWitness tree;
    const OneTreeBound hk = held_karp_bound(g, settings, &tree, penalties.empty() ? nullptr : &penalties);
    ++out.rounds;
    out.bound.iterations += hk.iterations;
    const double previous = out.bound.value;
    out.bound.value = std::max(out.bound.value, hk.value);
    out.values.push_back(hk.value);
    if (!std::isfinite(hk.value)) break;  // no tour at all: nothing to price
    // Priced where the ascent was heading: the value may have come from π = 0 or the start,
    // whose trees the estimated pairs do not hold back.
    penalties = tree.ascent_penalties;
    std::vector<std::pair<int, int>> ask;
    for (const auto& [x, y] : tree.ascent_edges) {
      const int a = node_of[u(x)], b = node_of[u(y)];
      if (costs.slot(a, b) == SparseCosts::npos) ask.emplace_back(std::min(a, b), std::max(a, b));
    }
    if (ask.empty()) {
      out.settled = true;
      break;
    }
    if (round >= 2 && out.bound.value - previous < kPricedBoundLeastGain * std::abs(out.bound.value)) break;
    if (round + 1 == max_rounds) break;  // no round left to use their costs
    // Every estimated pair whose penalised estimate is below the largest penalised edge on the
    // path between its ends in the minimum spanning forest of the listed pairs alone: once they
    // are priced, no estimated pair can enter the minimum spanning tree at these penalties (a
    // pair at or above that edge closes a cycle it does not shorten), so the next round's tree
    // starts from exact pairs only.
    {
      std::vector<std::tuple<double, int, int>> listed_edges;
      for (int a = 0; a < n; ++a)
        for (std::size_t k = costs.row_start[u(a)]; k < costs.row_start[u(a) + 1]; ++k) {
          const int b = costs.column[k];
          const int x = problem.cluster_of(a), y = problem.cluster_of(b);
          if (x < y && costs.cost[k] < kInf) listed_edges.emplace_back(costs.cost[k] + penalties[u(x)] + penalties[u(y)], x, y);
        }
      for_each_forest_path_maximum(m, std::move(listed_edges), [&](int x, int w, double largest) {
        const double limit = largest - penalties[u(x)] - penalties[u(w)];
        if (g.floor && !(g.floor(x, w) < limit)) return;
        const int a = node_of[u(x)], b = node_of[u(w)];
        if (costs.slot(a, b) == SparseCosts::npos && g.cost(x, w) < limit) ask.emplace_back(std::min(a, b), std::max(a, b));
      });
    }
    std::sort(ask.begin(), ask.end());
    ask.erase(std::unique(ask.begin(), ask.end()), ask.end());
    // No pair added: the same graph again, the same bound.
    if (!add_priced_pairs(ask, exact, listed, neighbours, out.priced)) break;
  }
  if (out.priced > 0) out.bound.method = "1-tree, pairs priced";
  return out;
}

}  // namespace robotour
