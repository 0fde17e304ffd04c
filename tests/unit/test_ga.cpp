// The sequencer (solve_tour): optimal on random small instances of every kind (checked against
// Held–Karp), proven TSPLIB optima with default settings, bit-identical results for 1 and 2
// threads, never worse than a supplied seed, stop reasons, open tours, fixed starts, +inf costs.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <string>

#include "io/tsplib.hpp"
#include "solvers/tour/ga/ga.hpp"
#include "solvers/tour/ga/ga_eax.hpp"
#include "solvers/tour/ga/ga_mutation.hpp"
#include "solvers/tour/ga/ga_order_crossover.hpp"
#include "solvers/tour/ga/ga_symmetric_tsp.hpp"
#include "solvers/tour/held_karp.hpp"
#include "solvers/tour/local_search.hpp"
#include "tests/support/random_tour_problems.hpp"

using namespace robotour;

namespace {

const std::string kTsplibDir = ROBOTOUR_TSPLIB_DIR;
constexpr double kInf = std::numeric_limits<double>::infinity();


// The default search settings without the wall-clock limit: how many generations fit in the
// default 60 s depends on the build (a sanitizer build on a loaded machine hit it before the
// search stalled), the tour the generations reach does not. ctest's per-test timeout still ends a
// search that never stops.
GaSettings defaults_without_time_limit() {
  GaSettings s;
  s.time_limit = kInf;
  return s;
}

// Small budgets that still exercise every part of the GA (exact shortcut off).
GaSettings small_settings(std::uint64_t seed) {
  GaSettings s;
  s.islands = 2;
  s.population = 16;
  s.generations = 100;
  s.stall_generations = 50;
  s.migration_interval = 10;
  s.exact_max_clusters = 0;
  s.seed = seed;
  return s;
}

void expect_valid_tour(const TourProblem& p, const Tour& t) {
  ASSERT_EQ(static_cast<int>(t.order.size()), p.n_clusters());
  ASSERT_EQ(t.nodes.size(), t.order.size());
  std::vector<int> sorted = t.order;
  std::sort(sorted.begin(), sorted.end());
  for (int c = 0; c < p.n_clusters(); ++c) ASSERT_EQ(sorted[static_cast<std::size_t>(c)], c);
  for (std::size_t i = 0; i < t.order.size(); ++i) ASSERT_EQ(p.cluster_of(t.nodes[i]), t.order[i]);
  if (p.closed || p.start_cluster >= 0) {
    EXPECT_EQ(t.order.front(), p.start_cluster >= 0 ? p.start_cluster : 0);
  }
  if (std::isfinite(t.cost)) {
    EXPECT_NEAR(tour_cost(p, t.nodes), t.cost, 1e-9 * std::max(1.0, std::abs(t.cost)));
  }
}

double optimum_of(const std::string& name) {
  const std::map<std::string, double> optima = {{"eil51", 426}, {"berlin52", 7542}, {"st70", 675}, {"br17", 39}, {"ftv33", 1286}};
  return optima.at(name);
}

}  // namespace

TEST(Ga, EqualsHeldKarpOn200RandomSmallInstances) {
  std::mt19937 rng(11);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int kind = trial % 4;  // plain symmetric, plain asymmetric, clustered symmetric, clustered asymmetric
    const int clusters = 4 + trial % 7;  // 4..10
    TourProblem p = test_support::random_tour_problem(rng, clusters, kind < 2 ? 1 : 3, kind % 2 == 0, trial % 9 == 0 ? 0.3 : 0.0);
    p.closed = (trial / 4) % 3 != 0;
    p.start_cluster = (trial / 12) % 2 == 0 ? static_cast<int>(rng() % static_cast<unsigned>(clusters)) : -1;
    const Tour exact = held_karp(p);
    const GaResult r = solve_tour(p, small_settings(static_cast<std::uint64_t>(trial)));
    expect_valid_tour(p, r.best);
    if (std::isinf(exact.cost)) {
      EXPECT_TRUE(std::isinf(r.best.cost)) << "trial " << trial;
    } else {
      EXPECT_NEAR(r.best.cost, exact.cost, 1e-9 * exact.cost) << "trial " << trial << " kind " << kind << " closed " << p.closed
                                                               << " start " << p.start_cluster << " stop " << r.stop_reason << " gens " << r.generations;
      ++checked;
    }
    EXPECT_NE(r.stop_reason, "exact");
  }
  EXPECT_GE(checked, 150);
}

