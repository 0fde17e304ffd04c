#pragma once
// Starting tours for the planar and the sparse (large) forms: a nearest-neighbour tour from a
// given city, using the neighbour lists first and, when every listed one is used, the grid's
// nearest remaining city (planar) or the lowest-numbered unused one (sparse: no coordinates).
// Random-order starts cost the local search O(n²) or worse at 10⁴ cities; these cost O(n) and
// leave it little to do, and different start cities keep the population diverse.
#include <vector>

#include "solvers/tour/candidates.hpp"
#include "solvers/tour/ga/ga_symmetric_tsp.hpp"

namespace robotour {

class PlanarStart {
 public:
  explicit PlanarStart(const SymmetricTsp& tsp);
  // A city tour (n_cities long) from city `start`.
  std::vector<int> nearest_neighbour_tour(int start);

 private:
  const SymmetricTsp& tsp_;
  PointGrid grid_;
  std::vector<char> used_;
};

}  // namespace robotour
