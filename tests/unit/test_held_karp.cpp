// Held–Karp against brute force over every cluster order and node choice, on small instances of
// every kind (symmetric, asymmetric, clustered, open, fixed start, forbidden transfers).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

#include "solvers/tour/cluster_decoder.hpp"
#include "solvers/tour/held_karp.hpp"
#include "tests/support/random_tour_problems.hpp"

using namespace robotour;

namespace {


// Every cluster order (the decoder is checked against brute force over node choices elsewhere).
double brute_force(const TourProblem& p) {
  std::vector<int> order(static_cast<std::size_t>(p.n_clusters()));
  std::iota(order.begin(), order.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    if (!p.closed && p.start_cluster >= 0 && order.front() != p.start_cluster) continue;
    best = std::min(best, decode_nodes(p, order).cost);
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

void expect_valid(const TourProblem& p, const Tour& t) {
  ASSERT_EQ(static_cast<int>(t.order.size()), p.n_clusters());
  ASSERT_EQ(t.nodes.size(), t.order.size());
  std::vector<int> sorted = t.order;
  std::sort(sorted.begin(), sorted.end());
  for (int c = 0; c < p.n_clusters(); ++c) ASSERT_EQ(sorted[static_cast<std::size_t>(c)], c);
  for (std::size_t i = 0; i < t.order.size(); ++i) {
    ASSERT_EQ(p.cluster_of(t.nodes[i]), t.order[i]);
  }
  if (p.start_cluster >= 0 || p.closed) {
    EXPECT_EQ(t.order.front(), p.start_cluster >= 0 ? p.start_cluster : 0);
  }
  if (std::isfinite(t.cost)) {
    EXPECT_NEAR(tour_cost(p, t.nodes), t.cost, 1e-9);
  }
}

}  // namespace

TEST(HeldKarp, EqualsBruteForceOnEveryKindOfSmallProblem) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 240; ++trial) {
    const int clusters = 2 + trial % 5;  // 2..6
    TourProblem p = test_support::random_tour_problem(rng, clusters, trial % 4 == 0 ? 1 : 3, trial % 2 == 0, trial % 7 == 0 ? 0.25 : 0.0);
    p.closed = (trial / 2) % 2 == 0;
    p.start_cluster = (trial / 4) % 3 == 0 ? static_cast<int>(rng() % static_cast<unsigned>(clusters)) : -1;
    const Tour t = held_karp(p);
    expect_valid(p, t);
    const double expected = brute_force(p);
    if (std::isinf(expected)) {
      EXPECT_TRUE(std::isinf(t.cost)) << "trial " << trial;
    } else {
      EXPECT_NEAR(t.cost, expected, 1e-9) << "trial " << trial;
    }
  }
}

TEST(HeldKarp, FindsTheOnlyFiniteTour) {
  // 0 → 2 → 4 → 1 → 3 → 0 is the only cycle without a forbidden transfer.
  const double inf = std::numeric_limits<double>::infinity();
  TourProblem p;
  p.cost = Eigen::MatrixXd::Constant(5, 5, inf);
  p.cost(0, 2) = 1, p.cost(2, 4) = 2, p.cost(4, 1) = 3, p.cost(1, 3) = 4, p.cost(3, 0) = 5;
  const Tour t = held_karp(p);
  EXPECT_EQ(t.cost, 15.0);
  EXPECT_EQ(t.order, (std::vector<int>{0, 2, 4, 1, 3}));
}

TEST(HeldKarp, NoFiniteTourGivesInfinity) {
  TourProblem p;
  p.cost = Eigen::MatrixXd::Constant(4, 4, std::numeric_limits<double>::infinity());
  const Tour t = held_karp(p);
  EXPECT_TRUE(std::isinf(t.cost));
  expect_valid(p, t);
}

TEST(HeldKarp, TrivialSizes) {
  TourProblem one;
  one.cost = Eigen::MatrixXd::Constant(1, 1, 7.0);
  EXPECT_EQ(held_karp(one).cost, 0.0);
  TourProblem two;
  two.cost.resize(2, 2);
  two.cost << 0, 3, 5, 0;
  EXPECT_EQ(held_karp(two).cost, 8.0);
  two.closed = false;
  EXPECT_EQ(held_karp(two).cost, 3.0);
  two.start_cluster = 1;
  EXPECT_EQ(held_karp(two).cost, 5.0);
  EXPECT_EQ(held_karp(two).order, (std::vector<int>{1, 0}));
}

TEST(HeldKarp, RefusesProblemsTooBigForIt) {
  TourProblem p;
  p.cost = Eigen::MatrixXd::Ones(30, 30);
  EXPECT_THROW(held_karp(p), std::invalid_argument);
}