TEST(Ga, FindsProvenOptimaWithDefaultSettings) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
  for (const std::string name : {"eil51.tsp", "berlin52.tsp", "st70.tsp", "br17.atsp", "ftv33.atsp"}) {
    const TourProblem p = read_tsplib(kTsplibDir + "/" + name);
    const GaResult r = solve_tour(p, defaults_without_time_limit());
    expect_valid_tour(p, r.best);
    EXPECT_EQ(r.best.cost, optimum_of(name.substr(0, name.find('.')))) << name;
    EXPECT_TRUE(r.stop_reason == "stall" || r.stop_reason == "generations") << r.stop_reason;
  }
}

TEST(Ga, SameSeedGivesTheSameTourForOneAndTwoThreads) {
  std::mt19937 rng(5);
  std::vector<TourProblem> problems = {read_tsplib(kTsplibDir + "/st70.tsp"), read_tsplib(kTsplibDir + "/ftv33.atsp"),
                                       test_support::random_tour_problem(rng, 30, 3, true, 0.0), test_support::random_tour_problem(rng, 25, 2, false, 0.0)};
  GaSettings s;
  s.generations = 60;
  s.stall_generations = 1000;
  s.migration_interval = 20;
  s.population = 24;
  s.seed = 42;
  for (const TourProblem& p : problems) {
    GaResult one, two;
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
      one = solve_tour(p, s);
    }
    {
      tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
      two = solve_tour(p, s);
    }
    EXPECT_EQ(one.best.nodes, two.best.nodes);
    EXPECT_EQ(one.best.cost, two.best.cost);
    EXPECT_EQ(one.convergence, two.convergence);
    EXPECT_EQ(one.epoch_generations, two.epoch_generations);
    EXPECT_EQ(one.epoch_generations, (std::vector<int>{0, 20, 40, 60}));
    EXPECT_EQ(one.generations, 60);
    EXPECT_EQ(one.stop_reason, "generations");
  }
}

TEST(Ga, NeverWorseThanASuppliedSeed) {
  const TourProblem berlin = read_tsplib(kTsplibDir + "/berlin52.tsp");
  Tour optimal;
  optimal.order = read_tsplib_tour(kTsplibDir + "/berlin52.opt.tour");
  GaSettings tiny;
  tiny.islands = 1;
  tiny.population = 2;
  tiny.generations = 0;
  const GaResult r = solve_tour(berlin, tiny, {optimal});
  EXPECT_EQ(r.best.cost, 7542.0);

  // A clustered instance: the seed is the best of a long run; a zero-generation run must match it.
  std::mt19937 rng(9);
  const TourProblem p = test_support::random_tour_problem(rng, 40, 3, false, 0.0);
  GaSettings strong;
  strong.population = 16;
  strong.generations = 100;
  const Tour seed = solve_tour(p, strong).best;
  for (std::uint64_t s = 1; s <= 3; ++s) {
    tiny.seed = s;
    const GaResult q = solve_tour(p, tiny, {seed});
    EXPECT_LE(q.best.cost, seed.cost);
    expect_valid_tour(p, q.best);
  }
}

TEST(Ga, ReportsWhyItStopped) {
  const TourProblem p = read_tsplib(kTsplibDir + "/eil51.tsp");
  GaSettings s = small_settings(1);
  s.generations = 7;
  s.stall_generations = 1000;
  GaResult r = solve_tour(p, s);
  EXPECT_EQ(r.stop_reason, "generations");
  EXPECT_EQ(r.generations, 7);
  ASSERT_EQ(r.convergence.size(), 2U);
  for (const auto& island : r.convergence) {
    ASSERT_EQ(island.size(), 8U);
    for (std::size_t g = 1; g < island.size(); ++g) EXPECT_LE(island[g], island[g - 1]);
  }

  s.generations = 5000;
  s.stall_generations = 5;
  r = solve_tour(p, s);
  EXPECT_EQ(r.stop_reason, "stall");
  EXPECT_LT(r.generations, 5000);

  s.time_limit = 0.0;
  r = solve_tour(p, s);
  EXPECT_EQ(r.stop_reason, "time_limit");
  EXPECT_EQ(r.generations, 0);
  expect_valid_tour(p, r.best);

  s.time_limit = 60.0;
  s.stall_generations = 5000;
  s.target_cost = 1e9;  // any tour will do
  r = solve_tour(p, s);
  EXPECT_EQ(r.stop_reason, "target");

  TourProblem small;
  small.cost = p.cost.topLeftCorner(9, 9);
  r = solve_tour(small, GaSettings{});
  EXPECT_EQ(r.stop_reason, "exact");
  EXPECT_EQ(r.best.cost, held_karp(small).cost);
}

