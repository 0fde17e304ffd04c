#pragma once
// The symmetric TSP that the memetic machinery (2-opt, Or-opt, EAX) works on. A symmetric cost
// matrix is used as it is; an asymmetric one is embedded by the Jonker–Volgenant 2n-node
// transform: city i becomes the pair (i, i' = i + n) joined by an edge of cost −M, i'→j costs
// c(i, j), and in–in / out–out edges cost +M, so every good symmetric tour reads i, i', j, j', …
// and its cost is the asymmetric cost − n·M. Forbidden (+inf) transfers become a finite penalty
// larger than any finite tour, so every move still has a well-defined gain.
// Large planar instances use the planar form instead: no matrix, every distance computed from the
// coordinates, and neighbour lists from a grid (candidates.hpp), so memory is O(n·k), not O(n²).
#include <vector>

#include "solvers/tour/planar_metric.hpp"

namespace robotour {

struct SymmetricTsp {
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

  bool planar() const { return d.empty() && !x.empty(); }
  double dist(int a, int b) const {
    if (d.empty()) return planar_distance(metric, x[static_cast<std::size_t>(a)], y[static_cast<std::size_t>(a)],
                                          x[static_cast<std::size_t>(b)], y[static_cast<std::size_t>(b)]);
    return d[static_cast<std::size_t>(a) * static_cast<std::size_t>(n) + static_cast<std::size_t>(b)];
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

// City tour ↔ symmetric tour.
std::vector<int> to_symmetric_tour(const SymmetricTsp& tsp, const std::vector<int>& cities);
std::vector<int> to_city_tour(const SymmetricTsp& tsp, const std::vector<int>& tour);

}  // namespace robotour
