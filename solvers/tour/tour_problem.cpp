// TourProblem queries and checks, tour costs and the canonical rotation of closed tours.
#include "solvers/tour/tour_problem.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace robotour {

int TourProblem::n_clusters() const {
  if (cluster.empty()) return n_nodes();
  return *std::max_element(cluster.begin(), cluster.end()) + 1;
}

bool TourProblem::symmetric() const {
  if (sparse) {
    if (!sparse->symmetric) return false;
    for (int a = 0; a < sparse->n; ++a)
      for (std::size_t s = sparse->row_start[static_cast<std::size_t>(a)]; s < sparse->row_start[static_cast<std::size_t>(a) + 1]; ++s)
        if (sparse->at(sparse->column[s], a) != sparse->cost[s] && sparse->column[s] != a) return false;
    return true;
  }
  const int n = n_nodes();
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (cost(i, j) != cost(j, i)) return false;
  return true;
}

double TourProblem::largest_finite() const {
  if (sparse) return sparse->largest;
  double largest = 0.0;
  for (int i = 0; i < n_nodes(); ++i)
    for (int j = 0; j < n_nodes(); ++j)
      if (i != j && std::isfinite(cost(i, j))) largest = std::max(largest, std::abs(cost(i, j)));
  return largest;
}

bool TourProblem::one_node_per_cluster() const {
  if (cluster.empty()) return true;
  return n_clusters() == n_nodes();  // validate() guarantees no empty cluster
}

std::vector<std::vector<int>> TourProblem::cluster_nodes() const {
  std::vector<std::vector<int>> nodes(static_cast<std::size_t>(n_clusters()));
  for (int v = 0; v < n_nodes(); ++v) nodes[static_cast<std::size_t>(cluster_of(v))].push_back(v);
  return nodes;
}

void TourProblem::validate() const {
  if (sparse) {
    const SparseCosts& s = *sparse;
    if (cost.size() != 0) throw std::invalid_argument("tour problem: both a dense and a sparse cost matrix");
    if (s.n < 0 || s.row_start.size() != static_cast<std::size_t>(s.n) + 1 || s.cost.size() != s.column.size() ||
        s.row_start.back() != s.column.size() || s.neighbours.size() != static_cast<std::size_t>(s.n))
      throw std::invalid_argument("tour problem: inconsistent sparse cost rows");
    for (std::size_t i = 0; i < s.column.size(); ++i)
      if (s.column[i] < 0 || s.column[i] >= s.n || std::isnan(s.cost[i]) ||
          s.cost[i] == -std::numeric_limits<double>::infinity())
        throw std::invalid_argument("tour problem: a listed sparse cost is out of range, NaN or -inf");
  } else if (cost.rows() != cost.cols())
    throw std::invalid_argument("tour problem: cost matrix is " + std::to_string(cost.rows()) + "×" +
                                std::to_string(cost.cols()) + ", not square");
  const int n = n_nodes();
  for (int i = 0; i < (sparse ? 0 : n); ++i)
    for (int j = 0; j < n; ++j)
      if (i != j && (std::isnan(cost(i, j)) || cost(i, j) == -std::numeric_limits<double>::infinity()))
        throw std::invalid_argument("tour problem: cost(" + std::to_string(i) + ", " + std::to_string(j) +
                                    ") is NaN or -inf");
  if (!cluster.empty()) {
    if (static_cast<int>(cluster.size()) != n)
      throw std::invalid_argument("tour problem: " + std::to_string(cluster.size()) + " cluster ids for " +
                                  std::to_string(n) + " nodes");
    std::vector<int> count(static_cast<std::size_t>(n), 0);
    for (int c : cluster) {
      if (c < 0 || c >= n) throw std::invalid_argument("tour problem: cluster id " + std::to_string(c) + " out of range");
      ++count[static_cast<std::size_t>(c)];
    }
    const int m = n_clusters();
    for (int c = 0; c < m; ++c)
      if (count[static_cast<std::size_t>(c)] == 0)
        throw std::invalid_argument("tour problem: cluster " + std::to_string(c) + " has no node");
  }
  if (start_cluster < -1 || start_cluster >= n_clusters())
    throw std::invalid_argument("tour problem: start cluster " + std::to_string(start_cluster) + " out of range");
}

double tour_cost(const TourProblem& problem, const std::vector<int>& nodes) {
  const std::size_t n = nodes.size();
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) total += problem.at(nodes[i], nodes[i + 1]);
  if (problem.closed && n >= 2) total += problem.at(nodes[n - 1], nodes[0]);
  return total;
}

void rotate_to_canonical_start(const TourProblem& problem, Tour& tour) {
  if (!problem.closed || tour.order.empty()) return;
  const int first = problem.start_cluster >= 0 ? problem.start_cluster : 0;
  const auto it = std::find(tour.order.begin(), tour.order.end(), first);
  if (it == tour.order.end()) return;
  const auto shift = it - tour.order.begin();
  std::rotate(tour.order.begin(), tour.order.begin() + shift, tour.order.end());
  if (tour.nodes.size() == tour.order.size())
    std::rotate(tour.nodes.begin(), tour.nodes.begin() + shift, tour.nodes.end());
}

void check_cluster_order(const TourProblem& problem, const std::vector<int>& order) {
  const int m = problem.n_clusters();
  if (static_cast<int>(order.size()) != m)
    throw std::invalid_argument("tour order has " + std::to_string(order.size()) + " clusters, the problem " +
                                std::to_string(m));
  std::vector<char> seen(static_cast<std::size_t>(m), 0);
  for (int c : order) {
    if (c < 0 || c >= m || seen[static_cast<std::size_t>(c)])
      throw std::invalid_argument("tour order is not a permutation of the clusters");
    seen[static_cast<std::size_t>(c)] = 1;
  }
  if (!problem.closed && problem.start_cluster >= 0 && m > 0 && order.front() != problem.start_cluster)
    throw std::invalid_argument("open tour order does not begin at the start cluster");
}

}  // namespace robotour
