// Construction of the symmetric working problem (direct or 2n-node embedding) and its neighbour
// lists, and the conversions between city tours and symmetric tours.
#include "solvers/tour/ga/ga_symmetric_tsp.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "solvers/tour/candidates.hpp"

namespace robotour {

double SymmetricTsp::tour_length(const std::vector<int>& tour) const {
  double total = 0.0;
  for (std::size_t i = 0; i < tour.size(); ++i) total += dist(tour[i], tour[(i + 1) % tour.size()]);
  return total;
}

void SymmetricTsp::set_source_cost(int i, int j, double cost) {
  if (d.empty()) throw std::logic_error("SymmetricTsp::set_source_cost on the planar form (no matrix)");
  const double v = std::isfinite(cost) ? cost : forbidden;
  const std::size_t nn = static_cast<std::size_t>(n);
  const auto at = [&](int a, int b) -> double& { return d[static_cast<std::size_t>(a) * nn + static_cast<std::size_t>(b)]; };
  if (doubled) {
    at(i + n_cities, j) = v;  // out-node of i to in-node of j
    at(j, i + n_cities) = v;
  } else {
    at(i, j) = v;
    at(j, i) = v;
  }
}

namespace {

// Writes every entry of the working matrix from the source matrix with the constants already in s.
void fill_costs(SymmetricTsp& s, const std::vector<double>& cost) {
  const int n = s.n_cities;
  const auto c = [&](int i, int j) {
    const double v = cost[static_cast<std::size_t>(i) * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)];
    return std::isfinite(v) ? v : s.forbidden;
  };
  const std::size_t nn = static_cast<std::size_t>(s.n);
  if (!s.doubled) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) s.d[static_cast<std::size_t>(i) * nn + static_cast<std::size_t>(j)] = i == j ? 0.0 : c(i, j);
    return;
  }
  for (int a = 0; a < s.n; ++a)
    for (int b = 0; b < s.n; ++b) {
      const bool a_out = a >= n, b_out = b >= n;
      const int ca = a % n, cb = b % n;
      double v;
      if (a == b) v = 0.0;
      else if (ca == cb) v = -s.big;
      else if (a_out == b_out) v = s.big;
      else v = a_out ? c(ca, cb) : c(cb, ca);
      s.d[static_cast<std::size_t>(a) * nn + static_cast<std::size_t>(b)] = v;
    }
}

}  // namespace

SymmetricTsp make_symmetric_tsp(const std::vector<double>& cost, int n, const SymmetricTspOptions& options) {
  SymmetricTsp s;
  s.n_cities = n;
  const auto c = [&](int i, int j) { return cost[static_cast<std::size_t>(i) * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)]; };
  double largest = options.min_largest;
  bool symmetric = true;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      if (std::isfinite(c(i, j))) largest = std::max(largest, std::abs(c(i, j)));
      if (c(i, j) != c(j, i)) symmetric = false;
    }
  if (largest == 0.0) largest = 1.0;  // an all-zero matrix: any scale will do
  s.largest = largest;
  s.forbidden = 2.0 * (n + 1) * largest + largest;
  s.doubled = !symmetric || options.force_doubled;
  s.n = s.doubled ? 2 * n : n;
  // M must exceed the cost of any 2n edges of the source, so that dropping a partner edge never pays.
  s.big = s.doubled ? 4.0 * (2 * n + 2) * s.forbidden : 0.0;
  s.offset = n * s.big;
  const std::size_t nn = static_cast<std::size_t>(s.n);
  s.d.assign(nn * nn, 0.0);
  fill_costs(s, cost);
  // Gains are sums of a few entries; rounding stays far below this threshold.
  s.epsilon = 1e-12 * std::max(s.forbidden, s.big) + 1e-9 * largest;
  s.k = std::min(options.neighbours + (s.doubled ? 1 : 0), s.n - 1);
  s.neighbours.assign(nn * static_cast<std::size_t>(std::max(s.k, 0)), 0);
  std::vector<int> others(nn);
  for (int a = 0; a < s.n; ++a) {
    std::iota(others.begin(), others.end(), 0);
    std::swap(others[static_cast<std::size_t>(a)], others.back());
    others.pop_back();
    std::partial_sort(others.begin(), others.begin() + s.k, others.end(),
                      [&](int x, int y) { return s.dist(a, x) < s.dist(a, y) || (s.dist(a, x) == s.dist(a, y) && x < y); });
    std::copy(others.begin(), others.begin() + s.k, s.neighbours.begin() + static_cast<std::ptrdiff_t>(a) * s.k);
    others.resize(nn);
  }
  return s;
}

