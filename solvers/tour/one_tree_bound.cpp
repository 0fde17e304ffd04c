// Minimum 1-trees (complete graph by Prim, candidate edges by Kruskal) and LKH's subgradient ascent.
#include "solvers/tour/one_tree_bound.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace robotour {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The 1-tree weight is a sum of about 2n rounded doubles; subtracting this fraction of the sum of
// their magnitudes covers the accumulated rounding error (n·2⁻⁵³ ≈ 1e-10 at n = 10⁶), so the
// value stays below the optimum even where the best 1-tree is an optimal tour.
constexpr double kRoundingMargin = 1e-9;
// LKH's first step is 1 in cost units on integer TSPLIB costs, about 1 % of an average edge on
// the instances it was tuned on; costs here are seconds, so the step is scaled by the 1-tree.
constexpr double kInitialStepFraction = 0.01;
// LKH's integer step (1 × precision 100) reaches 0 after 7 halvings; a real step stops there too.
constexpr double kFinalStepFraction = 1.0 / 128.0;
// LKH's initial period: n / 2 iterations, at least this many.
constexpr int kMinInitialPeriod = 100;
// Weights of the current and the previous subgradient in the step (LKH: 7/10 and 3/10, which
// damps the zig-zag of the plain subgradient).
constexpr double kCurrentWeight = 0.7, kPreviousWeight = 0.3;

std::size_t u(int i) { return static_cast<std::size_t>(i); }

struct OneTree {
  double weight = kInf;     // Σ penalised costs of its edges (before − 2·Σπ)
  double magnitude = 0.0;   // Σ |penalised cost|, for the rounding margin and the first step
  std::vector<int> degree;
  int leaf = -1, other = -1;  // the edge added to the spanning tree
};

// Adds the leaf edge of LKH's minimum 1-tree to a spanning tree: at the leaf whose cheapest
// edge outside the tree is largest. `second(l, neighbour)` is that edge's cost at leaf l (the
// complete graph or the candidate edges), and returns (cost, other end).
template <class Second>
void close_one_tree(OneTree& t, const std::vector<int>& tree_neighbour, Second&& second) {
  double extra = -kInf;
  int leaf = -1, other = -1;
  for (int l = 0; l < static_cast<int>(t.degree.size()); ++l) {
    if (t.degree[u(l)] != 1) continue;
    const auto [c, v] = second(l, tree_neighbour[u(l)]);
    if (c == kInf) {  // l has a single finite edge: no Hamiltonian cycle exists
      t.weight = kInf;
      return;
    }
    if (v >= 0 && c > extra) extra = c, leaf = l, other = v;
  }
  if (leaf < 0) {
    t.weight = kInf;
    return;
  }
  t.weight += extra;
  t.magnitude += std::abs(extra);
  t.leaf = leaf;
  t.other = other;
  ++t.degree[u(leaf)];
  ++t.degree[u(other)];
}

// Prim on the complete graph: O(n²) cost evaluations. `parent` receives the spanning tree.
OneTree complete_one_tree(const BoundGraph& g, const std::vector<double>& pi, std::vector<int>* parent_out = nullptr) {
  const int n = g.n;
  OneTree t;
  t.degree.assign(u(n), 0);
  std::vector<double> key(u(n), kInf);
  std::vector<int> parent(u(n), -1), rest(u(n) - 1);
  std::iota(rest.begin(), rest.end(), 1);
  double weight = 0.0, magnitude = 0.0;
  for (int last = 0; !rest.empty();) {  // `last`: the node added most recently
    std::size_t pick = 0;
    for (std::size_t r = 0; r < rest.size(); ++r) {
      const int v = rest[r];
      const bool skip = g.floor && !(g.floor(last, v) + pi[u(last)] + pi[u(v)] < key[u(v)]);
      const double c = skip ? kInf : g.cost(last, v);
      if (c < kInf && c + pi[u(last)] + pi[u(v)] < key[u(v)]) key[u(v)] = c + pi[u(last)] + pi[u(v)], parent[u(v)] = last;
      if (key[u(v)] < key[u(rest[pick])]) pick = r;
    }
    const int next = rest[pick];
    if (key[u(next)] == kInf) return t;  // disconnected: weight stays +inf
    weight += key[u(next)];
    magnitude += std::abs(key[u(next)]);
    ++t.degree[u(next)];
    ++t.degree[u(parent[u(next)])];
    rest[pick] = rest.back();
    rest.pop_back();
    last = next;
  }
  t.weight = weight;
  t.magnitude = magnitude;
  std::vector<int> neighbour(parent);
  for (int v = 1; v < n; ++v)
    if (parent[u(v)] == 0 && t.degree[0] == 1) neighbour[0] = v;
  close_one_tree(t, neighbour, [&](int l, int skip) {
    double best = kInf;
    int to = -1;
    for (int v = 0; v < n; ++v) {
      if (v == l || v == skip) continue;
      if (g.floor && !(g.floor(l, v) + pi[u(l)] + pi[u(v)] < best)) continue;
      const double c = g.cost(l, v);
      if (c < kInf && c + pi[u(l)] + pi[u(v)] < best) best = c + pi[u(l)] + pi[u(v)], to = v;
    }
    return std::pair{best, to};
  });
  if (parent_out) *parent_out = std::move(parent);
  return t;
}

