// The sparse matrix's building blocks against independent references: k-d tree neighbours
// against brute force, candidate selection's promises (K best by estimate, task neighbours,
// closed under reversal, never within one point), the CSR TransferMatrix, and the sparse
// symmetric form of the GA against the dense solver on the same instance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "engine/pipeline/scheduler.hpp"
#include "engine/pipeline/transfer_matrix.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/tour/ga/ga.hpp"
#include "solvers/tour/nearest_points.hpp"
#include "solvers/tour/transfer_candidates.hpp"

using namespace robotour;

namespace {

std::vector<Eigen::Vector3d> random_points(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> p(static_cast<std::size_t>(n));
  for (auto& x : p) x = {u(rng), u(rng), u(rng)};
  return p;
}

}  // namespace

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

TEST(TransferMatrixSparse, LookupAndGrowthKeepResults) {
  TransferMatrix m = TransferMatrix::sparse(5, {{0, 3}, {3, 0}, {1, 2}, {0, 1}, {0, 3}});
  ASSERT_TRUE(m.is_sparse());
  EXPECT_EQ(m.slots(), 4u);
  EXPECT_TRUE(m.contains(0, 1));
  EXPECT_FALSE(m.contains(1, 0));
  EXPECT_EQ(m.index(4, 0), TransferMatrix::npos);
  for (std::size_t s = 0; s < m.slots(); ++s) {
    const auto [a, b] = m.pair_of(s);
    EXPECT_EQ(m.index(a, b), s);
    m.results[s].time = 10 * a + b;
    m.solved[s] = 1;
  }
  EXPECT_EQ(m.add_pairs({{4, 0}, {0, 1}, {2, 4}}), 2u);
  EXPECT_EQ(m.slots(), 6u);
  for (const auto& [a, b] : std::vector<ConfigPair>{{0, 1}, {0, 3}, {1, 2}, {3, 0}}) {
    EXPECT_EQ(m.at(a, b).time, 10 * a + b);
    EXPECT_EQ(m.on_demand[m.index(a, b)], 0);
  }
  EXPECT_EQ(m.solved[m.index(4, 0)], 0);
  EXPECT_EQ(m.on_demand[m.index(4, 0)], 1);
  EXPECT_EQ(m.on_demand[m.index(2, 4)], 1);
  // The dense layout answers the same questions.
  const TransferMatrix d(3);
  EXPECT_FALSE(d.is_sparse());
  EXPECT_EQ(d.index(2, 1), 7u);
  EXPECT_EQ(d.pair_of(7), (ConfigPair{2, 1}));
}

// Regression (1,000-point plane task): a tour needed a → b on demand whose reverse b → a was
// already a solved candidate. The scheduler left a → b for "its pair" b → a, which was never
// pending, so a → b stayed unsolved and `run` ended with exit 2.
TEST(TransferMatrixSparse, OnDemandPairWhoseReverseIsSolvedGetsSolved) {
  const std::vector<Configuration> configs = {
      {0, "front_up", Vec3(0.1, -0.4, 0.9)}, {1, "front_up", Vec3(0.9, 0.3, -0.2)}, {2, "front_up", Vec3(0.4, 0.1, 0.3)}};
  TransferSettings settings;
  settings.grid = 20;
  settings.starts = 1;
  MatrixRunOptions options;
  options.progress = ProgressMode::never;
  options.threads = 1;
  TransferMatrix m = TransferMatrix::sparse(3, {{0, 2}, {1, 2}});
  MatrixStats stats;
  ASSERT_TRUE(fill_transfer_matrix(make_elbow3(), {}, settings, configs, options, m, stats));
  EXPECT_EQ(stats.missing, 0u);
  m.add_pairs({{2, 0}});  // 2 → 0 after 0 → 2 is solved: a > b is the order the old code skipped
  ASSERT_TRUE(fill_transfer_matrix(make_elbow3(), {}, settings, configs, options, m, stats));
  EXPECT_EQ(stats.missing, 0u);
  ASSERT_TRUE(m.solved[m.index(2, 0)]);
  EXPECT_EQ(m.at(2, 0).time, m.at(0, 2).time);  // frictionless: the mirror of the solved reverse
}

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
