// The sparse symmetric form of the GA (solvers/tour/ga/) against the dense solver on the same
// instance: a tour of held edges only, as good within 0.5 %, and the fallback for unlisted edges.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstddef>
#include <set>
#include <utility>
#include <vector>

#include "solvers/tour/ga/ga.hpp"
#include "solvers/tour/ga/ga_symmetric_tsp.hpp"
#include "solvers/tour/nearest_points.hpp"
#include "tests/support/random_cube_points.hpp"

using namespace robotour;
using robotour::test_support::random_points;

TEST(SparseSymmetricTsp, MatchesTheDenseSolverOnNeighbourEdges) {
  // 150 random points in the plane, Euclidean costs: the sparse form holds only the 10-nearest
  // edges (others the penalty); its tour must be a tour of held edges and as good as the dense
  // GA's on the full matrix within 0.5 % (optimal tours of random points use near neighbours).
  const int n = 150;
  auto pts = random_points(n, 11);
  for (auto& p : pts) p.z() = 0.0;
  std::vector<double> cost(static_cast<std::size_t>(n) * n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) cost[static_cast<std::size_t>(a) * n + b] = (pts[static_cast<std::size_t>(a)] - pts[static_cast<std::size_t>(b)]).norm();
  const auto lists = nearest_other_points(pts, 10);
  std::vector<SparseEdge> edges;
  std::vector<int> flat;
  for (int a = 0; a < n; ++a)
    for (int b : lists[static_cast<std::size_t>(a)]) {
      edges.push_back({a, b, cost[static_cast<std::size_t>(a) * n + b]});
      flat.push_back(b);
    }
  const SymmetricTsp sparse = make_sparse_symmetric_tsp(n, edges, flat, 10, {}, 3.0);
  EXPECT_TRUE(sparse.sparse());
  EXPECT_EQ(sparse.dist(0, lists[0][0]), cost[static_cast<std::size_t>(lists[0][0])]);
  GaSettings ga;
  ga.islands = 2;
  ga.population = 24;
  ga.generations = 300;
  ga.stall_generations = 60;
  ga.time_limit = 120;
  const GaResult s = solve_symmetric_tsp(sparse, ga);
  std::set<std::pair<int, int>> held;
  for (const SparseEdge& e : edges) held.insert({e.a, e.b}), held.insert({e.b, e.a});
  for (int i = 0; i < n; ++i) EXPECT_TRUE(held.count({s.best.order[static_cast<std::size_t>(i)], s.best.order[static_cast<std::size_t>((i + 1) % n)]}));
  TourProblem dense;
  dense.cost = Eigen::Map<const Eigen::MatrixXd>(cost.data(), n, n);
  const GaResult d = solve_tour(dense, ga);
  EXPECT_LE(s.best.cost, d.best.cost * 1.005);
  // Unlisted edges fall back to the penalty, or to the given function.
  EXPECT_EQ(sparse.dist(0, 0), 0.0);
  const SymmetricTsp with_fallback = make_sparse_symmetric_tsp(n, {}, flat, 10, [](int a, int b) { return a + b + 0.5; }, 400.0);
  EXPECT_EQ(with_fallback.dist(3, 4), 7.5);
}
