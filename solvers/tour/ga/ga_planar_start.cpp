// Nearest-neighbour tours on the planar and the sparse form (city tours: for the doubled sparse
// form, a city's successors are read from its out-node's list).
#include "solvers/tour/ga/ga_planar_start.hpp"

#include <algorithm>

namespace robotour {

PlanarStart::PlanarStart(const SymmetricTsp& tsp) : tsp_(tsp), grid_(tsp.x, tsp.y), used_(static_cast<std::size_t>(tsp.n_cities), 0) {}

std::vector<int> PlanarStart::nearest_neighbour_tour(int start) {
  const int n = tsp_.n_cities;
  std::fill(used_.begin(), used_.end(), 0);
  if (tsp_.planar()) grid_.restore_all();
  std::vector<int> tour;
  tour.reserve(static_cast<std::size_t>(n));
  int cur = start;
  int cursor = 0;
  while (true) {
    tour.push_back(cur);
    used_[static_cast<std::size_t>(cur)] = 1;
    if (tsp_.planar()) grid_.remove(cur);
    if (static_cast<int>(tour.size()) == n) break;
    int next = -1;
    // Sorted by distance: the first unused is the nearest (the doubled form's out-node list holds
    // its partner first and the successors' in-nodes, whose numbers are the cities').
    const int* nb = tsp_.neighbours_of(tsp_.doubled ? cur + n : cur);
    for (int t = tsp_.doubled ? 1 : 0; t < tsp_.k && next < 0; ++t)
      if (!used_[static_cast<std::size_t>(nb[t])]) next = nb[t];
    if (next < 0 && tsp_.planar()) next = grid_.nearest_remaining(cur);
    // Sparse form (no coordinates): the lowest-numbered unused city; the cursor only moves up.
    while (next < 0 && used_[static_cast<std::size_t>(cursor)]) ++cursor;
    if (next < 0) next = cursor;
    cur = next;
  }
  return tour;
}

}  // namespace robotour
