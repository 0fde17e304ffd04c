#include "solvers/tour/forest_path_maximum.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <utility>

namespace robotour {

void for_each_forest_path_maximum(int m, std::vector<std::tuple<double, int, int>> edges,
                                  const std::function<void(int x, int w, double largest)>& visit) {
  const auto u = [](int i) { return static_cast<std::size_t>(i); };
  std::sort(edges.begin(), edges.end());
  std::vector<int> root(u(m));
  for (int x = 0; x < m; ++x) root[u(x)] = x;
  const auto find = [&](int x) {
    while (root[u(x)] != x) x = root[u(x)] = root[u(root[u(x)])];
    return x;
  };
  std::vector<std::vector<std::pair<int, double>>> adjacent(u(m));
  for (const auto& [c, x, y] : edges) {
    const int rx = find(x), ry = find(y);
    if (rx == ry) continue;
    root[u(rx)] = ry;
    adjacent[u(x)].emplace_back(y, c);
    adjacent[u(y)].emplace_back(x, c);
  }
  std::vector<double> path(u(m));
  std::vector<int> stack, from(u(m));
  for (int x = 0; x < m; ++x) {
    from[u(x)] = -1;
    path[u(x)] = -std::numeric_limits<double>::infinity();
    stack.assign(1, x);
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (const auto& [w, c] : adjacent[u(v)]) {
        if (w == from[u(v)]) continue;
        from[u(w)] = v;
        path[u(w)] = std::max(path[u(v)], c);
        stack.push_back(w);
        if (w > x) visit(x, w, path[u(w)]);
      }
    }
  }
}

}  // namespace robotour
