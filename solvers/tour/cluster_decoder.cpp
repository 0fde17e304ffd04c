// Layered-graph DP that picks one node per cluster for a fixed cluster order.
#include "solvers/tour/cluster_decoder.hpp"

#include <limits>

namespace robotour {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

ClusterDecoder::ClusterDecoder(const TourProblem& problem) : problem_(problem), nodes_of_(problem.cluster_nodes()) {}

// Cheapest path through the layers order[shift], order[shift+1], ... (cyclically), starting at
// start_node (a node of order[shift]) or, for open tours with start_node < 0, at any node of the
// first layer. A closed tour adds the return to start_node.
double ClusterDecoder::layered_dp(const std::vector<int>& order, int shift, int start_node,
                                  std::vector<int>* nodes_out) {
  const int m = static_cast<int>(order.size());
  const auto layer = [&](int t) -> const std::vector<int>& {
    return nodes_of_[static_cast<std::size_t>(order[static_cast<std::size_t>((shift + t) % m)])];
  };
  if (parent_.size() < static_cast<std::size_t>(m)) parent_.resize(static_cast<std::size_t>(m));
  const std::vector<int>& first = layer(0);
  best_.assign(first.size(), 0.0);
  if (start_node >= 0)
    for (std::size_t i = 0; i < first.size(); ++i) best_[i] = first[i] == start_node ? 0.0 : kInf;
  for (int t = 1; t < m; ++t) {
    const std::vector<int>& prev = layer(t - 1);
    const std::vector<int>& cur = layer(t);
    next_best_.assign(cur.size(), kInf);
    std::vector<int>& par = parent_[static_cast<std::size_t>(t)];
    par.assign(cur.size(), 0);
    for (std::size_t i = 0; i < cur.size(); ++i)
      for (std::size_t j = 0; j < prev.size(); ++j) {
        const double c = best_[j] + problem_.at(prev[j], cur[i]);
        if (c < next_best_[i]) {
          next_best_[i] = c;
          par[i] = static_cast<int>(j);
        }
      }
    best_.swap(next_best_);
  }
  const std::vector<int>& last = layer(m - 1);
  double total = kInf;
  int end = 0;
  for (std::size_t i = 0; i < last.size(); ++i) {
    const double c = best_[i] + (problem_.closed && m >= 2 ? problem_.at(last[i], start_node) : 0.0);
    if (c < total) {
      total = c;
      end = static_cast<int>(i);
    }
  }
  if (nodes_out) {
    int idx = end;
    for (int t = m - 1; t >= 0; --t) {
      (*nodes_out)[static_cast<std::size_t>((shift + t) % m)] = layer(t)[static_cast<std::size_t>(idx)];
      if (t > 0) idx = parent_[static_cast<std::size_t>(t)][static_cast<std::size_t>(idx)];
    }
    if (start_node >= 0 && m >= 1) (*nodes_out)[static_cast<std::size_t>(shift)] = start_node;
  }
  return total;
}

double ClusterDecoder::decode(const std::vector<int>& order, std::vector<int>& nodes_out) {
  const int m = static_cast<int>(order.size());
  nodes_out.assign(order.size(), -1);
  if (m == 0) return 0.0;
  if (!problem_.closed) {
    return layered_dp(order, 0, -1, &nodes_out);
  }
  // A cycle may start anywhere: start at the smallest cluster and try each of its nodes.
  int shift = 0;
  for (int t = 1; t < m; ++t)
    if (nodes_of_[static_cast<std::size_t>(order[static_cast<std::size_t>(t)])].size() <
        nodes_of_[static_cast<std::size_t>(order[static_cast<std::size_t>(shift)])].size())
      shift = t;
  const std::vector<int>& starts = nodes_of_[static_cast<std::size_t>(order[static_cast<std::size_t>(shift)])];
  double best = kInf;
  bool first = true;
  candidate_.assign(order.size(), -1);
  for (int s : starts) {
    const double c = layered_dp(order, shift, s, &candidate_);
    if (first || c < best) {
      best = c;
      nodes_out = candidate_;
      first = false;
    }
  }
  return best;
}

Tour decode_nodes(const TourProblem& problem, const std::vector<int>& order) {
  problem.validate();
  check_cluster_order(problem, order);
  ClusterDecoder decoder(problem);
  Tour tour;
  tour.order = order;
  tour.cost = decoder.decode(order, tour.nodes);
  return tour;
}

}  // namespace robotour