// The GA's clock at its epoch boundaries (the report's gap over time): one entry per boundary,
// the last where it stopped, in increasing generations and non-decreasing seconds within the run.
TEST(Ga, RecordsItsClockAtEveryEpochBoundary) {
  const TourProblem p = read_tsplib(kTsplibDir + "/eil51.tsp");
  GaSettings s = small_settings(1);
  s.migration_interval = 4;
  s.generations = 10;
  s.stall_generations = 1000;
  const GaResult r = solve_tour(p, s);
  EXPECT_EQ(r.epoch_generations, (std::vector<int>{0, 4, 8, 10}));
  ASSERT_EQ(r.epoch_seconds.size(), r.epoch_generations.size());
  EXPECT_GE(r.epoch_seconds.front(), 0.0);
  for (std::size_t i = 1; i < r.epoch_seconds.size(); ++i) EXPECT_GE(r.epoch_seconds[i], r.epoch_seconds[i - 1]);
  EXPECT_LE(r.epoch_seconds.back(), r.seconds);

  TourProblem small;  // solved exactly: one boundary, at generation 0
  small.cost = p.cost.topLeftCorner(9, 9);
  const GaResult exact = solve_tour(small, GaSettings{});
  EXPECT_EQ(exact.stop_reason, "exact");
  EXPECT_EQ(exact.epoch_generations, std::vector<int>{0});
  EXPECT_EQ(exact.epoch_seconds, std::vector<double>{exact.seconds});
}

TEST(Ga, OpenToursAndFixedStartsOnTsplib) {
  TourProblem p = read_tsplib(kTsplibDir + "/ftv33.atsp");
  p.closed = false;
  p.start_cluster = 5;
  GaResult r = solve_tour(p, defaults_without_time_limit());
  expect_valid_tour(p, r.best);
  EXPECT_EQ(r.best.order.front(), 5);
  // An open path is never longer than the optimal cycle.
  EXPECT_LE(r.best.cost, 1286.0);

  TourProblem q = read_tsplib(kTsplibDir + "/berlin52.tsp");
  q.start_cluster = 17;
  r = solve_tour(q, defaults_without_time_limit());
  EXPECT_EQ(r.best.order.front(), 17);
  EXPECT_EQ(r.best.cost, 7542.0);
  q.closed = false;
  r = solve_tour(q, defaults_without_time_limit());
  expect_valid_tour(q, r.best);
  EXPECT_LT(r.best.cost, 7542.0);
}

TEST(Ga, ForbiddenTransfers) {
  // Only the cycle 0 → 3 → 6 → … (step 3 mod 10) is finite.
  TourProblem p;
  p.cost = Eigen::MatrixXd::Constant(10, 10, kInf);
  for (int i = 0; i < 10; ++i) p.cost(i, (i + 3) % 10) = 1.0 + i;
  GaSettings s = small_settings(3);
  GaResult r = solve_tour(p, s);
  EXPECT_EQ(r.best.cost, 55.0);
  expect_valid_tour(p, r.best);

  p.cost = Eigen::MatrixXd::Constant(10, 10, kInf);
  r = solve_tour(p, s);
  EXPECT_TRUE(std::isinf(r.best.cost));
  expect_valid_tour(p, r.best);
}

// The building blocks on their own: the symmetric embedding preserves tour costs, local search
// and EAX return permutations whose reported gains are exact, crossovers and mutations keep
// permutations.
namespace {

std::vector<double> row_major(const TourProblem& p) {
  const int n = p.n_nodes();
  std::vector<double> c(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) c[static_cast<std::size_t>(i) * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)] = p.cost(i, j);
  return c;
}

bool is_permutation_of_range(std::vector<int> v, int n) {
  if (static_cast<int>(v.size()) != n) return false;
  std::sort(v.begin(), v.end());
  for (int i = 0; i < n; ++i)
    if (v[static_cast<std::size_t>(i)] != i) return false;
  return true;
}

}  // namespace

