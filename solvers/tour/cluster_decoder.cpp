// Layered-graph DP that picks one node per cluster for a fixed cluster order.
#include "solvers/tour/cluster_decoder.hpp"

#include <cstdint>
#include <limits>

namespace robotour {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

ClusterDecoder::ClusterDecoder(const TourProblem& problem) : problem_(problem), nodes_of_(problem.cluster_nodes()) {}

// Finds the costs between consecutive layers of order[shift], order[shift+1], ... (cyclically)
// before the DP runs: a closed tour runs it once per node of its first layer over the same costs,
// and on sparse problems reading a cost (a search in the node's row, or the function of an
// unlisted pair) is what the DP spends its time on. The blocks stay cached by cluster pair, since
// the orders a GA decodes one after another share most of their consecutive pairs.
void ClusterDecoder::read_layer_costs(const std::vector<int>& order, int shift) {
  const int m = static_cast<int>(order.size());
  const auto cluster = [&](int t) { return order[static_cast<std::size_t>((shift + t) % m)]; };
  if (store_.size() > kMaxCachedCosts) {
    store_.clear();
    block_of_.clear();
  }
  const auto block = [&](int from, int to) {
    const std::uint64_t key = static_cast<std::uint64_t>(from) * static_cast<std::uint64_t>(nodes_of_.size()) +
                              static_cast<std::uint64_t>(to);
    const auto [it, inserted] = block_of_.try_emplace(key, store_.size());
    if (!inserted) return it->second;
    const std::vector<int>& prev = nodes_of_[static_cast<std::size_t>(from)];
    const std::vector<int>& cur = nodes_of_[static_cast<std::size_t>(to)];
    for (std::size_t i = 0; i < cur.size(); ++i)
      for (std::size_t j = 0; j < prev.size(); ++j) store_.push_back(problem_.at(prev[j], cur[i]));
    return it->second;
  };
  block_start_.assign(static_cast<std::size_t>(m) + 1, kNoBlock);
  for (int t = 1; t < m; ++t) block_start_[static_cast<std::size_t>(t)] = block(cluster(t - 1), cluster(t));
  // The closing transfer, last layer → first, is the block of that pair: [index in 0][index in m−1].
  if (problem_.closed && m >= 2) block_start_[static_cast<std::size_t>(m)] = block(cluster(m - 1), cluster(0));
}

// Cheapest path through the layers of read_layer_costs, starting at the node of index
// `start_index` in the first layer or, for open tours with start_index < 0, at any node of it.
// A closed tour adds the return to its start node.
double ClusterDecoder::layered_dp(const std::vector<int>& order, int shift, int start_index,
                                  std::vector<int>* nodes_out) {
  const int m = static_cast<int>(order.size());
  const auto layer = [&](int t) -> const std::vector<int>& {
    return nodes_of_[static_cast<std::size_t>(order[static_cast<std::size_t>((shift + t) % m)])];
  };
  if (parent_.size() < static_cast<std::size_t>(m)) parent_.resize(static_cast<std::size_t>(m));
  const std::vector<int>& first = layer(0);
  best_.assign(first.size(), 0.0);
  if (start_index >= 0)
    for (std::size_t i = 0; i < first.size(); ++i) best_[i] = static_cast<int>(i) == start_index ? 0.0 : kInf;
  for (int t = 1; t < m; ++t) {
    const std::size_t n_prev = layer(t - 1).size(), n_cur = layer(t).size();
    const double* block = store_.data() + block_start_[static_cast<std::size_t>(t)];
    next_best_.assign(n_cur, kInf);
    std::vector<int>& par = parent_[static_cast<std::size_t>(t)];
    par.assign(n_cur, 0);
    for (std::size_t i = 0; i < n_cur; ++i) {
      const double* row = block + i * n_prev;
      for (std::size_t j = 0; j < n_prev; ++j) {
        const double c = best_[j] + row[j];
        if (c < next_best_[i]) {
          next_best_[i] = c;
          par[i] = static_cast<int>(j);
        }
      }
    }
    best_.swap(next_best_);
  }
  const std::vector<int>& last = layer(m - 1);
  const std::size_t closing_start = block_start_[static_cast<std::size_t>(m)];
  const double* closing = start_index >= 0 && closing_start != kNoBlock
                              ? store_.data() + closing_start + static_cast<std::size_t>(start_index) * last.size()
                              : nullptr;
  double total = kInf;
  int end = 0;
  for (std::size_t i = 0; i < last.size(); ++i) {
    const double c = best_[i] + (closing ? closing[i] : 0.0);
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
    if (start_index >= 0 && m >= 1) (*nodes_out)[static_cast<std::size_t>(shift)] = first[static_cast<std::size_t>(start_index)];
  }
  return total;
}

double ClusterDecoder::decode(const std::vector<int>& order, std::vector<int>& nodes_out) {
  const int m = static_cast<int>(order.size());
  nodes_out.assign(order.size(), -1);
  if (m == 0) return 0.0;
  if (!problem_.closed) {
    read_layer_costs(order, 0);
    return layered_dp(order, 0, -1, &nodes_out);
  }
  // A cycle may start anywhere: start at the smallest cluster and try each of its nodes.
  int shift = 0;
  for (int t = 1; t < m; ++t)
    if (nodes_of_[static_cast<std::size_t>(order[static_cast<std::size_t>(t)])].size() <
        nodes_of_[static_cast<std::size_t>(order[static_cast<std::size_t>(shift)])].size())
      shift = t;
  read_layer_costs(order, shift);
  const int starts = static_cast<int>(nodes_of_[static_cast<std::size_t>(order[static_cast<std::size_t>(shift)])].size());
  double best = kInf;
  bool first = true;
  candidate_.assign(order.size(), -1);
  for (int s = 0; s < starts; ++s) {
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
