// The sequencer on sparse node costs (solvers/tour/sparse_costs.hpp), the form large `ik: all`
// jobs use: with every pair listed it must reach Held–Karp's optimum on small instances and
// decode like the matrix; with only near pairs listed it must keep to them and stay close to the
// dense tour.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numeric>
#include <random>

#include "solvers/tour/cluster_decoder.hpp"
#include "solvers/tour/ga/ga.hpp"
#include "solvers/tour/held_karp.hpp"
#include "tests/support/random_tour_problems.hpp"

using namespace robotour;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

GaSettings small_settings(std::uint64_t seed) {
  GaSettings s;
  s.islands = 2;
  s.population = 16;
  s.generations = 60;
  s.stall_generations = 30;
  s.migration_interval = 10;
  s.exact_max_clusters = 0;
  s.seed = seed;
  return s;
}

// The same problem with every off-diagonal pair listed in sparse costs (unlisted: nothing).
TourProblem all_pairs_sparse(const TourProblem& dense) {
  const int n = dense.n_nodes();
  std::vector<ListedCost> pairs;
  std::vector<std::vector<int>> neighbours(static_cast<std::size_t>(n));
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      if (a != b) pairs.emplace_back(a, b, dense.cost(a, b)), neighbours[static_cast<std::size_t>(a)].push_back(b);
  TourProblem s = dense;
  s.cost.resize(0, 0);
  s.sparse = std::make_shared<const SparseCosts>(
      make_sparse_costs(n, std::move(pairs), {}, std::move(neighbours), dense.largest_finite(), dense.symmetric()));
  return s;
}

// Clusters of `per_cluster` nodes near random points of the unit square; a node's cost to
// another is the Euclidean distance of their positions (symmetric).
struct PlanarClusters {
  std::vector<double> x, y;
  std::vector<int> cluster;
};

PlanarClusters planar_clusters(int clusters, int per_cluster, std::uint64_t seed) {
  std::mt19937 rng(static_cast<std::mt19937::result_type>(seed));
  std::uniform_real_distribution<double> unit(0.0, 1.0), jitter(-0.02, 0.02);
  PlanarClusters p;
  for (int c = 0; c < clusters; ++c) {
    const double cx = unit(rng), cy = unit(rng);
    for (int k = 0; k < per_cluster; ++k) {
      p.x.push_back(cx + jitter(rng));
      p.y.push_back(cy + jitter(rng));
      p.cluster.push_back(c);
    }
  }
  return p;
}

}  // namespace

// Every pair listed: the sparse GA reaches Held–Karp's optimum of the dense matrix on small
// instances of every kind (plain and clustered, closed, open, fixed starts, +inf); `trials` of
// them from `seed`, one node per cluster every `plain_every`-th, +inf pairs every `inf_every`-th.
// Returns how many had a finite optimum.
static int expect_held_karp_optima(unsigned seed, int trials, bool symmetric, int plain_every, int inf_every) {
  std::mt19937 rng(seed);
  int checked = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const int clusters = 5 + trial % 6;  // 5..10
    TourProblem dense = test_support::random_tour_problem(rng, clusters, trial % plain_every == 0 ? 1 : 3, symmetric,
                                                          trial % inf_every == 0 ? 0.3 : 0.0);
    dense.closed = (trial / 2) % 3 != 0;
    dense.start_cluster = (trial / 6) % 2 == 0 ? static_cast<int>(rng() % static_cast<unsigned>(clusters)) : -1;
    const Tour exact = held_karp(dense);
    const TourProblem sparse = all_pairs_sparse(dense);
    EXPECT_EQ(sparse.symmetric(), symmetric);
    const GaResult r = solve_tour(sparse, small_settings(static_cast<std::uint64_t>(trial)));
    EXPECT_NE(r.stop_reason, "exact");
    if (std::isinf(exact.cost)) continue;
    ++checked;
    EXPECT_NEAR(r.best.cost, exact.cost, 1e-9 * exact.cost) << "trial " << trial;
    EXPECT_NEAR(tour_cost(dense, r.best.nodes), r.best.cost, 1e-9 * exact.cost);
    if (dense.start_cluster >= 0) {
      EXPECT_EQ(r.best.order.front(), dense.start_cluster);
    }
  }
  return checked;
}

TEST(GaSparse, AllPairsListedReachesTheHeldKarpOptimum) { EXPECT_GE(expect_held_karp_optima(11, 80, true, 4, 9), 60); }

// One node per cluster runs the plain EAX islands on the sparse symmetric form: as good as on
// the dense matrix (within 1 %) on 40-city instances.
TEST(GaSparse, AllPairsListedMatchesDenseForOneNodePerCluster) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 4; ++trial) {
    TourProblem dense = test_support::random_tour_problem(rng, 40, 1, true, 0.0);
    dense.closed = trial % 2 == 0;
    dense.start_cluster = trial >= 2 ? 3 : -1;
    SCOPED_TRACE(testing::Message() << "trial " << trial);
    const TourProblem sparse = all_pairs_sparse(dense);
    const GaResult d = solve_tour(dense, small_settings(200 + static_cast<std::uint64_t>(trial)));
    const GaResult s = solve_tour(sparse, small_settings(200 + static_cast<std::uint64_t>(trial)));
    EXPECT_NEAR(s.best.cost, tour_cost(dense, s.best.nodes), 1e-9 * s.best.cost);
    if (dense.start_cluster >= 0) {
      EXPECT_EQ(s.best.order.front(), dense.start_cluster);
    }
    EXPECT_LE(s.best.cost, d.best.cost * 1.01) << "dense " << d.best.cost;
  }
}

