// Baseline matrices of the paper (distance, angular travel) and the nearest-neighbour tour.
#include "solvers/tour/baseline_tours.hpp"

#include <limits>

namespace robotour {

Eigen::MatrixXd euclidean_matrix(const std::vector<Eigen::Vector3d>& points) {
  const auto n = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j)
      d(i, j) = d(j, i) = (points[static_cast<std::size_t>(i)] - points[static_cast<std::size_t>(j)]).norm();
  return d;
}

std::vector<int> nearest_neighbour_order(const TourProblem& problem, int first_cluster) {
  const int m = problem.n_clusters();
  const int n = problem.n_nodes();
  std::vector<int> order;
  if (m == 0) return order;
  std::vector<char> visited(static_cast<std::size_t>(m), 0);
  // Start at the node of the first cluster with the cheapest outgoing transfer.
  int current = -1;
  double best_out = std::numeric_limits<double>::infinity();
  for (int v = 0; v < n; ++v) {
    if (problem.cluster_of(v) != first_cluster) continue;
    double out = std::numeric_limits<double>::infinity();
    for (int w = 0; w < n; ++w)
      if (problem.cluster_of(w) != first_cluster && problem.at(v, w) < out) out = problem.at(v, w);
    if (current < 0 || out < best_out) {
      current = v;
      best_out = out;
    }
  }
  order.push_back(first_cluster);
  visited[static_cast<std::size_t>(first_cluster)] = 1;
  for (int step = 1; step < m; ++step) {
    int next = -1;
    double best = std::numeric_limits<double>::infinity();
    // Sparse costs: the current node's likely partners first; all nodes only when every one of
    // them is visited (so O(m·k) steps, not O(m·n), on a large problem). Ties go to the lowest
    // node, as in the full scan.
    if (problem.sparse)
      for (int w : problem.sparse->neighbours[static_cast<std::size_t>(current)]) {
        if (visited[static_cast<std::size_t>(problem.cluster_of(w))]) continue;
        const double c = problem.at(current, w);
        if (next < 0 || c < best || (c == best && w < next)) next = w, best = c;
      }
    const bool scan_all = next < 0;
    for (int w = 0; w < n && scan_all; ++w) {
      if (visited[static_cast<std::size_t>(problem.cluster_of(w))]) continue;
      if (next < 0 || problem.at(current, w) < best) {
        next = w;
        best = problem.at(current, w);
      }
    }
    current = next;
    order.push_back(problem.cluster_of(next));
    visited[static_cast<std::size_t>(problem.cluster_of(next))] = 1;
  }
  return order;
}

}  // namespace robotour
