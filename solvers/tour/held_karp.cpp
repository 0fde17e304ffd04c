// Held–Karp DP for the generalised TSP: dp[S][v] = cheapest path that starts in the first cluster,
// visits exactly the clusters of S and ends at node v (whose cluster is in S).
#include "solvers/tour/held_karp.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace robotour {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Clusters other than the fixed first one get bits; `first` = -1 means no fixed first cluster.
struct Layout {
  int first = -1;
  std::vector<int> bit_of;  // cluster → bit (or -1 for the fixed first cluster)
  int n_bits = 0;
};

Layout make_layout(const TourProblem& p) {
  Layout l;
  const int m = p.n_clusters();
  if (p.closed) l.first = p.start_cluster >= 0 ? p.start_cluster : 0;
  else l.first = p.start_cluster;
  l.bit_of.assign(static_cast<std::size_t>(m), -1);
  for (int c = 0; c < m; ++c)
    if (c != l.first) l.bit_of[static_cast<std::size_t>(c)] = l.n_bits++;
  return l;
}

// One DP pass; `start_node` ≥ 0 pins the first node (closed tours), otherwise every node of the
// first cluster (or, without a fixed first cluster, every node) may start. Returns the best cost
// and writes the node sequence.
double run_dp(const TourProblem& p, const Layout& l, int start_node, std::vector<int>& nodes) {
  const int n = p.n_nodes();
  const std::size_t n_sets = std::size_t{1} << l.n_bits;
  std::vector<double> dp(n_sets * static_cast<std::size_t>(n), kInf);
  std::vector<int> parent(n_sets * static_cast<std::size_t>(n), -1);
  const auto at = [n](std::size_t set, int v) { return set * static_cast<std::size_t>(n) + static_cast<std::size_t>(v); };
  const auto bit = [&](int v) { return l.bit_of[static_cast<std::size_t>(p.cluster_of(v))]; };
  for (int v = 0; v < n; ++v) {
    if (bit(v) < 0) continue;
    const std::size_t set = std::size_t{1} << bit(v);
    if (l.first < 0) {
      dp[at(set, v)] = 0.0;
      continue;
    }
    for (int s = 0; s < n; ++s) {
      if (p.cluster_of(s) != l.first || (start_node >= 0 && s != start_node)) continue;
      const double c = p.at(s, v);
      if (c < dp[at(set, v)] || parent[at(set, v)] < 0) {
        dp[at(set, v)] = c;
        parent[at(set, v)] = s;  // a node of the first cluster: the path's start
      }
    }
  }
  for (std::size_t set = 1; set < n_sets; ++set)
    for (int v = 0; v < n; ++v) {
      const int bv = bit(v);
      if (bv < 0 || !(set >> bv & 1U)) continue;
      const double base = dp[at(set, v)];
      if (base == kInf && parent[at(set, v)] < 0 && l.first >= 0) continue;
      for (int w = 0; w < n; ++w) {
        const int bw = bit(w);
        if (bw < 0 || (set >> bw & 1U)) continue;
        const std::size_t next = set | (std::size_t{1} << bw);
        const double c = base + p.at(v, w);
        if (c < dp[at(next, w)] || parent[at(next, w)] < 0) {
          dp[at(next, w)] = c;
          parent[at(next, w)] = v;
        }
      }
    }
  const std::size_t full = n_sets - 1;
  double best = kInf;
  int end = -1;
  for (int v = 0; v < n; ++v) {
    if (bit(v) < 0) continue;
    if (parent[at(full, v)] < 0 && !(l.first < 0 && l.n_bits == 1)) continue;
    const double c = dp[at(full, v)] + (p.closed ? p.at(v, start_node) : 0.0);
    if (c < best || end < 0) {
      best = c;
      end = v;
    }
  }
  nodes.clear();
  std::size_t set = full;
  int v = end;
  while (v >= 0 && bit(v) >= 0) {
    nodes.push_back(v);
    const int prev = parent[at(set, v)];
    set &= ~(std::size_t{1} << bit(v));
    v = prev;
  }
  if (v >= 0) nodes.push_back(v);  // the start node in the fixed first cluster
  std::vector<int> forward(nodes.rbegin(), nodes.rend());
  nodes.swap(forward);
  return best;
}

}  // namespace

double held_karp_work(const TourProblem& p) {
  const Layout l = make_layout(p);
  const double n = p.n_nodes();
  double passes = 1.0;
  if (p.closed) passes = static_cast<double>(p.cluster_nodes()[static_cast<std::size_t>(l.first)].size());
  return passes * std::ldexp(1.0, l.n_bits) * n * n;
}

Tour held_karp(const TourProblem& problem) {
  problem.validate();
  const int m = problem.n_clusters();
  if (m > kHeldKarpMaxClusters || held_karp_work(problem) > kHeldKarpMaxWork)
    throw std::invalid_argument("held_karp: " + std::to_string(m) + " clusters / " +
                                std::to_string(problem.n_nodes()) + " nodes is too big for the exact solver");
  Tour best;
  if (m == 0) {
    best.cost = 0.0;
    return best;
  }
  const Layout l = make_layout(problem);
  if (m == 1) {
    best.order = {0};
    best.nodes = {0};
    best.cost = tour_cost(problem, best.nodes);
    return best;
  }
  std::vector<int> nodes;
  if (problem.closed) {
    for (int s = 0; s < problem.n_nodes(); ++s) {
      if (problem.cluster_of(s) != l.first) continue;
      const double c = run_dp(problem, l, s, nodes);
      if (c < best.cost || best.nodes.empty()) {
        best.cost = c;
        best.nodes = nodes;
      }
    }
  } else {
    best.cost = run_dp(problem, l, -1, nodes);
    best.nodes = nodes;
  }
  best.order.clear();
  for (int v : best.nodes) best.order.push_back(problem.cluster_of(v));
  best.cost = tour_cost(problem, best.nodes);  // the exact sum, independent of the DP's order of additions
  rotate_to_canonical_start(problem, best);
  return best;
}

}  // namespace robotour
