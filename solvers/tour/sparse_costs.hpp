#pragma once
// Node-level costs of a tour problem without an n × n matrix (docs/sequencer.md, "sparse
// clustered sequencing"): the listed pairs in CSR rows, every other pair priced by a function (a
// penalty, or a cost computed from coordinates), and per node a short list of the partners a
// good tour is likely to use, from which the GA builds its cluster-level neighbour lists.
// Memory is O(listed pairs + n·k), so thousands of points with several IK configurations each
// fit where an n² matrix would not.
#include <algorithm>
#include <cstddef>
#include <functional>
#include <limits>
#include <tuple>
#include <vector>

namespace robotour {

struct SparseCosts {
  int n = 0;                              // nodes
  std::vector<std::size_t> row_start;     // listed pairs of node a: column[row_start[a] .. row_start[a + 1])
  std::vector<int> column;                // successors, increasing within a row
  std::vector<double> cost;               // their costs (+inf: forbidden)
  std::function<double(int, int)> unlisted;  // cost of any other pair; empty: +inf
  // Optional: a cheaper value ≤ unlisted(a, b), so that a search may skip a pair it could not use
  // at that value without computing its cost (the complete-graph 1-trees of the lower bound).
  std::function<double(int, int)> unlisted_floor;
  std::vector<std::vector<int>> neighbours;  // per node: likely partners (either direction), any order
  double largest = 0.0;  // the largest finite |cost| any pair can have (sizes the GA's penalties)
  bool symmetric = false;  // the builder's promise that unlisted(a, b) == unlisted(b, a)

  // The index of a → b in column / cost, or npos when the pair is not listed.
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
  std::size_t slot(int a, int b) const {
    const auto first = column.begin() + static_cast<std::ptrdiff_t>(row_start[static_cast<std::size_t>(a)]);
    const auto last = column.begin() + static_cast<std::ptrdiff_t>(row_start[static_cast<std::size_t>(a) + 1]);
    const auto it = std::lower_bound(first, last, b);
    return it != last && *it == b ? static_cast<std::size_t>(it - column.begin()) : npos;
  }
  double at(int a, int b) const {
    const std::size_t s = slot(a, b);
    if (s != npos) return cost[s];
    return unlisted ? unlisted(a, b) : std::numeric_limits<double>::infinity();
  }
  // ≤ at(a, b): the listed cost, else unlisted_floor (or the cost itself without one).
  double floor_at(int a, int b) const {
    const std::size_t s = slot(a, b);
    if (s != npos) return cost[s];
    if (unlisted_floor) return unlisted_floor(a, b);
    return unlisted ? unlisted(a, b) : std::numeric_limits<double>::infinity();
  }
  std::size_t listed() const { return column.size(); }
};

using ListedCost = std::tuple<int, int, double>;  // (from, to, cost)

// Builds the CSR rows of `pairs` (any order; a repeated pair keeps its first cost); empty
// `neighbours` default to each node's listed successors. Throws
// std::invalid_argument for a node out of range or a NaN cost.
SparseCosts make_sparse_costs(int n, std::vector<ListedCost> pairs, std::function<double(int, int)> unlisted,
                              std::vector<std::vector<int>> neighbours, double largest, bool symmetric);

}  // namespace robotour
