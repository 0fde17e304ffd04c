#pragma once
// The pricing rule both priced bounds apply (priced_lower_bound.cpp, priced_cluster_bound.cpp):
// an edge whose cost is at or above the largest edge on the path between its ends in a minimum
// spanning forest closes a cycle it does not shorten, so only the pairs below that largest edge
// can enter the tree and are worth pricing.
#include <functional>
#include <tuple>
#include <vector>

namespace robotour {

// The minimum spanning forest (Kruskal) of `edges` (cost, x, y) over nodes 0..m−1, and for every
// pair x < w joined in it the largest edge cost on the forest path between them, handed to
// visit(x, w, largest) in a fixed order (x ascending, then depth first from x).
void for_each_forest_path_maximum(int m, std::vector<std::tuple<double, int, int>> edges,
                                  const std::function<void(int x, int w, double largest)>& visit);

}  // namespace robotour
