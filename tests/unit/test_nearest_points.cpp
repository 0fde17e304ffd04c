// The k-d tree neighbours of the sparse matrix (solvers/tour/nearest_points.hpp) against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "solvers/tour/nearest_points.hpp"
#include "tests/support/random_cube_points.hpp"

using namespace robotour;
using robotour::test_support::random_points;

TEST(NearestPoints, MatchesBruteForce) {
  const auto pts = random_points(500, 3);
  const auto lists = nearest_other_points(pts, 12);
  for (int i = 0; i < 500; ++i) {
    std::vector<std::pair<double, int>> all;
    for (int j = 0; j < 500; ++j)
      if (j != i) all.emplace_back((pts[static_cast<std::size_t>(i)] - pts[static_cast<std::size_t>(j)]).squaredNorm(), j);
    std::sort(all.begin(), all.end());
    ASSERT_EQ(lists[static_cast<std::size_t>(i)].size(), 12u);
    for (int t = 0; t < 12; ++t) EXPECT_EQ(lists[static_cast<std::size_t>(i)][static_cast<std::size_t>(t)], all[static_cast<std::size_t>(t)].second) << i;
  }
}