// The candidate edges with their costs (evaluated once) and, per node, its edges.
struct EdgeSet {
  std::vector<std::pair<int, int>> ends;
  std::vector<double> cost;
  std::vector<std::vector<std::size_t>> at;  // per node: indices into ends
  // Scratch of sparse_one_tree.
  std::vector<double> penalised;
  std::vector<std::size_t> order;
  std::vector<char> in_tree;
};

EdgeSet edge_set(const BoundGraph& g, const std::vector<std::vector<int>>& candidates, const std::vector<int>& mst_parent) {
  std::vector<std::pair<int, int>> ends;
  for (int a = 0; a < g.n; ++a) {
    for (int b : candidates[u(a)])
      if (b != a) ends.emplace_back(std::min(a, b), std::max(a, b));
    if (mst_parent[u(a)] >= 0) ends.emplace_back(std::min(a, mst_parent[u(a)]), std::max(a, mst_parent[u(a)]));
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  EdgeSet e;
  e.at.resize(u(g.n));
  for (const auto& [a, b] : ends) {
    const double c = g.cost(a, b);
    if (!(c < kInf)) continue;
    e.at[u(a)].push_back(e.ends.size());
    e.at[u(b)].push_back(e.ends.size());
    e.ends.emplace_back(a, b);
    e.cost.push_back(c);
  }
  return e;
}

// Kruskal on the candidate edges.
OneTree sparse_one_tree(EdgeSet& e, const std::vector<double>& pi) {
  const std::size_t n = e.at.size(), m = e.ends.size();
  e.penalised.resize(m);
  for (std::size_t k = 0; k < m; ++k) e.penalised[k] = e.cost[k] + pi[u(e.ends[k].first)] + pi[u(e.ends[k].second)];
  e.order.resize(m);
  std::iota(e.order.begin(), e.order.end(), std::size_t{0});
  std::sort(e.order.begin(), e.order.end(), [&](std::size_t x, std::size_t y) {
    return e.penalised[x] != e.penalised[y] ? e.penalised[x] < e.penalised[y] : x < y;
  });
  std::vector<int> root(n);
  std::iota(root.begin(), root.end(), 0);
  const auto find = [&](int x) {
    while (root[u(x)] != x) x = root[u(x)] = root[u(root[u(x)])];
    return x;
  };
  OneTree t;
  t.degree.assign(n, 0);
  e.in_tree.assign(m, 0);
  double weight = 0.0, magnitude = 0.0;
  std::size_t joined = 0;
  for (std::size_t k : e.order) {
    const auto [a, b] = e.ends[k];
    const int ra = find(a), rb = find(b);
    if (ra == rb) continue;
    root[u(ra)] = rb;
    e.in_tree[k] = 1;
    weight += e.penalised[k];
    magnitude += std::abs(e.penalised[k]);
    ++t.degree[u(a)];
    ++t.degree[u(b)];
    if (++joined + 1 == n) break;
  }
  if (joined + 1 != n) return t;  // not connected (cannot happen: the π = 0 tree is included)
  t.weight = weight;
  t.magnitude = magnitude;
  std::vector<int> neighbour(n, -1);  // unused: a leaf's only tree edge is marked in_tree
  close_one_tree(t, neighbour, [&](int l, int) {
    double best = kInf;
    int to = -1;
    for (std::size_t k : e.at[u(l)])
      if (!e.in_tree[k] && e.penalised[k] < best) {
        best = e.penalised[k];
        to = e.ends[k].first == l ? e.ends[k].second : e.ends[k].first;
      }
    // A leaf without a second candidate edge may still have one outside the candidates.
    return std::pair{to < 0 ? -kInf : best, to};
  });
  return t;
}

// Per node the `k` nearest others by cost (candidates when the graph gives none).
std::vector<std::vector<int>> nearest_by_cost(const BoundGraph& g, int k) {
  std::vector<std::vector<int>> out(u(g.n));
  std::vector<std::pair<double, int>> row;
  for (int a = 0; a < g.n; ++a) {
    row.clear();
    for (int b = 0; b < g.n; ++b)
      if (b != a) row.emplace_back(g.cost(a, b), b);
    const auto mid = row.begin() + std::min<std::ptrdiff_t>(k, static_cast<std::ptrdiff_t>(row.size()));
    std::partial_sort(row.begin(), mid, row.end());
    for (auto it = row.begin(); it != mid; ++it)
      if (it->first < kInf) out[u(a)].push_back(it->second);
  }
  return out;
}

double penalty_sum(const std::vector<double>& pi) { return std::accumulate(pi.begin(), pi.end(), 0.0); }

}  // namespace

