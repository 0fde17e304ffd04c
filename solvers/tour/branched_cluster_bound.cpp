// The cluster graph's bound, split on the configurations of the points where its 1-tree enters
// by one configuration and leaves by another, best leaf first.
#include "solvers/tour/branched_cluster_bound.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <queue>
#include <utility>
#include <vector>

#include "solvers/tour/lower_bound_internal.hpp"

namespace robotour {

namespace {

using lower_bound_detail::u;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kFloatInf = std::numeric_limits<float>::infinity();
// A child's ascent starts from its parent's penalties, whose 1-tree differs in one point's
// edges, so it needs far fewer 1-trees than the root's.
constexpr int kChildAscentIterations = 60;
// A split is worth it where keeping one configuration for both edges costs more than this
// fraction of the mean edge: below it the two edges' configurations agree up to rounding.
constexpr double kLeastSplitGain = 1e-9;

using Members = std::shared_ptr<const std::vector<int>>;

struct Leaf {
  double value = -kInf;
  std::int64_t id = 0;  // creation order: ties of value are expanded oldest first
  std::vector<Members> allowed;
  std::vector<double> penalties;
  std::vector<std::pair<int, int>> tree;  // the 1-tree of the value, cluster pairs
};

struct LaterOrHigher {
  bool operator()(const std::shared_ptr<Leaf>& x, const std::shared_ptr<Leaf>& y) const {
    return x->value != y->value ? x->value > y->value : x->id > y->id;
  }
};

class Search {
 public:
  Search(const TourProblem& p, const AscentSettings& settings, double work)
      : n_(p.n_nodes()), m_(p.n_clusters()), settings_(settings), work_(work) {
    c_.assign(u(n_) * u(n_), kFloatInf);
    for (int a = 0; a < n_; ++a)
      for (int b = 0; b < n_; ++b) {
        if (p.cluster_of(a) == p.cluster_of(b)) continue;
        const double d = p.at(a, b);
        if (!(d < kInf)) continue;
        // Rounded down: a float below the cost keeps the bound valid.
        float f = static_cast<float>(d);
        if (static_cast<double>(f) > d) f = std::nextafter(f, -kFloatInf);
        c_[u(a) * u(n_) + u(b)] = f;
      }
    child_settings_ = settings;
    child_settings_.max_iterations = kChildAscentIterations;
  }

  // The least cost between two clusters' allowed nodes, its node pair.
  std::pair<double, std::pair<int, int>> least(const std::vector<int>& xs, const std::vector<int>& ys) {
    float best = kFloatInf;
    std::pair<int, int> at{-1, -1};
    for (int x : xs) {
      const float* row = &c_[u(x) * u(n_)];
      for (int y : ys)
        if (row[y] < best) best = row[y], at = {x, y};
    }
    spent_ += static_cast<double>(xs.size()) * static_cast<double>(ys.size());
    return {best == kFloatInf ? kInf : static_cast<double>(best), at};
  }

  // The cluster graph of a leaf's allowed nodes, symmetric.
  std::vector<double> graph(const std::vector<Members>& allowed) {
    std::vector<double> d(u(m_) * u(m_), kInf);
    for (int A = 0; A < m_; ++A)
      for (int B = A + 1; B < m_; ++B) d[u(A) * u(m_) + u(B)] = d[u(B) * u(m_) + u(A)] = least(*allowed[u(A)], *allowed[u(B)]).first;
    return d;
  }

  // Bounds a leaf on graph d, its ascent started from `start` (none: the root).
  void bound(Leaf& leaf, const std::vector<double>& d, const std::vector<double>* start, double floor) {
    const BoundGraph g{m_, [&d, this](int a, int b) { return d[u(a) * u(m_) + u(b)]; }, {}, {}};
    OneTreeWitness witness;
    const OneTreeBound hk = held_karp_bound(g, start ? child_settings_ : settings_, &witness, start);
    iterations_ += hk.iterations;
    spent_ += static_cast<double>(hk.iterations + 2) * m_ * m_;
    // A leaf's tours are among its parent's, so the parent's bound holds for them too.
    leaf.value = std::max(hk.value, floor);
    leaf.penalties = witness.penalties.empty() ? std::vector<double>(u(m_), 0.0) : witness.penalties;
    leaf.tree = witness.edges;
  }

