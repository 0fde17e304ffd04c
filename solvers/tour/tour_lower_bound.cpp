// The lower bound of a sequencing problem: reduction to a closed tour, the cluster-level graph, the
// 2n-node transform of asymmetric costs, and the 1-tree bound (or the DP optimum when it is cheap).
#include "solvers/tour/tour_lower_bound.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include "solvers/tour/ga/ga_reduction.hpp"
#include "solvers/tour/held_karp.hpp"
#include "solvers/tour/priced_cluster_bound.hpp"

namespace robotour {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The DP optimum is the bound when it costs fewer transitions than this (~0.1 s).
constexpr double kExactBoundWork = 2e7;

std::size_t u(int i) { return static_cast<std::size_t>(i); }

// A (possibly asymmetric) tour problem over cities 0..n-1 with one node each.
struct CityGraph {
  int n = 0;
  std::function<double(int, int)> cost;       // city a → city b
  std::function<double(int, int)> floor;      // optional, ≤ cost (BoundGraph::floor)
  std::vector<std::vector<int>> candidates;   // optional, either direction
  bool symmetric = true;
  double largest = 0.0;                       // largest finite |cost|
};

TourBound one_tree(const CityGraph& c, const AscentSettings& settings, const std::string& label) {
  TourBound b;
  if (c.symmetric) {
    const OneTreeBound r = held_karp_bound({c.n, c.cost, c.candidates, c.floor}, settings);
    b.value = r.value;
    b.iterations = r.iterations;
    b.nodes = c.n;
    b.method = label;
    return b;
  }
  // The 2n-node transform: in-nodes [0, n), out-nodes [n, 2n). M larger than any cost makes the
  // 1-trees take the pairing edges; the bound holds for any M.
  const int n = c.n;
  const double big = 2.0 * std::max(c.largest, 1.0) + 1.0;
  BoundGraph g;
  g.n = 2 * n;
  g.cost = [&c, n, big](int x, int y) {
    if (x > y) std::swap(x, y);
    if (y < n || x >= n) return kInf;  // in–in or out–out
    const int from = y - n;            // out-node of city `from` – in-node of city x: from → x
    return from == x ? -big : c.cost(from, x);
  };
  if (!c.candidates.empty()) {
    g.candidates.resize(u(2 * n));
    for (int a = 0; a < n; ++a) {
      g.candidates[u(a)].push_back(a + n);
      for (int b : c.candidates[u(a)]) {
        g.candidates[u(a)].push_back(b + n);      // b → a
        g.candidates[u(a + n)].push_back(b);      // a → b
      }
    }
  }
  const OneTreeBound r = held_karp_bound(g, settings);
  b.value = r.value + n * big;
  b.iterations = r.iterations;
  b.nodes = 2 * n;
  b.method = label + ", 2n transform";
  return b;
}

// The Noon–Bean transform of a clustered problem to an asymmetric TSP over its nodes, bounded
// through the 2n-node transform: each cluster's nodes form a zero-cost cycle x → succ(x), and
// an arc x → y into another cluster costs c(succ(x), y) + β (leaving from x means the cycle was
// entered at succ(x)). A clustered tour entering every cluster at its chosen node becomes a
// tour of cost (its cost + m·β), so the bound − m·β is a bound for any β.
TourBound noon_bean(const TourProblem& closed, const AscentSettings& settings, double largest) {
  const int n = closed.n_nodes(), mc = closed.n_clusters();
  std::vector<int> succ(u(n));
  for (const auto& members : closed.cluster_nodes())
    for (std::size_t i = 0; i < members.size(); ++i) succ[u(members[i])] = members[(i + 1) % members.size()];
  const double beta = largest;  // of 0, ¼, 1 and 4 × the largest cost, the best on random instances
  CityGraph city;
  city.n = n;
  city.symmetric = false;
  city.cost = [&closed, succ, beta](int x, int y) {
    if (closed.cluster_of(x) == closed.cluster_of(y)) return succ[u(x)] == y ? 0.0 : kInf;
    return closed.at(succ[u(x)], y) + beta;
  };
  city.largest = 2.0 * largest;
  if (closed.sparse) {
    city.candidates.resize(u(n));
    for (int x = 0; x < n; ++x) {
      city.candidates[u(x)].push_back(succ[u(x)]);
      for (int y : closed.sparse->neighbours[u(succ[u(x)])]) city.candidates[u(x)].push_back(y);
    }
  }
  TourBound b = one_tree(city, settings, "Noon-Bean 1-tree");
  if (std::isfinite(b.value)) b.value -= mc * beta;
  return b;
}

// Clustered symmetric problems: the cluster graph under node multipliers (docs/lower_bounds.md,
// "Clusters, one node in and out"). A tour that visits node x_A of every cluster A enters and
// leaves A through x_A. For any μ (per node) and any λ ≥ 0 (per node a and other cluster B), with
// Λ(a) = Σ_{B ≠ cluster(a)} λ(a, B):
//   Σ_tour c(x_A, x_B) = Σ_tour [c(x_A, x_B) + λ(x_A, B) + λ(x_B, A) − μ(x_A) − μ(x_B)]
//                        + Σ_A [2·μ(x_A) − Σ_{B next to A in the tour} λ(x_A, B)]
//                      ≥ Σ_tour D(A, B) + Σ_A min_{a ∈ A} [2·μ(a) − Λ(a)]
// (each node has two tour edges; λ ≥ 0, so the λ of clusters not next to A only lower the second
// sum), where D(A, B) = min over a ∈ A, b ∈ B of c(a, b) + λ(a, B) + λ(b, A) − μ(a) − μ(b) is a
// symmetric cluster graph; its 1-tree bound plus the second sum is a bound for every μ and λ ≥ 0.
// μ = λ = 0 is the plain cluster graph. The multipliers are those of the Lagrangian relaxation of
// "node a carries 2·y(a) edge ends" and "at most y(a) of a's edges go to cluster B" (y(a) = 1 for
// the visited node): μ alone can never beat the cluster graph's Held–Karp value (its 1-trees meet
// the first with y = degree / 2), λ is what forbids a cluster to enter by one node and leave by
// another. Both are raised by subgradient steps on the 1-tree of each round's graph, with its
// penalties π folded into μ (μ(a) −= π(cluster(a)) changes neither the graph's trees nor the value).
constexpr double kMultiplierMaxPairs = 3e7;   // the costs are cached as floats: 120 MB at the limit
constexpr double kMultiplierWork = 1e9;       // node-pair reads over all rounds (~2 s)
constexpr double kMultiplierFirstStep = 0.25; // the first step, as a fraction of the mean tour edge
// Rounds without a better bound before the step is halved (one halving per such round, from a
// first step of 5 %, stalled at 5.3 of the ring test's optimum 32).
constexpr int kMultiplierPatience = 3;
// The last step, as a fraction of the first: ten halvings (six left 107si535 at a gap of 3.09 % to
// its best known tour instead of 1.86 %).
constexpr double kMultiplierLastStep = 1.0 / 1024.0;
constexpr double kFloatRange = 1e30;          // costs beyond this are not cached as floats
// The round's value adds about 4m rounded terms to the 1-tree's; this fraction of their scale
// covers their rounding error many times over.
constexpr double kMultiplierRoundingMargin = 1e-9;

TourBound node_multiplier_bound(const TourProblem& closed, const AscentSettings& settings, double plain) {
  TourBound out;
  const int n = closed.n_nodes(), mc = closed.n_clusters();
  const double pairs = static_cast<double>(n) * n;
  const int rounds = static_cast<int>(std::min<double>(settings.cluster_rounds, std::floor(kMultiplierWork / pairs)));
  if (rounds <= 0 || pairs > kMultiplierMaxPairs || !(plain > 0.0) || !std::isfinite(plain)) return out;
  const std::vector<std::vector<int>> members = closed.cluster_nodes();
  // c(a, b) for cluster(a) < cluster(b), rounded down: a float below the cost keeps the bound valid.
  std::vector<float> c(u(n) * u(n), std::numeric_limits<float>::infinity());
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      if (closed.cluster_of(a) >= closed.cluster_of(b)) continue;
      const double d = closed.at(a, b);
      if (!(d < kInf)) continue;
      if (std::abs(d) > kFloatRange) return out;
      float f = static_cast<float>(d);
      if (f > d) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
      c[u(a) * u(n) + u(b)] = f;
    }
  std::vector<double> mu(u(n), 0.0), lambda(u(n) * u(mc), 0.0), d(u(mc) * u(mc), kInf);
  std::vector<std::pair<int, int>> arg(u(mc) * u(mc), {-1, -1});
  std::vector<double> key(u(n)), pa(u(n));
  std::vector<int> degree(u(n)), chosen(u(mc));
  std::vector<int> to(u(n) * u(mc));
  const double first_step = kMultiplierFirstStep * plain / mc;
  double step = first_step;
  int failures = 0;
  BoundGraph g{mc, [&d, mc](int x, int y) { return d[u(x) * u(mc) + u(y)]; }, {}, {}};
  for (int round = 0; round < rounds && step >= kMultiplierLastStep * first_step; ++round) {
    double scale = 0.0;  // the largest |term| of an edge's cost, for the rounding margin
    for (int A = 0; A < mc; ++A)
      for (int B = A + 1; B < mc; ++B) {
        for (int b : members[u(B)]) pa[u(b)] = lambda[u(b) * u(mc) + u(A)] - mu[u(b)];
        double best = kInf;
        std::pair<int, int> at{-1, -1};
        for (int a : members[u(A)]) {
          const double la = lambda[u(a) * u(mc) + u(B)] - mu[u(a)];
          const float* row = &c[u(a) * u(n)];
          for (int b : members[u(B)]) {
            const double v = static_cast<double>(row[b]) + la + pa[u(b)];
            if (v < best) best = v, at = {a, b};
          }
        }
        d[u(A) * u(mc) + u(B)] = d[u(B) * u(mc) + u(A)] = best;
        arg[u(A) * u(mc) + u(B)] = at;
        arg[u(B) * u(mc) + u(A)] = {at.second, at.first};
        if (at.first >= 0) {
          const auto [a, b] = at;
          scale = std::max(scale, std::abs(static_cast<double>(c[u(a) * u(n) + u(b)])) +
                                      std::abs(lambda[u(a) * u(mc) + u(B)] - mu[u(a)]) + std::abs(pa[u(b)]));
        }
      }
    OneTreeWitness tree;
    const OneTreeBound hk = held_karp_bound(g, settings, &tree);
    out.iterations += hk.iterations;
    if (!std::isfinite(hk.value)) return out;  // no finite cluster tour under these multipliers
    // Σ_A min_a [2μ(a) − Λ(a)], the visited node y_A of the subgradient its minimiser.
    std::fill(degree.begin(), degree.end(), 0);
    std::fill(to.begin(), to.end(), 0);
    for (const auto& [A, B] : tree.edges) {
      const auto [a, b] = arg[u(A) * u(mc) + u(B)];
      ++degree[u(a)], ++degree[u(b)];
      ++to[u(a) * u(mc) + u(B)], ++to[u(b) * u(mc) + u(A)];
    }
    double visit = 0.0, visit_scale = 0.0;
    for (int A = 0; A < mc; ++A) {
      int best = -1;
      for (int a : members[u(A)]) {
        double lam = 0.0;
        for (int B = 0; B < mc; ++B) lam += lambda[u(a) * u(mc) + u(B)];
        key[u(a)] = 2.0 * mu[u(a)] - lam;
        // Ties (all multipliers start at 0): the node the 1-tree uses most, then the lowest.
        if (best < 0 || key[u(a)] < key[u(best)] || (key[u(a)] == key[u(best)] && degree[u(a)] > degree[u(best)])) best = a;
      }
      chosen[u(A)] = best;
      visit += key[u(best)];
      visit_scale += std::abs(2.0 * mu[u(best)]) + std::abs(key[u(best)]);
    }
    const double margin = kMultiplierRoundingMargin * (mc * scale + visit_scale);
    const double value = hk.value + visit - margin;
    if (value > out.value) {
      out.value = value;
      out.nodes = mc;
      failures = 0;
    } else if (++failures == kMultiplierPatience) {
      step /= 2;
      failures = 0;
    }
    // Fold π into μ, then step along the subgradient: 2·y(a) − degree(a) for μ, (edges of a to B)
    // − y(a) for λ, projected on λ ≥ 0.
    bool moved = false;
    for (int A = 0; A < mc; ++A)
      for (int a : members[u(A)]) {
        const int y = chosen[u(A)] == a ? 1 : 0;
        mu[u(a)] -= tree.penalties[u(A)];
        const int gm = 2 * y - degree[u(a)];
        if (gm != 0) mu[u(a)] += step * gm, moved = true;
        for (int B = 0; B < mc; ++B) {
          if (B == A) continue;
          double& l = lambda[u(a) * u(mc) + u(B)];
          const int gl = to[u(a) * u(mc) + u(B)] - y;
          if (gl > 0 || l > 0.0) {
            const double next = std::max(0.0, l + step * gl);
            if (next != l) l = next, moved = true;
          }
        }
      }
    if (!moved) break;  // the 1-tree enters and leaves every cluster by its visited node
  }
  out.method = "cluster 1-tree, node multipliers";
  return out;
}

}  // namespace