OneTreeBound held_karp_bound(const BoundGraph& g, const AscentSettings& s, OneTreeWitness* witness,
                             const std::vector<double>* start) {
  if (g.n < 0 || !g.cost) throw std::invalid_argument("held_karp_bound: need n ≥ 0 and a cost function");
  if (start && start->size() != u(std::max(g.n, 0)))
    throw std::invalid_argument("held_karp_bound: the start penalties need one value per node");
  OneTreeBound out;
  const int n = g.n;
  if (n < 3) return out;
  std::vector<double> pi(u(n), 0.0);
  std::vector<int> mst_parent;
  const OneTree first = complete_one_tree(g, pi, &mst_parent);
  if (first.weight == kInf) {
    out.value = kInf;
    return out;
  }
  const bool complete = n <= s.complete_ascent_max_nodes;
  EdgeSet edges;
  if (!complete) edges = edge_set(g, g.candidates.empty() ? nearest_by_cost(g, s.candidates) : g.candidates, mst_parent);
  const auto one_tree = [&](const std::vector<double>& p) { return complete ? complete_one_tree(g, p) : sparse_one_tree(edges, p); };

  if (start) pi = *start;
  OneTree tree = complete && !start ? first : one_tree(pi);
  double best_w = tree.weight - 2.0 * penalty_sum(pi);
  std::vector<double> best_pi = pi;
  std::vector<int> v(u(n)), last_v(u(n));
  const auto subgradient = [&](const OneTree& t) {
    long norm = 0;
    for (int i = 0; i < n; ++i) {
      v[u(i)] = t.degree[u(i)] - 2;
      norm += static_cast<long>(v[u(i)]) * v[u(i)];
    }
    return norm;
  };
  long norm = tree.weight < kInf ? subgradient(tree) : 0;
  last_v = v;
  const double first_step = kInitialStepFraction * first.magnitude / n;
  double step = first_step;
  const int initial_period = std::min(std::max(n / 2, kMinInitialPeriod), std::max(s.max_initial_period, 1));
  int period = initial_period;
  bool initial_phase = true;
  for (; period > 0 && step > kFinalStepFraction * first_step && norm != 0 && out.iterations < s.max_iterations;
       period /= 2, step /= 2) {
    for (int p = 1; p <= period && norm != 0 && out.iterations < s.max_iterations; ++p) {
      for (int i = 0; i < n; ++i)
        if (v[u(i)] != 0) pi[u(i)] += step * (kCurrentWeight * v[u(i)] + kPreviousWeight * last_v[u(i)]);
      last_v = v;
      tree = one_tree(pi);
      ++out.iterations;
      if (!(tree.weight < kInf)) break;
      norm = subgradient(tree);
      const double w = tree.weight - 2.0 * penalty_sum(pi);
      if (w > best_w) {
        best_w = w;
        best_pi = pi;
        if (initial_phase) step *= 2;
        if (p == period && (period *= 2) > initial_period) period = initial_period;
      } else if (initial_phase && p > period / 2) {
        initial_phase = false;
        p = 0;
        step *= 0.75;
      }
    }
  }
  // The value is a complete-graph 1-tree in every case; π = 0 always counts. Its spanning tree is
  // kept for the witness (Prim is deterministic: the tree of the complete ascent is the same).
  std::vector<int> final_parent;
  OneTree final_tree = complete_one_tree(g, best_pi, &final_parent);
  double value = final_tree.weight - 2.0 * penalty_sum(best_pi);
  const auto tree_edges = [n](const OneTree& t, const std::vector<int>& parent) {
    std::vector<std::pair<int, int>> e;
    for (int v = 1; v < n; ++v) e.emplace_back(v, parent[u(v)]);
    e.emplace_back(t.leaf, t.other);
    return e;
  };
  if (witness && std::isfinite(value)) {
    witness->ascent_penalties = best_pi;
    witness->ascent_edges = tree_edges(final_tree, final_parent);
  }
  // The start counts as π = 0 does: the ascent's best on candidate edges may be worse on the
  // complete graph than where it began.
  if (start && !complete) {
    std::vector<int> start_parent;
    const OneTree start_tree = complete_one_tree(g, *start, &start_parent);
    const double w = start_tree.weight - 2.0 * penalty_sum(*start);
    if (w > value) value = w, final_tree = start_tree, final_parent = std::move(start_parent), best_pi = *start;
  }
  double magnitude = final_tree.magnitude + 2.0 * std::accumulate(best_pi.begin(), best_pi.end(), 0.0, [](double a, double b) {
                       return a + std::abs(b);
                     });
  const bool unpenalised = !(value >= first.weight);
  if (unpenalised) value = first.weight, magnitude = first.magnitude, final_tree = first, final_parent = mst_parent;
  if (witness && std::isfinite(value)) {
    witness->penalties = unpenalised ? std::vector<double>(u(n), 0.0) : best_pi;
    witness->edges = tree_edges(final_tree, final_parent);
    if (witness->ascent_edges.empty()) witness->ascent_penalties = witness->penalties, witness->ascent_edges = witness->edges;
  }
  out.is_tour = std::all_of(final_tree.degree.begin(), final_tree.degree.end(), [](int d) { return d == 2; });
  out.value = value - kRoundingMargin * magnitude;
  return out;
}

}  // namespace robotour
