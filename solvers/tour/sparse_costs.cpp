// CSR construction of the sparse node costs.
#include "solvers/tour/sparse_costs.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace robotour {

SparseCosts make_sparse_costs(int n, std::vector<ListedCost> pairs, std::function<double(int, int)> unlisted,
                              std::vector<std::vector<int>> neighbours, double largest, bool symmetric) {
  if (n < 0) throw std::invalid_argument("sparse costs: negative node count");
  if (!neighbours.empty() && static_cast<int>(neighbours.size()) != n)
    throw std::invalid_argument("sparse costs: " + std::to_string(neighbours.size()) + " neighbour lists for " +
                                std::to_string(n) + " nodes");
  for (const auto& [a, b, c] : pairs)
    if (a < 0 || b < 0 || a >= n || b >= n || std::isnan(c))
      throw std::invalid_argument("sparse costs: pair (" + std::to_string(a) + ", " + std::to_string(b) +
                                  ") out of range or NaN");
  for (const auto& row : neighbours)
    for (int v : row)
      if (v < 0 || v >= n) throw std::invalid_argument("sparse costs: neighbour " + std::to_string(v) + " out of range");
  std::stable_sort(pairs.begin(), pairs.end(), [](const ListedCost& l, const ListedCost& r) {
    return std::get<0>(l) != std::get<0>(r) ? std::get<0>(l) < std::get<0>(r) : std::get<1>(l) < std::get<1>(r);
  });
  pairs.erase(std::unique(pairs.begin(), pairs.end(),
                          [](const ListedCost& l, const ListedCost& r) {
                            return std::get<0>(l) == std::get<0>(r) && std::get<1>(l) == std::get<1>(r);
                          }),
              pairs.end());
  SparseCosts s;
  s.n = n;
  s.row_start.assign(static_cast<std::size_t>(n) + 1, 0);
  for (const auto& p : pairs) ++s.row_start[static_cast<std::size_t>(std::get<0>(p)) + 1];
  for (std::size_t a = 0; a < static_cast<std::size_t>(n); ++a) s.row_start[a + 1] += s.row_start[a];
  s.column.reserve(pairs.size());
  s.cost.reserve(pairs.size());
  for (const auto& [a, b, c] : pairs) {
    s.column.push_back(b);
    s.cost.push_back(c);
  }
  s.unlisted = std::move(unlisted);
  s.neighbours = std::move(neighbours);
  if (s.neighbours.empty()) {  // the listed successors
    s.neighbours.resize(static_cast<std::size_t>(n));
    for (std::size_t a = 0; a < static_cast<std::size_t>(n); ++a)
      s.neighbours[a].assign(s.column.begin() + static_cast<std::ptrdiff_t>(s.row_start[a]),
                             s.column.begin() + static_cast<std::ptrdiff_t>(s.row_start[a + 1]));
  }
  s.largest = largest;
  s.symmetric = symmetric;
  return s;
}

}  // namespace robotour