  // The point to split and its two parts: where the 1-tree's edges at A are served best by
  // different configurations, the pair of A's edges that one configuration serves worst
  // together, and the configurations nearer each edge. Empty parts: nothing to split.
  struct Split {
    int cluster = -1;
    std::vector<int> first, second;
  };
  Split choose(const Leaf& leaf, const std::vector<double>& d, double mean_edge) {
    std::vector<std::vector<int>> incident(u(m_));
    for (const auto& [A, B] : leaf.tree) incident[u(A)].push_back(B), incident[u(B)].push_back(A);
    Split best;
    double best_gain = kLeastSplitGain * mean_edge;
    std::vector<std::vector<double>> extra;
    for (int A = 0; A < m_; ++A) {
      const std::vector<int>& xs = *leaf.allowed[u(A)];
      if (incident[u(A)].size() < 2 || xs.size() < 2) continue;
      // extra[k][i]: what serving edge k from configuration xs[i] costs above the edge's cost.
      extra.assign(incident[u(A)].size(), std::vector<double>(xs.size()));
      for (std::size_t k = 0; k < incident[u(A)].size(); ++k) {
        const int B = incident[u(A)][k];
        const double edge = d[u(A) * u(m_) + u(B)];
        for (std::size_t i = 0; i < xs.size(); ++i) extra[k][i] = least({xs[i]}, *leaf.allowed[u(B)]).first - edge;
      }
      for (std::size_t k = 0; k < extra.size(); ++k)
        for (std::size_t l = k + 1; l < extra.size(); ++l) {
          double gain = kInf;
          for (std::size_t i = 0; i < xs.size(); ++i) gain = std::min(gain, extra[k][i] + extra[l][i]);
          if (!(gain > best_gain) || !std::isfinite(gain)) continue;
          best_gain = gain;
          best.cluster = A;
          best.first.clear(), best.second.clear();
          for (std::size_t i = 0; i < xs.size(); ++i) (extra[k][i] <= extra[l][i] ? best.first : best.second).push_back(xs[i]);
        }
    }
    if (best.first.empty() || best.second.empty()) return {};
    return best;
  }

  // Where every point has one configuration for both its edges but neighbours disagree: the
  // configurations of all points chosen together along the 1-tree's spanning tree (a DP, each
  // tree edge charged what its two configurations cost above the edge's cost). Where the best
  // choice still pays on an edge, one end of it is split into the configurations that give
  // that edge its cost and the rest: the first part then shows the neighbour the disagreement
  // (the per-point check above sees it), the second raises the edge.
  Split choose_along_tree(const Leaf& leaf, const std::vector<double>& d, double mean_edge) {
    if (leaf.tree.size() < u(m_)) return {};
    // The witness lists (v, parent(v)) for v = 1..m−1, then the 1-tree's extra edge.
    std::vector<int> parent(u(m_), -1);
    std::vector<std::vector<int>> children(u(m_));
    for (int v = 1; v < m_; ++v) {
      const auto [x, y] = leaf.tree[u(v - 1)];
      if (x != v) return {};
      parent[u(v)] = y;
      children[u(y)].push_back(v);
    }
    // Post-order from the root 0.
    std::vector<int> order{0};
    for (std::size_t k = 0; k < order.size(); ++k)
      for (int c : children[u(order[k])]) order.push_back(c);
    // below[v][i]: the least charge of v's subtree with v at its allowed configuration i.
    std::vector<std::vector<double>> below(u(m_));
    std::vector<std::vector<int>> pick(u(m_));  // per v ≠ 0 and parent configuration j: v's best
    const auto charge = [&](int x, int y, int A, int B) {
      const double c = static_cast<double>(c_[u(x) * u(n_) + u(y)]);
      return c - d[u(A) * u(m_) + u(B)];
    };
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
      const int v = *it;
      const std::vector<int>& xs = *leaf.allowed[u(v)];
      below[u(v)].assign(xs.size(), 0.0);
      for (int c : children[u(v)]) {
        const std::vector<int>& ys = *leaf.allowed[u(c)];
        pick[u(c)].assign(xs.size(), 0);
        for (std::size_t i = 0; i < xs.size(); ++i) {
          double best = kInf;
          for (std::size_t j = 0; j < ys.size(); ++j) {
            const double t = charge(xs[i], ys[j], v, c) + below[u(c)][j];
            if (t < best) best = t, pick[u(c)][i] = static_cast<int>(j);
          }
          below[u(v)][i] += best;
        }
        spent_ += static_cast<double>(xs.size()) * static_cast<double>(ys.size());
      }
    }
    const auto root_best = std::min_element(below[0].begin(), below[0].end());
    if (!(*root_best > kLeastSplitGain * mean_edge) || !std::isfinite(*root_best)) return {};
    std::vector<int> at(u(m_), 0);
    at[0] = static_cast<int>(root_best - below[0].begin());
    for (int v : order)
      for (int c : children[u(v)]) at[u(c)] = pick[u(c)][u(at[u(v)])];
    // The edge that pays most, and an end of it with configurations on both sides of the split.
    Split best;
    double most = kLeastSplitGain * mean_edge;
    for (int v = 1; v < m_; ++v) {
      const int p = parent[u(v)];
      const double paid = charge((*leaf.allowed[u(p)])[u(at[u(p)])], (*leaf.allowed[u(v)])[u(at[u(v)])], p, v);
      if (!(paid > most)) continue;
      for (const auto& [A, B] : {std::pair{p, v}, std::pair{v, p}}) {
        Split split;
        split.cluster = A;
        const double edge = d[u(A) * u(m_) + u(B)];
        for (int x : *leaf.allowed[u(A)]) (least({x}, *leaf.allowed[u(B)]).first <= edge ? split.first : split.second).push_back(x);
        if (split.first.empty() || split.second.empty()) continue;
        most = paid;
        best = std::move(split);
        break;
      }
    }
    return best;
  }

