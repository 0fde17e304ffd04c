#pragma once
// The symmetric TSP that the memetic machinery (2-opt, Or-opt, EAX) works on. A symmetric cost
// matrix is used as it is; an asymmetric one is embedded by the Jonker–Volgenant 2n-node
// transform: city i becomes the pair (i, i' = i + n) joined by an edge of cost −M, i'→j costs
// c(i, j), and in–in / out–out edges cost +M, so every good symmetric tour reads i, i', j, j', …
// and its cost is the asymmetric cost − n·M. Forbidden (+inf) transfers become a finite penalty
// larger than any finite tour, so every move still has a well-defined gain.
// Large planar instances use the planar form instead: no matrix, every distance computed from the
// coordinates, and neighbour lists from a grid (candidates.hpp), so memory is O(n·k), not O(n²).
// The sparse form (the engine's sparse transfer matrix) holds only listed edges, each with its
// cost in both directions; any other edge is priced by `fallback` (a distance computed from
// coordinates, or any cost function; +inf from it means forbidden) or, without one, is the
// `forbidden` penalty, so tours stay on listed edges.
#include <algorithm>
#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include "solvers/tour/planar_metric.hpp"

namespace robotour {

struct SymmetricTsp {
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  int n = 0;                      // nodes of the symmetric problem
  int n_cities = 0;               // cities of the source matrix
  bool doubled = false;           // true for the 2n-node embedding of an asymmetric matrix
  double offset = 0.0;            // source cost = symmetric cost + offset
  double largest = 0.0;           // the scale of finite source costs the constants were built for
  double forbidden = 0.0;         // penalty that replaced +inf (source units)
  double big = 0.0;               // M of the doubled embedding
  double epsilon = 0.0;           // smallest gain that counts as an improvement
  int k = 0;                      // neighbour-list length
  std::vector<double> d;          // n × n, row-major (empty in the planar form)
  std::vector<int> neighbours;    // n × k, each row sorted by increasing distance
  std::vector<double> x, y;       // planar form: coordinates of the n cities
  PlanarMetric metric = PlanarMetric::euc_2d;
  // Sparse form: edges of node a are edge_to[edge_start[a] .. edge_start[a + 1]) (increasing),
  // with their costs; everything else costs fallback(a, b), or `forbidden` without a fallback.
  std::vector<std::size_t> edge_start;
  std::vector<int> edge_to;
  std::vector<double> edge_cost;
  std::function<double(int, int)> fallback;

  bool planar() const { return d.empty() && !x.empty(); }
  bool sparse() const { return d.empty() && x.empty(); }
  double dist(int a, int b) const {
    if (d.empty()) {
      if (!x.empty())
        return planar_distance(metric, x[static_cast<std::size_t>(a)], y[static_cast<std::size_t>(a)],
                               x[static_cast<std::size_t>(b)], y[static_cast<std::size_t>(b)]);
      return sparse_dist(a, b);
    }
    return d[static_cast<std::size_t>(a) * static_cast<std::size_t>(n) + static_cast<std::size_t>(b)];
  }
  double sparse_dist(int a, int b) const {
    if (a == b) return 0.0;
    if (!edge_start.empty()) {
      const auto first = edge_to.begin() + static_cast<std::ptrdiff_t>(edge_start[static_cast<std::size_t>(a)]);
      const auto last = edge_to.begin() + static_cast<std::ptrdiff_t>(edge_start[static_cast<std::size_t>(a) + 1]);
      const auto it = std::lower_bound(first, last, b);
      if (it != last && *it == b) return edge_cost[static_cast<std::size_t>(it - edge_to.begin())];
    }
    if (!fallback) return forbidden;
    const double c = fallback(a, b);
    return c < kInfinity ? c : forbidden;  // a forbidden (+inf) transfer costs the penalty
  }
  const int* neighbours_of(int a) const { return neighbours.data() + static_cast<std::size_t>(a) * static_cast<std::size_t>(k); }
  double tour_length(const std::vector<int>& tour) const;
  // Sets the source cost of city i → city j (+inf allowed); with the matrix symmetric (not
  // doubled) this also sets j → i. Not for the planar form (throws std::logic_error).
  void set_source_cost(int i, int j, double cost);
};

struct SymmetricTspOptions {
  int neighbours = 10;         // neighbour-list length (one more for the doubled embedding's partner)
  bool force_doubled = false;  // embed even if this matrix happens to be symmetric
  double min_largest = 0.0;    // build the constants for finite costs up to at least this magnitude
};

// Builds the symmetric problem of an n×n row-major cost matrix (diagonal ignored, +inf allowed).
SymmetricTsp make_symmetric_tsp(const std::vector<double>& cost, int n, const SymmetricTspOptions& options = {});

// The planar form of a symmetric instance given by coordinates and a TSPLIB metric whose order
// follows the Euclidean one (monotone_in_euclidean), with k-nearest neighbour lists (k < n).
SymmetricTsp make_planar_symmetric_tsp(std::vector<double> x, std::vector<double> y, PlanarMetric metric, int k);

// One listed edge of the sparse form: a ↔ b at `cost` (+inf allowed: forbidden).
struct SparseEdge {
  int a = 0, b = 0;
  double cost = 0.0;
};

// The sparse form over n cities: `edges` (each listed once or both ways, with equal costs;
// duplicates keep the first), `neighbours` n × k row-major (each row nearest first by dist),
// `fallback` for unlisted edges (empty: the forbidden penalty) and `largest`, the largest finite
// cost any edge can have (fallback included), which sizes the penalty. No n² storage.
SymmetricTsp make_sparse_symmetric_tsp(int n, const std::vector<SparseEdge>& edges, std::vector<int> neighbours, int k,
                                       std::function<double(int, int)> fallback, double largest);

// The doubled (2n-node) sparse form of an asymmetric instance over n cities: in-node i, out-node
// i + n, i–i' costs −M, every in–in and out–out pair +M, and i' → j costs cost(i, j), read through
// `cost` when asked, never during construction (+inf: forbidden), as in the matrix embedding.
// `neighbours` are n × k city lists (likely partners in either direction); a node's list is its
// partner, then the other-side nodes of those cities sorted by `rank` (city costs, called during
// construction only: the cost itself may not be callable yet). `largest` as for the sparse form.
// No n² storage.
SymmetricTsp make_sparse_doubled_tsp(int n, const std::vector<int>& neighbours, int k, std::function<double(int, int)> cost,
                                     const std::function<double(int, int)>& rank, double largest);

// City tour ↔ symmetric tour.
std::vector<int> to_symmetric_tour(const SymmetricTsp& tsp, const std::vector<int>& cities);
std::vector<int> to_city_tour(const SymmetricTsp& tsp, const std::vector<int>& tour);

}  // namespace robotour
