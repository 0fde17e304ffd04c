#pragma once
// The sequencing problem of docs/sequencer.md (a generalised TSP over a cost matrix) and its solution type.
// Nodes are robot configurations, clusters are task points; a tour visits exactly one node of every
// cluster. Plain TSP is the special case of one node per cluster (an empty `cluster` vector).
// The costs are either a dense matrix or, for large problems, sparse node costs (listed pairs plus
// a function for the rest, sparse_costs.hpp); solvers read both through at().
#include <Eigen/Core>
#include <limits>
#include <memory>
#include <vector>

#include "solvers/tour/sparse_costs.hpp"

namespace robotour {

struct TourProblem {
  Eigen::MatrixXd cost;      // n_nodes × n_nodes, may be asymmetric, +inf = forbidden transfer
  std::shared_ptr<const SparseCosts> sparse;  // set: the costs live here and `cost` is empty
  std::vector<int> cluster;  // node → cluster id in [0, n_clusters); empty = one node per cluster
  bool closed = true;        // closed tour (cycle) or open path
  int start_cluster = -1;    // fixed first cluster (open or closed), -1 = free

  int n_nodes() const { return sparse ? sparse->n : static_cast<int>(cost.rows()); }
  double at(int a, int b) const { return sparse ? sparse->at(a, b) : cost(a, b); }
  int n_clusters() const;
  int cluster_of(int node) const { return cluster.empty() ? node : cluster[node]; }
  // True when every off-diagonal entry equals its transpose exactly (the diagonal is never used);
  // sparse costs: every listed pair's reverse costs the same, and the builder promises it for the rest.
  bool symmetric() const;
  // The largest finite |cost| of any off-diagonal pair (sparse: as declared by the builder), 0 if none.
  double largest_finite() const;
  // True when each cluster holds exactly one node (plain TSP).
  bool one_node_per_cluster() const;
  // The nodes of every cluster, in increasing node order.
  std::vector<std::vector<int>> cluster_nodes() const;
  // Throws std::invalid_argument for a non-square or NaN matrix, cluster ids out of range or empty
  // clusters, or a start cluster out of range. Every solver calls it first.
  void validate() const;
};

struct Tour {
  std::vector<int> order;  // clusters in visiting order (closed tours listed once, from the first)
  std::vector<int> nodes;  // chosen node per position of `order`
  double cost = std::numeric_limits<double>::infinity();
};

// Cost of visiting `nodes` in sequence (plus the closing transfer for a closed tour of ≥ 2 nodes).
double tour_cost(const TourProblem& problem, const std::vector<int>& nodes);

// Rotates a closed tour so that it starts at start_cluster (or at cluster 0 when the start is
// free), the canonical listing of every solver's output. Open tours are left as they are.
void rotate_to_canonical_start(const TourProblem& problem, Tour& tour);

// Throws std::invalid_argument unless `order` is a permutation of the clusters that, for a problem
// with a fixed start, begins at start_cluster (closed tours may be given in any rotation).
void check_cluster_order(const TourProblem& problem, const std::vector<int>& order);

}  // namespace robotour