SymmetricTsp make_planar_symmetric_tsp(std::vector<double> x, std::vector<double> y, PlanarMetric metric, int k) {
  const int n = static_cast<int>(x.size());
  if (n < 2 || y.size() != x.size()) throw std::invalid_argument("planar TSP: need ≥ 2 cities with x and y each");
  if (!monotone_in_euclidean(metric)) throw std::invalid_argument("planar TSP: the metric must follow Euclidean order");
  if (k < 1 || k >= n) throw std::invalid_argument("planar TSP: need 1 ≤ k < n neighbours");
  SymmetricTsp s;
  s.n = s.n_cities = n;
  s.metric = metric;
  // The largest finite distance is at most the bounding box's diagonal (rounded up by the metric).
  const auto [xmin, xmax] = std::minmax_element(x.begin(), x.end());
  const auto [ymin, ymax] = std::minmax_element(y.begin(), y.end());
  s.largest = std::max(1.0, planar_distance(metric, *xmin, *ymin, *xmax, *ymax) + 1.0);
  s.forbidden = 2.0 * (n + 1) * s.largest + s.largest;  // as make_symmetric_tsp (no forbidden edges here)
  s.epsilon = 1e-12 * s.forbidden + 1e-9 * s.largest;
  s.k = k;
  s.neighbours = nearest_neighbour_lists(x, y, k);
  s.x = std::move(x);
  s.y = std::move(y);
  return s;
}

SymmetricTsp make_sparse_symmetric_tsp(int n, const std::vector<SparseEdge>& edges, std::vector<int> neighbours, int k,
                                       std::function<double(int, int)> fallback, double largest) {
  if (n < 2) throw std::invalid_argument("sparse TSP: need ≥ 2 cities");
  if (k < 1 || k >= n || neighbours.size() != static_cast<std::size_t>(n) * static_cast<std::size_t>(k))
    throw std::invalid_argument("sparse TSP: need n × k neighbour lists with 1 ≤ k < n");
  SymmetricTsp s;
  s.n = s.n_cities = n;
  s.largest = std::max(largest, 1e-12);
  s.forbidden = 2.0 * (n + 1) * s.largest + s.largest;  // as make_symmetric_tsp
  s.epsilon = 1e-12 * s.forbidden + 1e-9 * s.largest;
  s.k = k;
  s.neighbours = std::move(neighbours);
  s.fallback = std::move(fallback);
  // Both directions of every edge, sorted by (from, to); the first listing of a pair wins.
  std::vector<std::pair<std::pair<int, int>, double>> both;
  both.reserve(2 * edges.size());
  for (const SparseEdge& e : edges) {
    if (e.a < 0 || e.b < 0 || e.a >= n || e.b >= n || e.a == e.b) throw std::invalid_argument("sparse TSP: edge out of range");
    const double c = std::isfinite(e.cost) ? e.cost : s.forbidden;
    both.push_back({{e.a, e.b}, c});
    both.push_back({{e.b, e.a}, c});
  }
  std::stable_sort(both.begin(), both.end(), [](const auto& l, const auto& r) { return l.first < r.first; });
  both.erase(std::unique(both.begin(), both.end(), [](const auto& l, const auto& r) { return l.first == r.first; }), both.end());
  s.edge_start.assign(static_cast<std::size_t>(n) + 1, 0);
  for (const auto& e : both) ++s.edge_start[static_cast<std::size_t>(e.first.first) + 1];
  for (std::size_t a = 0; a < static_cast<std::size_t>(n); ++a) s.edge_start[a + 1] += s.edge_start[a];
  s.edge_to.reserve(both.size());
  s.edge_cost.reserve(both.size());
  for (const auto& e : both) {
    s.edge_to.push_back(e.first.second);
    s.edge_cost.push_back(e.second);
  }
  return s;
}

