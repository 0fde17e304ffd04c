// Candidate selection for the sparse matrix (solvers/tour/transfer_candidates.hpp) against its
// promises: the K best by estimate, the task neighbours, closed under reversal, never within one
// point. Its other building blocks are tested against independent references in
// test_nearest_points.cpp (k-d tree neighbours), test_transfer_matrix_sparse.cpp (the CSR
// TransferMatrix) and test_sparse_symmetric_tsp.cpp (the sparse symmetric GA).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "solvers/tour/transfer_candidates.hpp"
#include "tests/support/random_cube_points.hpp"

using namespace robotour;

using robotour::test_support::random_points;

TEST(TransferCandidates, KeepTheKBestTaskNeighboursAndReversal) {
  // Two configurations per point (like ik: all), points and joint coordinates random.
  const int points = 60;
  const auto task = random_points(points, 5);
  const auto joint = random_points(2 * points, 7);
  std::vector<int> point_of;
  for (int c = 0; c < 2 * points; ++c) point_of.push_back(c / 2);
  CandidateOptions opt;
  opt.successors = 5;
  opt.preselect = 15;
  opt.task_neighbours = 3;
  const CandidatePool pool = candidate_pool(joint, point_of, task, opt);
  // An estimate independent of the pool's own metric: a fixed pseudo-random price per pair.
  const auto price = [](int a, int b) { return std::fmod(std::sin(1.0 + 37.0 * a + 11.0 * b) * 1e4, 1.0) + 1.0; };
  std::vector<std::vector<double>> est(pool.nodes.size());
  for (std::size_t a = 0; a < pool.nodes.size(); ++a)
    for (int b : pool.nodes[a]) est[a].push_back(price(static_cast<int>(a), b));
  const auto pairs = select_candidates(pool, est, point_of, opt);
  const std::set<std::pair<int, int>> held(pairs.begin(), pairs.end());
  EXPECT_TRUE(std::is_sorted(pairs.begin(), pairs.end()));
  for (const auto& [a, b] : pairs) {
    EXPECT_NE(point_of[static_cast<std::size_t>(a)], point_of[static_cast<std::size_t>(b)]);
    EXPECT_TRUE(held.count({b, a})) << a << "→" << b << " without its reverse";
  }
  for (std::size_t a = 0; a < pool.nodes.size(); ++a) {
    const auto& row = pool.nodes[a];
    EXPECT_GE(row.size(), 15u);
    std::vector<std::pair<double, int>> ranked;
    for (std::size_t i = 0; i < row.size(); ++i) ranked.emplace_back(est[a][i], row[i]);
    std::sort(ranked.begin(), ranked.end());
    for (int t = 0; t < opt.successors; ++t) EXPECT_TRUE(held.count({static_cast<int>(a), ranked[static_cast<std::size_t>(t)].second}));
    // The task neighbours are the nearest points in task space (brute force), each joined.
    std::vector<std::pair<double, int>> near;
    for (int p = 0; p < points; ++p)
      if (p != point_of[a]) near.emplace_back((task[static_cast<std::size_t>(p)] - task[static_cast<std::size_t>(point_of[a])]).squaredNorm(), p);
    std::sort(near.begin(), near.end());
    for (int t = 0; t < opt.task_neighbours; ++t) {
      const int p = near[static_cast<std::size_t>(t)].second;
      EXPECT_TRUE(held.count({static_cast<int>(a), 2 * p}) || held.count({static_cast<int>(a), 2 * p + 1})) << a << " misses point " << p;
    }
  }
  EXPECT_THROW(candidate_pool(joint, point_of, task, CandidateOptions{0, 3, 1}), std::invalid_argument);
}
