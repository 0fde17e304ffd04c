// The lower bound of a sequencing problem: reduction to a closed tour, the cluster-level graph, the
// 2n-node transform of asymmetric costs, and the 1-tree bound (or the DP optimum when it is cheap).
#include "solvers/tour/tour_lower_bound.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "solvers/tour/ga/ga_reduction.hpp"
#include "solvers/tour/held_karp.hpp"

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
  std::vector<std::vector<int>> candidates;   // optional, either direction
  bool symmetric = true;
  double largest = 0.0;                       // largest finite |cost|
};

TourBound one_tree(const CityGraph& c, const AscentSettings& settings, const std::string& label) {
  TourBound b;
  if (c.symmetric) {
    const OneTreeBound r = held_karp_bound({c.n, c.cost, c.candidates}, settings);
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
  // Both are bounds: the larger counts. The Noon–Bean graph has 2·(nodes) nodes, so it is
  // skipped where its complete-graph evaluation would dominate.
  if (!closed.one_node_per_cluster() && std::isfinite(bound.value) && closed.n_nodes() <= kNoonBeanMaxNodes) {
    const TourBound nb = noon_bean(closed, settings, city.largest);
    if (nb.value > bound.value) bound = nb;
  }
  if (std::isfinite(bound.value)) bound.value += reduction.offset;
  return bound;
}

}  // namespace robotour