SymmetricTsp make_sparse_doubled_tsp(int n, const std::vector<int>& neighbours, int k, std::function<double(int, int)> cost,
                                     const std::function<double(int, int)>& rank, double largest) {
  if (n < 2) throw std::invalid_argument("sparse TSP: need ≥ 2 cities");
  if (k < 1 || k >= n || neighbours.size() != static_cast<std::size_t>(n) * static_cast<std::size_t>(k))
    throw std::invalid_argument("sparse TSP: need n × k neighbour lists with 1 ≤ k < n");
  SymmetricTsp s;
  s.n_cities = n;
  s.n = 2 * n;
  s.doubled = true;
  s.largest = std::max(largest, 1e-12);
  s.forbidden = 2.0 * (n + 1) * s.largest + s.largest;  // the constants of make_symmetric_tsp
  s.big = 4.0 * (2 * n + 2) * s.forbidden;
  s.offset = n * s.big;
  s.epsilon = 1e-12 * s.big + 1e-9 * s.largest;
  s.fallback = [n, big = s.big, cost = std::move(cost)](int a, int b) {
    const bool a_out = a >= n, b_out = b >= n;
    if (a % n == b % n) return -big;
    if (a_out == b_out) return big;
    return a_out ? cost(a - n, b) : cost(b - n, a);
  };
  s.k = k + 1;
  s.neighbours.reserve(static_cast<std::size_t>(s.n) * static_cast<std::size_t>(s.k));
  // The local search stops at the first neighbour that is not nearer than the current successor,
  // so each row must be sorted: out-node i' by rank(i, j), in-node i by rank(j, i).
  std::vector<int> row;
  for (int a = 0; a < s.n; ++a) {
    const int city = a % n;
    const bool out = a >= n;
    row.assign(neighbours.begin() + static_cast<std::ptrdiff_t>(city) * k, neighbours.begin() + static_cast<std::ptrdiff_t>(city + 1) * k);
    std::stable_sort(row.begin(), row.end(), [&](int x, int y) {
      return out ? rank(city, x) < rank(city, y) : rank(x, city) < rank(y, city);
    });
    s.neighbours.push_back(out ? city : city + n);  // the partner (−M) is always nearest
    for (int c : row) s.neighbours.push_back(out ? c : c + n);
  }
  return s;
}

std::vector<int> to_symmetric_tour(const SymmetricTsp& tsp, const std::vector<int>& cities) {
  if (!tsp.doubled) return cities;
  std::vector<int> tour;
  tour.reserve(static_cast<std::size_t>(tsp.n));
  for (int c : cities) {
    tour.push_back(c);
    tour.push_back(c + tsp.n_cities);
  }
  return tour;
}

std::vector<int> to_city_tour(const SymmetricTsp& tsp, const std::vector<int>& tour) {
  if (!tsp.doubled) return tour;
  const int n = tsp.n;
  int p = 0;
  while (tour[static_cast<std::size_t>(p)] >= tsp.n_cities) ++p;
  // Direction in which an in-node is followed by its own out-node.
  const int step = tour[static_cast<std::size_t>((p + 1) % n)] == tour[static_cast<std::size_t>(p)] + tsp.n_cities ? 1 : n - 1;
  std::vector<int> cities;
  cities.reserve(static_cast<std::size_t>(tsp.n_cities));
  for (int t = 0; t < n; ++t) {
    const int v = tour[static_cast<std::size_t>((p + t * step) % n)];
    if (v < tsp.n_cities) cities.push_back(v);
  }
  return cities;
}

}  // namespace robotour
