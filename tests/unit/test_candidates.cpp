// The grid nearest-neighbour queries of the planar sequencer (solvers/tour/candidates.hpp)
// against brute force, ties, empty and crowded cells included.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "solvers/tour/candidates.hpp"
#include "tests/support/planar_points.hpp"

using namespace robotour;
using robotour::test_support::Points;
using robotour::test_support::random_points;

namespace {

double d2(const Points& p, int i, int j) {
  const double dx = p.x[static_cast<std::size_t>(i)] - p.x[static_cast<std::size_t>(j)];
  const double dy = p.y[static_cast<std::size_t>(i)] - p.y[static_cast<std::size_t>(j)];
  return dx * dx + dy * dy;
}

std::vector<int> brute_nearest(const Points& p, int i, int k) {
  std::vector<int> others;
  for (int j = 0; j < static_cast<int>(p.x.size()); ++j)
    if (j != i) others.push_back(j);
  std::sort(others.begin(), others.end(), [&](int a, int b) { return std::pair{d2(p, i, a), a} < std::pair{d2(p, i, b), b}; });
  others.resize(static_cast<std::size_t>(k));
  return others;
}

}  // namespace

TEST(Candidates, GridNearestEqualsBruteForce) {
  std::mt19937 rng(5);
  for (const int n : {2, 3, 40, 700}) {
    const Points p = random_points(rng, n);
    const int k = std::min(n - 1, 12);
    const std::vector<int> lists = nearest_neighbour_lists(p.x, p.y, k);
    for (int i = 0; i < n; ++i) {
      const std::vector<int> expected = brute_nearest(p, i, k);
      for (int t = 0; t < k; ++t)  // ties may come in any order among equal distances
        EXPECT_EQ(d2(p, i, lists[static_cast<std::size_t>(i * k + t)]), d2(p, i, expected[static_cast<std::size_t>(t)]))
            << "n " << n << " point " << i << " rank " << t;
    }
  }
  // Collinear points: the grid degenerates to one row.
  Points line;
  for (int i = 0; i < 300; ++i) line.x.push_back(i * 3.0), line.y.push_back(7.0);
  const std::vector<int> lists = nearest_neighbour_lists(line.x, line.y, 4);
  for (int i = 0; i < 300; ++i)
    EXPECT_EQ(d2(line, i, lists[static_cast<std::size_t>(i * 4 + 3)]), d2(line, i, brute_nearest(line, i, 4)[3]));
}

TEST(Candidates, NearestRemainingSkipsRemovedPoints) {
  std::mt19937 rng(9);
  const Points p = random_points(rng, 400);
  PointGrid grid(p.x, p.y);
  std::vector<char> removed(400, 0);
  std::vector<int> order(400);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  for (int step = 0; step < 399; ++step) {
    const int v = order[static_cast<std::size_t>(step)];
    grid.remove(v);
    removed[static_cast<std::size_t>(v)] = 1;
    const int probe = order[static_cast<std::size_t>(step + 1)];
    double best = 1e300;
    for (int j = 0; j < 400; ++j)
      if (!removed[static_cast<std::size_t>(j)] && j != probe) best = std::min(best, d2(p, probe, j));
    const int got = grid.nearest_remaining(probe);
    if (step == 398) {
      EXPECT_EQ(got, -1);  // only the probe itself is left
    } else {
      ASSERT_GE(got, 0);
      EXPECT_FALSE(removed[static_cast<std::size_t>(got)]);
      EXPECT_EQ(d2(p, probe, got), best);
    }
  }
  grid.restore_all();
  EXPECT_GE(grid.nearest_remaining(order[0]), 0);
}
