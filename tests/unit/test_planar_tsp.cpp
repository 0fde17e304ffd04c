// The sparse (planar) sequencer path: the planar working problem against the dense matrix, EAX
// gains on the planar form, and the sparse GA against the dense one on the same points. Its grid
// nearest-neighbour queries are test_candidates.cpp's, `robotour tsp`'s sparse options
// test_tsp_cli.cpp's.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "io/tsplib.hpp"
#include "solvers/tour/ga/ga.hpp"
#include "solvers/tour/ga/ga_eax.hpp"
#include "solvers/tour/ga/ga_planar_start.hpp"
#include "solvers/tour/ga/ga_symmetric_tsp.hpp"
#include "solvers/tour/local_search.hpp"
#include "tests/support/planar_points.hpp"

using namespace robotour;
using robotour::test_support::Points;
using robotour::test_support::random_points;
using robotour::test_support::write_tsp;

TEST(PlanarTsp, DistancesMatchTheDenseMatrixAndEaxGainsAreExact) {
  std::mt19937 rng(11);
  const Points p = random_points(rng, 300);
  TsplibInstance inst = read_tsplib_instance(write_tsp("planar300.tsp", p));
  const SymmetricTsp tsp = make_planar_symmetric_tsp(inst.x, inst.y, *inst.metric, 10);
  ASSERT_TRUE(tsp.planar());
  for (int i = 0; i < 300; i += 7)
    for (int j = 0; j < 300; j += 5)
      if (i != j) {
        ASSERT_EQ(tsp.dist(i, j), inst.problem.cost(i, j));
      }
  PlanarStart start(tsp);
  LocalSearch search(tsp);
  EaxCrossover eax(tsp);
  GaRng ga_rng(2, 0);
  std::vector<std::vector<int>> optima;
  for (int s = 0; s < 6; ++s) {
    std::vector<int> tour = start.nearest_neighbour_tour(s * 41);
    std::vector<int> sorted = tour;
    std::sort(sorted.begin(), sorted.end());
    for (int v = 0; v < 300; ++v) ASSERT_EQ(sorted[static_cast<std::size_t>(v)], v);
    search.optimize(tour);
    optima.push_back(tour);
  }
  for (std::size_t i = 0; i + 1 < optima.size(); ++i) {
    std::vector<int> child;
    const double delta = eax.cross(optima[i], optima[i + 1], 30, ga_rng, child);
    std::vector<int> sorted = child;
    std::sort(sorted.begin(), sorted.end());
    for (int v = 0; v < 300; ++v) ASSERT_EQ(sorted[static_cast<std::size_t>(v)], v);
    EXPECT_EQ(tsp.tour_length(child) - tsp.tour_length(optima[i]), delta);  // integer lengths: exact
  }
}

// Same points, same seed: the sparse GA (candidate lists, no matrix) matches the dense one's
// quality; both tours are priced on the dense matrix.
TEST(PlanarTsp, SparseGaMatchesDenseGaOnTheSamePoints) {
  std::mt19937 rng(13);
  for (const int n : {120, 250}) {
    Points p;
    std::uniform_int_distribution<int> c(0, 10000);
    for (int i = 0; i < n; ++i) p.x.push_back(c(rng)), p.y.push_back(c(rng));
    TsplibInstance inst = read_tsplib_instance(write_tsp("same" + std::to_string(n) + ".tsp", p));
    GaSettings settings;
    settings.seed = 3;
    const GaResult dense = solve_tour(inst.problem, settings);
    const SymmetricTsp tsp = make_planar_symmetric_tsp(inst.x, inst.y, *inst.metric, 10);
    const GaResult sparse = solve_symmetric_tsp(tsp, settings);
    ASSERT_EQ(sparse.best.nodes.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(sparse.best.nodes.front(), 0);
    EXPECT_EQ(tour_cost(inst.problem, sparse.best.nodes), sparse.best.cost);
    EXPECT_LE(sparse.best.cost, dense.best.cost * 1.003) << n << " cities";
  }
}