TEST(GaSparse, DecoderReadsSparseCostsLikeTheMatrix) {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 20; ++trial) {
    TourProblem dense = test_support::random_tour_problem(rng, 12, 4, trial % 2 == 0, 0.1);
    dense.closed = trial % 3 != 0;
    const TourProblem sparse = all_pairs_sparse(dense);
    std::vector<int> order(12);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    const Tour d = decode_nodes(dense, order), s = decode_nodes(sparse, order);
    EXPECT_EQ(s.nodes, d.nodes);
    EXPECT_EQ(s.cost, d.cost);
  }
}

// Near pairs only, the rest a penalty: with the engine's on-demand rounds the tour keeps to
// listed pairs and is within 1 % of the tour the GA finds on the full matrix.
TEST(GaSparse, NearPairsOnlyStayOnListedPairsAndCloseToDense) {
  constexpr int kClusters = 150, kPerCluster = 3, kNear = 24;
  for (std::uint64_t seed : {1u, 5u, 6u}) {  // 1 and 5 kept an unlisted pair at +7–8 % with a constant penalty
    const PlanarClusters pc = planar_clusters(kClusters, kPerCluster, seed);
    const int n = static_cast<int>(pc.x.size());
    const auto dist = [&](int a, int b) { return std::hypot(pc.x[static_cast<std::size_t>(a)] - pc.x[static_cast<std::size_t>(b)],
                                                            pc.y[static_cast<std::size_t>(a)] - pc.y[static_cast<std::size_t>(b)]); };
    TourProblem dense;
    dense.cluster = pc.cluster;
    dense.cost = Eigen::MatrixXd::Zero(n, n);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) dense.cost(a, b) = a == b ? 0.0 : dist(a, b);
    // The kNear nearest nodes of other clusters (8 clusters' worth), both ways.
    std::vector<ListedCost> pairs;
    std::vector<std::vector<int>> neighbours(static_cast<std::size_t>(n));
    for (int a = 0; a < n; ++a) {
      std::vector<int> others;
      for (int b = 0; b < n; ++b)
        if (pc.cluster[static_cast<std::size_t>(b)] != pc.cluster[static_cast<std::size_t>(a)]) others.push_back(b);
      std::partial_sort(others.begin(), others.begin() + kNear, others.end(),
                        [&](int u, int v) { return dist(a, u) < dist(a, v); });
      for (int t = 0; t < kNear; ++t) {
        const int b = others[static_cast<std::size_t>(t)];
        pairs.emplace_back(a, b, dist(a, b)), pairs.emplace_back(b, a, dist(a, b));
        neighbours[static_cast<std::size_t>(a)].push_back(b), neighbours[static_cast<std::size_t>(b)].push_back(a);
      }
    }
    // An unlisted pair costs a pessimistic estimate (the engine: its straight-line estimate
    // scaled up), so the GA takes one only where it pays by far.
    constexpr double kUnlistedFactor = 3.0;
    GaSettings settings = small_settings(seed);
    settings.generations = 150;
    const GaResult d = solve_tour(dense, settings);
    // As the engine does (engine/pipeline/sparse_sequencing.cpp): list the pairs the tour needs outside
    // the listed ones (there solved on demand) and rerun from that tour, for a few rounds.
    GaResult s;
    std::vector<Tour> seeds;
    int unlisted = 0, rounds = 0;
    for (; rounds < 4; ++rounds) {
      TourProblem sparse;
      sparse.cluster = pc.cluster;
      sparse.sparse = std::make_shared<const SparseCosts>(make_sparse_costs(
          n, pairs, [&](int a, int b) { return kUnlistedFactor * dist(a, b); }, neighbours, kUnlistedFactor * std::sqrt(2.0), true));
      s = solve_tour(sparse, settings, seeds);
      std::vector<std::pair<int, int>> listed;
      for (const auto& [a, b, c] : pairs) listed.emplace_back(a, b);
      std::sort(listed.begin(), listed.end());
      ASSERT_EQ(static_cast<int>(s.best.order.size()), kClusters);
      unlisted = 0;
      for (std::size_t i = 0; i < s.best.nodes.size(); ++i) {
        const int a = s.best.nodes[i], b = s.best.nodes[(i + 1) % s.best.nodes.size()];
        if (std::binary_search(listed.begin(), listed.end(), std::pair{a, b})) continue;
        ++unlisted;
        pairs.emplace_back(a, b, dist(a, b)), pairs.emplace_back(b, a, dist(a, b));
      }
      if (unlisted == 0) break;
      seeds.push_back(s.best);
    }
    EXPECT_EQ(unlisted, 0) << "seed " << seed;
    const double true_cost = tour_cost(dense, s.best.nodes);
    EXPECT_NEAR(s.best.cost, true_cost, 1e-9);
    EXPECT_LE(true_cost, d.best.cost * 1.01) << "seed " << seed << ": dense " << d.best.cost;
    std::printf("seed %d: dense %.4f, sparse %.4f (%+.3f %%) after %d extra rounds\n", static_cast<int>(seed), d.best.cost,
                true_cost, 100.0 * (true_cost / d.best.cost - 1.0), rounds);
  }
}

// Asymmetric costs (a robot with friction) take the doubled embedding of the sparse form.
TEST(GaSparse, AsymmetricAllPairsListedReachesTheHeldKarpOptimum) {
  EXPECT_GE(expect_held_karp_optima(17, 60, false, 3, 7), 40);
}
