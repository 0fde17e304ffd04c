// The layered-graph DP decoder against brute force over every node choice, on small clustered
// instances (closed and open, symmetric and asymmetric, with forbidden transfers).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <random>
#include <stdexcept>

#include "solvers/tour/cluster_decoder.hpp"
#include "tests/support/random_tour_problems.hpp"

using namespace robotour;

namespace {


// Cheapest node choice by enumerating every combination.
double brute_force(const TourProblem& p, const std::vector<int>& order) {
  const auto members = p.cluster_nodes();
  std::vector<int> pick(order.size(), 0), nodes(order.size());
  double best = std::numeric_limits<double>::infinity();
  while (true) {
    for (std::size_t t = 0; t < order.size(); ++t) nodes[t] = members[static_cast<std::size_t>(order[t])][static_cast<std::size_t>(pick[t])];
    best = std::min(best, tour_cost(p, nodes));
    std::size_t t = 0;
    while (t < order.size() && ++pick[t] == static_cast<int>(members[static_cast<std::size_t>(order[t])].size())) pick[t++] = 0;
    if (t == order.size()) break;
  }
  return best;
}

}  // namespace

TEST(Decoder, EqualsBruteForceOnSmallClusteredInstances) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const int clusters = 1 + trial % 6;
    TourProblem p = test_support::random_tour_problem(rng, clusters, 4, trial % 2 == 0, trial % 5 == 0 ? 0.3 : 0.0);
    p.closed = trial % 3 != 0;
    std::vector<int> order(static_cast<std::size_t>(clusters));
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    const Tour t = decode_nodes(p, order);
    const double expected = brute_force(p, order);
    ASSERT_EQ(t.order, order);
    ASSERT_EQ(t.nodes.size(), order.size());
    for (std::size_t i = 0; i < order.size(); ++i) ASSERT_EQ(p.cluster_of(t.nodes[i]), order[i]) << "trial " << trial;
    if (std::isinf(expected)) {
      EXPECT_TRUE(std::isinf(t.cost)) << "trial " << trial;
    } else {
      EXPECT_NEAR(t.cost, expected, 1e-9) << "trial " << trial;
      EXPECT_NEAR(tour_cost(p, t.nodes), t.cost, 1e-9) << "trial " << trial;
    }
  }
}

// One decoder reused over many orders of one problem, as the GA uses it: the costs it reads once
// per decode (for every start node of a closed tour) must be those of the order at hand, whatever
// order and start layer came before.
TEST(Decoder, ReusedDecoderEqualsBruteForceOnEveryOrder) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const int clusters = 2 + trial % 5;
    TourProblem p = test_support::random_tour_problem(rng, clusters, 4, trial % 2 == 0, trial % 4 == 0 ? 0.3 : 0.0);
    p.closed = trial % 3 != 0;
    ClusterDecoder decoder(p);
    std::vector<int> order(static_cast<std::size_t>(clusters)), nodes;
    std::iota(order.begin(), order.end(), 0);
    for (int round = 0; round < 10; ++round) {
      std::shuffle(order.begin(), order.end(), rng);
      const double cost = decoder.decode(order, nodes);
      const double expected = brute_force(p, order);
      ASSERT_EQ(nodes.size(), order.size());
      for (std::size_t i = 0; i < order.size(); ++i) ASSERT_EQ(p.cluster_of(nodes[i]), order[i]) << "trial " << trial;
      if (std::isinf(expected)) {
        EXPECT_TRUE(std::isinf(cost)) << "trial " << trial << " round " << round;
      } else {
        EXPECT_NEAR(cost, expected, 1e-9) << "trial " << trial << " round " << round;
        EXPECT_NEAR(tour_cost(p, nodes), cost, 1e-9) << "trial " << trial << " round " << round;
      }
    }
  }
}

// Clusters large enough that the decoder's cost cache passes its cap within a few orders and is
// dropped between decodes: every decode still equals a fresh decoder's (decode_nodes).
TEST(Decoder, ReusedDecoderPastItsCacheCapEqualsAFreshOne) {
  constexpr int kClusters = 30, kNodes = 100;  // 870 cluster pairs of 10⁴ costs: > 8·10⁶ costs
  TourProblem p;
  for (int c = 0; c < kClusters; ++c)
    for (int i = 0; i < kNodes - c % 3; ++i) p.cluster.push_back(c);
  const int n = static_cast<int>(p.cluster.size());
  p.sparse = std::make_shared<const SparseCosts>(make_sparse_costs(
      n, {}, [](int a, int b) { return 1.0 + static_cast<double>((a * 7919 + b * 104729) % 1009) / 1009.0; }, {}, 2.0,
      false));
  ClusterDecoder decoder(p);
  std::mt19937 rng(3);
  std::vector<int> order(static_cast<std::size_t>(kClusters)), nodes;
  std::iota(order.begin(), order.end(), 0);
  for (int round = 0; round < 12; ++round) {
    std::shuffle(order.begin(), order.end(), rng);
    const double cost = decoder.decode(order, nodes);
    const Tour fresh = decode_nodes(p, order);
    EXPECT_EQ(cost, fresh.cost) << "round " << round;
    EXPECT_EQ(nodes, fresh.nodes) << "round " << round;
  }
}

TEST(Decoder, PlainTspKeepsTheOnlyNodes) {
  TourProblem p;
  p.cost = Eigen::MatrixXd::Constant(4, 4, 1.0);
  const Tour t = decode_nodes(p, {2, 0, 3, 1});
  EXPECT_EQ(t.nodes, (std::vector<int>{2, 0, 3, 1}));
  EXPECT_EQ(t.cost, 4.0);
}

TEST(Decoder, OpenTourWithFixedStartMustBeginThere) {
  TourProblem p;
  p.cost = Eigen::MatrixXd::Constant(3, 3, 1.0);
  p.closed = false;
  p.start_cluster = 1;
  EXPECT_EQ(decode_nodes(p, {1, 0, 2}).cost, 2.0);
  EXPECT_THROW(decode_nodes(p, {0, 1, 2}), std::invalid_argument);
  EXPECT_THROW(decode_nodes(p, {1, 1, 2}), std::invalid_argument);
  EXPECT_THROW(decode_nodes(p, {1, 0}), std::invalid_argument);
}
