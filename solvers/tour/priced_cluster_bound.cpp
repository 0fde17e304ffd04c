// Pricing the estimated node pairs of a sparse clustered problem's cluster graph.
#include "solvers/tour/priced_cluster_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include "solvers/tour/branched_cluster_bound.hpp"
#include "solvers/tour/forest_path_maximum.hpp"
#include "solvers/tour/lower_bound_internal.hpp"
#include "solvers/tour/one_tree_bound.hpp"
#include "solvers/tour/sparse_costs.hpp"

namespace robotour {

namespace {

using lower_bound_detail::add_priced_pairs;
using lower_bound_detail::listed_costs;
using lower_bound_detail::u;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The cluster graph of the current costs: per cluster pair (A < B, both orders stored) the least
// cost over its node pairs (`all`) and over its listed node pairs only (`listed`).
struct ClusterGraph {
  int m = 0;
  std::vector<double> all, listed;
  double at(const std::vector<double>& d, int a, int b) const { return d[u(a) * u(m) + u(b)]; }
};

ClusterGraph cluster_graph(const TourProblem& problem, const SparseCosts& costs) {
  const int n = costs.n, m = problem.n_clusters();
  ClusterGraph g;
  g.m = m;
  g.all.assign(u(m) * u(m), kInf);
  g.listed.assign(u(m) * u(m), kInf);
  std::vector<int> stamp(u(n), -1);
  for (int a = 0; a < n; ++a) {
    const int ca = problem.cluster_of(a);
    for (std::size_t s = costs.row_start[u(a)]; s < costs.row_start[u(a) + 1]; ++s) {
      const int b = costs.column[s], cb = problem.cluster_of(b);
      stamp[u(b)] = a;
      if (ca == cb) continue;
      double& l = g.listed[u(ca) * u(m) + u(cb)];
      l = std::min(l, costs.cost[s]);
    }
    if (!costs.unlisted) continue;
    for (int b = 0; b < n; ++b) {
      const int cb = problem.cluster_of(b);
      if (cb == ca || stamp[u(b)] == a) continue;
      double& d = g.all[u(ca) * u(m) + u(cb)];
      // The floor is ≤ the estimate: where it does not improve the least cost, neither would it.
      if (costs.unlisted_floor && !(costs.unlisted_floor(a, b) < d)) continue;
      d = std::min(d, costs.unlisted(a, b));
    }
  }
  // Symmetric costs: either direction's least cost is the pair's.
  for (int x = 0; x < m; ++x)
    for (int y = x + 1; y < m; ++y) {
      const std::size_t xy = u(x) * u(m) + u(y), yx = u(y) * u(m) + u(x);
      g.listed[xy] = g.listed[yx] = std::min(g.listed[xy], g.listed[yx]);
      g.all[xy] = g.all[yx] = std::min({g.all[xy], g.all[yx], g.listed[xy]});
    }
  return g;
}

// Cluster pairs whose estimated node pairs could give the 1-tree at penalties π an edge below
// the listed costs: the 1-tree's own edges whose least cost is an estimate, and every pair
// whose penalised least cost is below both its listed cost and the largest penalised edge on the
// path between its clusters in the minimum spanning forest of the listed costs (a cost at or
// above that edge closes a cycle it does not shorten). Returns (A, B, limit) with A < B: the
// node pairs whose estimate is below `limit` are the ones to price.
std::vector<std::tuple<int, int, double>> clusters_to_price(const ClusterGraph& g, const std::vector<double>& pi,
                                                            const std::vector<std::pair<int, int>>& tree) {
  const int m = g.m;
  std::vector<std::tuple<int, int, double>> out;
  std::vector<char> taken(u(m) * u(m), 0);
  for (auto [x, y] : tree) {
    if (x > y) std::swap(x, y);
    const double listed = g.at(g.listed, x, y);
    if (g.at(g.all, x, y) < listed && !taken[u(x) * u(m) + u(y)]) {
      out.emplace_back(x, y, listed);
      taken[u(x) * u(m) + u(y)] = 1;
    }
  }
  std::vector<std::tuple<double, int, int>> edges;
  for (int x = 0; x < m; ++x)
    for (int y = x + 1; y < m; ++y)
      if (const double l = g.at(g.listed, x, y); l < kInf) edges.emplace_back(l + pi[u(x)] + pi[u(y)], x, y);
  for_each_forest_path_maximum(m, std::move(edges), [&](int x, int w, double largest) {
    if (taken[u(x) * u(m) + u(w)]) return;
    const double limit = std::min(largest - pi[u(x)] - pi[u(w)], g.at(g.listed, x, w));
    if (g.at(g.all, x, w) < limit) out.emplace_back(x, w, limit);
  });
  return out;
}

}  // namespace

PricedBound priced_cluster_bound(const TourProblem& problem, const ExactCosts& exact, int max_rounds,
                                 const AscentSettings& settings, int exact_max_clusters) {
  PricedBound out;
  out.bound = tour_lower_bound(problem, settings, exact_max_clusters);
  out.rounds = 1;
  out.values.push_back(out.bound.value);
  const SparseCosts& base = *problem.sparse;
  const int n = base.n, m = problem.n_clusters();
  if (!std::isfinite(out.bound.value) || static_cast<double>(n) * n > kClusterGraphMaxPairs || max_rounds <= 1)
    return out;
  const std::vector<std::vector<int>> members = problem.cluster_nodes();
  std::vector<ListedCost> listed = listed_costs(base);
  std::vector<std::vector<int>> neighbours = base.neighbours;
  neighbours.resize(u(n));
  const auto costs_now = [&] {
    SparseCosts c = make_sparse_costs(n, listed, base.unlisted, neighbours, base.largest, true);
    c.unlisted_floor = base.unlisted_floor;
    return c;
  };
  SparseCosts costs = costs_now();
  std::vector<double> penalties;  // the last round's, the next ascent's start
  double best_round = -kInf;       // the best of the rounds on priced costs
  for (int round = 1; round < max_rounds; ++round) {
    const ClusterGraph g = cluster_graph(problem, costs);
    const BoundGraph bg{m, [&g](int a, int b) { return g.at(g.all, a, b); }, {}, {}};
    OneTreeWitness tree;
    const OneTreeBound hk = held_karp_bound(bg, settings, &tree, penalties.empty() ? nullptr : &penalties);
    ++out.rounds;
    out.bound.iterations += hk.iterations;
    out.values.push_back(hk.value);
    const double previous = best_round;
    best_round = std::max(best_round, hk.value);
    if (!std::isfinite(hk.value)) break;
    penalties = tree.ascent_penalties;
    const auto to_price = clusters_to_price(g, penalties, tree.ascent_edges);
    if (to_price.empty()) {
      out.settled = true;
      break;
    }
    if (round >= 3 && best_round - previous < kPricedBoundLeastGain * std::abs(best_round)) break;
    if (round + 1 == max_rounds) break;  // no round left to use their costs
    std::vector<std::pair<int, int>> ask;
    std::vector<std::pair<double, std::pair<int, int>>> pairs;
    for (const auto& [x, y, limit] : to_price) {
      pairs.clear();
      for (int a : members[u(x)])
        for (int b : members[u(y)]) {
          if (costs.slot(a, b) != SparseCosts::npos || costs.slot(b, a) != SparseCosts::npos) continue;
          if (costs.unlisted_floor && !(costs.unlisted_floor(a, b) < limit)) continue;
          if (const double e = costs.unlisted(a, b); e < limit) pairs.push_back({e, {std::min(a, b), std::max(a, b)}});
        }
      const std::size_t keep = std::min<std::size_t>(pairs.size(), kPricedPairsPerClusterPair);
      std::partial_sort(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(keep), pairs.end());
      for (std::size_t k = 0; k < keep; ++k) ask.push_back(pairs[k].second);
    }
    std::sort(ask.begin(), ask.end());
    ask.erase(std::unique(ask.begin(), ask.end()), ask.end());
    if (ask.empty()) break;
    // No pair added: the same graph again, the same bound.
    if (!add_priced_pairs(ask, exact, listed, neighbours, out.priced)) break;
    costs = costs_now();
  }
  TourProblem priced = problem;
  if (out.priced > 0) {
    // The full bound of the priced costs: the cluster graph tightened as tour_lower_bound does.
    priced.sparse = std::make_shared<const SparseCosts>(costs);
    const TourBound full = tour_lower_bound(priced, settings, exact_max_clusters);
    out.bound.iterations += full.iterations;
    ++out.rounds;
    out.values.push_back(full.value);
    best_round = std::max(best_round, full.value);
    if (best_round > out.bound.value) {
      out.bound.value = best_round;
      out.bound.method = "cluster 1-tree, pairs priced";
      out.bound.nodes = full.nodes;
    }
  }
  // The priced cluster graph still lets a tour enter a point by one configuration and leave it by
  // another: split the configurations where its 1-tree does (branched_cluster_bound.hpp).
  const BranchedBound branched = branched_cluster_bound(priced, settings);
  out.bound.iterations += branched.iterations;
  out.branched_leaves = branched.expanded;
  if (branched.value > out.bound.value) {
    out.bound.value = branched.value;
    out.bound.method = out.priced > 0 ? "cluster 1-tree, pairs priced, configurations branched"
                                      : "cluster 1-tree, configurations branched";
    out.bound.nodes = m;
  }
  return out;
}

}  // namespace robotour