TourBound tour_lower_bound(const TourProblem& problem, const AscentSettings& settings, int exact_max_clusters) {
  problem.validate();
  const int m = problem.n_clusters();
  TourBound bound;
  if (m <= 1) {
    bound.value = 0.0;
    bound.method = "exact";
    return bound;
  }
  if (m <= 3 || (m <= std::min(exact_max_clusters, kHeldKarpMaxClusters) && held_karp_work(problem) <= kExactBoundWork)) {
    bound.value = held_karp(problem).cost;
    bound.method = "exact";
    return bound;
  }
  const ClosedReduction reduction = reduce_to_closed(problem);
  const TourProblem& closed = reduction.closed;
  const int mc = closed.n_clusters();
  CityGraph city;
  city.n = mc;
  std::vector<double> cluster_cost;  // clustered problems: the cluster-level matrix
  std::string label;
  if (closed.one_node_per_cluster()) {
    std::vector<int> node_of(u(mc));
    for (int v = 0; v < closed.n_nodes(); ++v) node_of[u(closed.cluster_of(v))] = v;
    city.cost = [&closed, node_of](int a, int b) { return closed.at(node_of[u(a)], node_of[u(b)]); };
    if (closed.sparse && closed.sparse->unlisted_floor)
      city.floor = [&closed, node_of](int a, int b) { return closed.sparse->floor_at(node_of[u(a)], node_of[u(b)]); };
    if (closed.sparse) {
      city.candidates.resize(u(mc));
      for (int v = 0; v < closed.n_nodes(); ++v)
        for (int w : closed.sparse->neighbours[u(v)]) city.candidates[u(closed.cluster_of(v))].push_back(closed.cluster_of(w));
    }
    city.symmetric = closed.symmetric();
    city.largest = closed.largest_finite();
    label = "1-tree";
  } else {
    const int n = closed.n_nodes();
    if (static_cast<double>(n) * n > kClusterGraphMaxPairs) return bound;  // method "none"
    cluster_cost.assign(u(mc) * u(mc), kInf);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        const int ca = closed.cluster_of(a), cb = closed.cluster_of(b);
        if (ca == cb) continue;
        double& d = cluster_cost[u(ca) * u(mc) + u(cb)];
        d = std::min(d, closed.at(a, b));
      }
    for (int a = 0; a < mc; ++a)
      for (int b = 0; b < mc; ++b) {
        const double d = cluster_cost[u(a) * u(mc) + u(b)];
        if (a != b && d != cluster_cost[u(b) * u(mc) + u(a)]) city.symmetric = false;
        if (std::isfinite(d)) city.largest = std::max(city.largest, std::abs(d));
      }
    city.cost = [&cluster_cost, mc](int a, int b) { return cluster_cost[u(a) * u(mc) + u(b)]; };
    label = "cluster 1-tree";
  }
  bound = one_tree(city, settings, label);
  if (!closed.one_node_per_cluster() && city.symmetric && std::isfinite(bound.value)) {
    TourBound nm = node_multiplier_bound(closed, settings, bound.value);
    if (nm.value > bound.value) {
      nm.iterations += bound.iterations;
      bound = nm;
    }
  }
  // Both are bounds: the larger counts. The Noon–Bean graph has 2·(nodes) nodes, so it is
  // skipped where its complete-graph evaluation would dominate.
  if (!closed.one_node_per_cluster() && std::isfinite(bound.value) && closed.n_nodes() <= kNoonBeanMaxNodes) {
    const TourBound nb = noon_bean(closed, settings, city.largest);
    if (nb.value > bound.value) bound = nb;
  }
  if (std::isfinite(bound.value)) bound.value += reduction.offset;
  return bound;
}