  BranchedBound run(const std::vector<std::vector<int>>& members) {
    BranchedBound out;
    auto root = std::make_shared<Leaf>();
    root->id = next_id_++;
    for (const auto& nodes : members) root->allowed.push_back(std::make_shared<const std::vector<int>>(nodes));
    bound(*root, graph(root->allowed), nullptr, -kInf);
    out.root = root->value;
    if (!std::isfinite(root->value)) {
      out.value = root->value;
      out.iterations = iterations_;
      return out;
    }
    const double mean_edge = std::abs(root->value) / m_;
    std::priority_queue<std::shared_ptr<Leaf>, std::vector<std::shared_ptr<Leaf>>, LaterOrHigher> open;
    open.push(root);
    while (spent_ < work_) {
      const std::shared_ptr<Leaf> leaf = open.top();
      std::vector<double> d = graph(leaf->allowed);
      Split split = choose(*leaf, d, mean_edge);
      if (split.cluster < 0) split = choose_along_tree(*leaf, d, mean_edge);
      if (split.cluster < 0) {
        out.exhausted = true;
        break;
      }
      open.pop();
      ++out.expanded;
      for (const std::vector<int>* part : {&split.first, &split.second}) {
        auto child = std::make_shared<Leaf>();
        child->id = next_id_++;
        child->allowed = leaf->allowed;
        child->allowed[u(split.cluster)] = std::make_shared<const std::vector<int>>(*part);
        std::vector<double> cd = d;
        const int A = split.cluster;
        for (int B = 0; B < m_; ++B)
          if (B != A) cd[u(A) * u(m_) + u(B)] = cd[u(B) * u(m_) + u(A)] = least(*part, *child->allowed[u(B)]).first;
        bound(*child, cd, &leaf->penalties, leaf->value);
        // A part whose point no finite edge reaches holds no tour: it drops out of the minimum.
        if (child->value < kInf) open.push(std::move(child));
      }
      if (open.empty()) {  // no tour at all
        out.value = kInf;
        out.iterations = iterations_;
        return out;
      }
    }
    out.value = open.top()->value;
    out.iterations = iterations_;
    return out;
  }

 private:
  int n_, m_;
  AscentSettings settings_, child_settings_;
  double work_;
  double spent_ = 0.0;
  int iterations_ = 0;
  std::int64_t next_id_ = 0;
  std::vector<float> c_;
};

}  // namespace

BranchedBound branched_cluster_bound(const TourProblem& problem, const AscentSettings& settings, double work) {
  problem.validate();
  const int n = problem.n_nodes();
  if (problem.n_clusters() < 4 || problem.one_node_per_cluster() || !problem.closed || problem.start_cluster >= 0 ||
      static_cast<double>(n) * n > kBranchedBoundMaxPairs)
    return {};
  return Search(problem, settings, work).run(problem.cluster_nodes());
}

}  // namespace robotour