TEST(GaParts, SymmetricEmbeddingPreservesTourCosts) {
  std::mt19937 rng(21);
  for (const bool symmetric : {true, false}) {
    const TourProblem p = test_support::random_tour_problem(rng, 30, 1, symmetric, 0.0);
    const SymmetricTsp tsp = make_symmetric_tsp(row_major(p), 30);
    EXPECT_EQ(tsp.doubled, !symmetric);
    std::vector<int> cities(30);
    std::iota(cities.begin(), cities.end(), 0);
    for (int trial = 0; trial < 20; ++trial) {
      std::shuffle(cities.begin(), cities.end(), rng);
      const std::vector<int> tour = to_symmetric_tour(tsp, cities);
      EXPECT_NEAR(tsp.tour_length(tour) + tsp.offset, tour_cost(p, cities), 1e-6);
      EXPECT_EQ(to_city_tour(tsp, tour), cities);
      std::vector<int> reversed(tour.rbegin(), tour.rend());
      if (!symmetric) {
        // Read in the embedding's own direction: the same cycle, possibly rotated.
        std::vector<int> back = to_city_tour(tsp, reversed);
        std::rotate(back.begin(), std::find(back.begin(), back.end(), cities.front()), back.end());
        EXPECT_EQ(back, cities);
      }
    }
  }
}

TEST(GaParts, LocalSearchAndEaxReportExactGains) {
  std::mt19937 rng(8);
  for (const bool symmetric : {true, false}) {
    const TourProblem p = test_support::random_tour_problem(rng, 60, 1, symmetric, 0.0);
    const SymmetricTsp tsp = make_symmetric_tsp(row_major(p), 60);
    LocalSearch search(tsp);
    EaxCrossover eax(tsp);
    GaRng ga_rng(1, 0);
    std::vector<int> cities(60);
    std::iota(cities.begin(), cities.end(), 0);
    std::vector<std::vector<int>> optima;
    for (int trial = 0; trial < 6; ++trial) {
      std::shuffle(cities.begin(), cities.end(), rng);
      std::vector<int> tour = to_symmetric_tour(tsp, cities);
      const double before = tsp.tour_length(tour);
      const double gain = search.optimize(tour);
      ASSERT_TRUE(is_permutation_of_range(tour, tsp.n));
      EXPECT_GT(gain, 0.0);
      EXPECT_NEAR(before - tsp.tour_length(tour), gain, 1e-6 * std::abs(before));
      const std::vector<int> back = to_city_tour(tsp, tour);
      ASSERT_TRUE(is_permutation_of_range(back, 60));
      EXPECT_NEAR(tour_cost(p, back), tsp.tour_length(tour) + tsp.offset, 1e-6);
      EXPECT_EQ(search.optimize(tour), 0.0);  // a local optimum stays put
      optima.push_back(tour);
    }
    for (std::size_t i = 0; i + 1 < optima.size(); ++i) {
      std::vector<int> child;
      const double delta = eax.cross(optima[i], optima[i + 1], 30, ga_rng, child);
      ASSERT_TRUE(is_permutation_of_range(child, tsp.n));
      EXPECT_NEAR(tsp.tour_length(child) - tsp.tour_length(optima[i]), delta, 1e-6 * std::abs(tsp.tour_length(optima[i])) + 1e-6);
      EXPECT_TRUE(is_permutation_of_range(to_city_tour(tsp, child), 60));
    }
    std::vector<int> untouched{-1};
    EXPECT_EQ(eax.cross(optima[0], optima[0], 30, ga_rng, untouched), 0.0);
    EXPECT_EQ(untouched, std::vector<int>{-1});
  }
}

TEST(GaParts, CrossoverAndMutationsKeepPermutations) {
  GaRng rng(3, 1);
  std::vector<int> a(25), b(25);
  std::iota(a.begin(), a.end(), 0);
  std::iota(b.begin(), b.end(), 0);
  for (int trial = 0; trial < 100; ++trial) {
    rng.shuffle(a);
    rng.shuffle(b);
    EXPECT_TRUE(is_permutation_of_range(order_crossover(a, b, rng), 25));
    std::vector<int> m = a;
    double_bridge(m, rng);
    EXPECT_TRUE(is_permutation_of_range(m, 25));
    EXPECT_NE(m, a);
    reverse_random_segment(m, rng);
    EXPECT_TRUE(is_permutation_of_range(m, 25));
  }
}

TEST(Ga, OneNodePerClusterWithPermutedClusterIds) {
  // Node v belongs to cluster 11 − v: the plain path must map clusters to nodes, not assume v = c.
  std::mt19937 rng(17);
  TourProblem p = test_support::random_tour_problem(rng, 12, 1, false, 0.0);
  p.cluster.resize(12);
  for (int v = 0; v < 12; ++v) p.cluster[static_cast<std::size_t>(v)] = 11 - v;
  p.start_cluster = 4;
  const Tour exact = held_karp(p);
  const GaResult r = solve_tour(p, small_settings(2));
  expect_valid_tour(p, r.best);
  EXPECT_NEAR(r.best.cost, exact.cost, 1e-9 * exact.cost);
}