PricedBound priced_lower_bound(const TourProblem& problem, const ExactCosts& exact, int max_rounds,
                               const AscentSettings& settings, int exact_max_clusters) {
  problem.validate();
  PricedBound out;
  const int m = problem.n_clusters();
  const bool dp = m <= 3 || (m <= std::min(exact_max_clusters, kHeldKarpMaxClusters) && held_karp_work(problem) <= kExactBoundWork);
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
  std::vector<ListedCost> listed;
  listed.reserve(base.listed());
  for (int a = 0; a < n; ++a)
    for (std::size_t s = base.row_start[u(a)]; s < base.row_start[u(a) + 1]; ++s) listed.emplace_back(a, base.column[s], base.cost[s]);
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
      std::sort(listed_edges.begin(), listed_edges.end());
      std::vector<int> root(u(m));
      for (int x = 0; x < m; ++x) root[u(x)] = x;
      const auto find = [&root](int x) {
        while (root[u(x)] != x) x = root[u(x)] = root[u(root[u(x)])];
        return x;
      };
      std::vector<std::vector<std::pair<int, double>>> adjacent(u(m));
      for (const auto& [c, x, y] : listed_edges) {
        const int rx = find(x), ry = find(y);
        if (rx == ry) continue;
        root[u(rx)] = ry;
        adjacent[u(x)].emplace_back(y, c);
        adjacent[u(y)].emplace_back(x, c);
      }
      std::vector<double> path(u(m));
      std::vector<int> stack, from(u(m));
      for (int x = 0; x < m; ++x) {
        path[u(x)] = -kInf;
        from[u(x)] = -1;
        stack.assign(1, x);
        while (!stack.empty()) {
          const int v = stack.back();
          stack.pop_back();
          for (const auto& [w, c] : adjacent[u(v)]) {
            if (w == from[u(v)]) continue;
            from[u(w)] = v;
            path[u(w)] = std::max(path[u(v)], c);
            stack.push_back(w);
            if (w < x) continue;
            const double limit = path[u(w)] - penalties[u(x)] - penalties[u(w)];
            if (g.floor && !(g.floor(x, w) < limit)) continue;
            const int a = node_of[u(x)], b = node_of[u(w)];
            if (costs.slot(a, b) == SparseCosts::npos && g.cost(x, w) < limit) ask.emplace_back(std::min(a, b), std::max(a, b));
          }
        }
      }
    }
    std::sort(ask.begin(), ask.end());
    ask.erase(std::unique(ask.begin(), ask.end()), ask.end());
    const std::vector<double> price = exact(ask);
    if (price.size() != ask.size()) throw std::invalid_argument("priced_lower_bound: one exact cost per pair asked for");
    out.priced += ask.size();
    bool changed = false;
    for (std::size_t k = 0; k < ask.size(); ++k) {
      if (std::isnan(price[k])) continue;
      const auto [a, b] = ask[k];
      listed.emplace_back(a, b, price[k]);
      listed.emplace_back(b, a, price[k]);
      neighbours[u(a)].push_back(b);
      neighbours[u(b)].push_back(a);
      changed = true;
    }
    if (!changed) break;  // the same graph again: the same bound
  }
  if (out.priced > 0) out.bound.method = "1-tree, pairs priced";
  return out;
}

}  // namespace robotour
