// Lower bounds of tour problems (solvers/tour/one_tree_bound, tour_lower_bound): never above the
// optimum (brute force by Held–Karp DP on small instances of every kind, the proven optima of the
// bundled TSPLIB instances, the best known GTSPLIB tours), and close to it where the Held–Karp
// bound is known to be tight. The gaps are printed (bench/RESULTS.md, "Lower bounds and the
// certified gap", quotes them).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include "io/tsplib.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/tour/branched_cluster_bound.hpp"
#include "solvers/tour/ga/ga_settings.hpp"
#include "solvers/tour/held_karp.hpp"
#include "solvers/tour/one_tree_bound.hpp"
#include "solvers/tour/tour_lower_bound.hpp"
#include "solvers/transfer/transfer_solver.hpp"
#include "tests/support/paper8_fixture.hpp"
#include "tests/support/estimated_costs.hpp"
#include "tests/support/random_tour_problems.hpp"
#include "tests/support/tsplib_optima.hpp"

using namespace robotour;

namespace {

// Relative slack of "bound ≤ optimum": the bound subtracts its own rounding margin, so none.
constexpr double kNoSlack = 0.0;
// The priced bound's rounds as a job gets them by default.
const int kBoundRounds = GaSettings{}.bound_rounds;

double gap_of(double optimum, double bound) { return (optimum - bound) / bound; }

std::size_t u(int i) { return static_cast<std::size_t>(i); }

}  // namespace

TEST(LowerBound, NeverAboveTheOptimumOnSmallProblemsOfEveryKind) {
  std::mt19937 rng(11);
  int plain_symmetric = 0, clustered = 0, noon_bean_better = 0;
  double plain_symmetric_ratio = 0.0, clustered_ratio = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const int clusters = 5 + trial % 5;  // 5..9
    const bool symmetric = trial % 2 == 0;
    const bool plain = trial % 3 == 0;
    TourProblem p = test_support::random_tour_problem(rng, clusters, plain ? 1 : 3, symmetric, trial % 7 == 0 ? 0.2 : 0.0);
    p.closed = (trial / 2) % 2 == 0;
    p.start_cluster = (trial / 4) % 3 == 0 ? static_cast<int>(rng() % static_cast<unsigned>(clusters)) : -1;
    const double optimum = held_karp(p).cost;
    const TourBound b = tour_lower_bound(p, {}, 0);  // never the DP: the 1-tree path
    ASSERT_NE(b.method, "exact");
    ASSERT_LE(b.value, optimum * (1 + kNoSlack)) << "trial " << trial << " " << b.method;
    if (std::isfinite(optimum) && plain && symmetric && p.closed) {
      ++plain_symmetric;
      plain_symmetric_ratio += b.value / optimum;
    }
    if (std::isfinite(optimum) && !plain && p.closed && optimum > 0) {
      ++clustered;
      clustered_ratio += b.value / optimum;
      if (b.method.starts_with("Noon-Bean")) ++noon_bean_better;
    }
    // With the DP allowed the bound is the optimum itself.
    const TourBound exact = tour_lower_bound(p);
    EXPECT_EQ(exact.method, "exact");
    EXPECT_EQ(exact.value, optimum);
  }
  ASSERT_GT(plain_symmetric, 10);
  std::printf("mean bound / optimum, closed symmetric plain instances: %.4f (%d)\n",
              plain_symmetric_ratio / plain_symmetric, plain_symmetric);
  EXPECT_GT(plain_symmetric_ratio / plain_symmetric, 0.9);  // the Held–Karp bound is tight on small instances
  std::printf("mean bound / optimum, closed clustered instances: %.4f (%d; the Noon-Bean bound the larger in %d)\n",
              clustered_ratio / clustered, clustered, noon_bean_better);
  EXPECT_GT(noon_bean_better, 0);  // the tightening counts somewhere
}

TEST(LowerBound, HeldKarpBoundOfARegularPolygonIsItsPerimeter) {
  // Every 1-tree weighs at least the perimeter under π = 0 already minus one side; the ascent
  // closes it: the bound reaches the optimum (the polygon) to 1e-6.
  const int n = 40;
  std::vector<double> x, y;
  for (int i = 0; i < n; ++i) x.push_back(std::cos(2 * std::numbers::pi * i / n)), y.push_back(std::sin(2 * std::numbers::pi * i / n));
  BoundGraph g{n, [&](int a, int b) { return std::hypot(x[a] - x[b], y[a] - y[b]); }, {}, {}};
  const double perimeter = n * std::hypot(x[1] - x[0], y[1] - y[0]);
  const OneTreeBound b = held_karp_bound(g);
  EXPECT_LE(b.value, perimeter);
  EXPECT_GT(b.value, perimeter * (1 - 1e-6));
}

// A floor (a cheaper value ≤ every cost) only lets Prim skip cost evaluations: the same bound to
// the bit, on the complete and on the candidate ascent, with fewer evaluations.
TEST(LowerBound, AFloorSkipsCostsAndChangesNoBit) {
  for (int n : {120, 600}) {
    std::mt19937_64 rng(static_cast<unsigned>(n));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<double> x, y;
    for (int i = 0; i < n; ++i) x.push_back(unit(rng)), y.push_back(unit(rng));
    long evaluations = 0;
    // The cost is the distance plus a term the floor leaves out, as the torque-aware price
    // over the velocity-limit time.
    const auto cost = [&](int a, int b) {
      ++evaluations;
      const double d = std::hypot(x[a] - x[b], y[a] - y[b]);
      return d + 0.3 * std::sqrt(d);
    };
    const BoundGraph plain{n, cost, {}, {}};
    const OneTreeBound without = held_karp_bound(plain);
    const long plain_evaluations = evaluations;
    evaluations = 0;
    const BoundGraph floored{n, cost, {}, [&](int a, int b) { return std::hypot(x[a] - x[b], y[a] - y[b]); }};
    const OneTreeBound with = held_karp_bound(floored);
    EXPECT_EQ(with.value, without.value) << n;
    EXPECT_EQ(with.iterations, without.iterations) << n;
    EXPECT_LT(evaluations, plain_evaluations) << n;
    std::printf("n = %d: %ld cost evaluations with the floor, %ld without\n", n, evaluations, plain_evaluations);
  }
}

TEST(LowerBound, DisconnectedGraphHasNoTourAndAnInfiniteBound) {
  BoundGraph g{6, [](int a, int b) { return (a < 3) == (b < 3) ? 1.0 : std::numeric_limits<double>::infinity(); }, {}, {}};
  EXPECT_EQ(held_karp_bound(g).value, std::numeric_limits<double>::infinity());
}

TEST(LowerBound, TsplibInstancesStayBelowTheirProvenOptima) {
  const auto optima = test_support::read_tsplib_optima(ROBOTOUR_TSPLIB_DIR);
  ASSERT_FALSE(optima.empty());
  for (const auto& o : optima) {
    const TsplibInstance inst = read_tsplib_instance(o.path);
    const TourBound b = tour_lower_bound(inst.problem, {}, 0);
    const double gap = gap_of(o.optimum, b.value);
    std::printf("%-9s %-4s n = %4d  optimum %8.0f  bound %12.3f  gap %.3f %%  (%s, %d iterations)\n", o.name.c_str(),
                o.type.c_str(), o.dimension, o.optimum, b.value, 100 * gap, b.method.c_str(), b.iterations);
    EXPECT_LE(b.value, o.optimum) << o.name;
    // Held–Karp is within ~1 % on these TSP instances; the 2n transform of the ATSPs is weaker.
    EXPECT_LT(gap, o.type == "TSP" ? 0.02 : 0.15) << o.name;
  }
}

TEST(LowerBound, SparseAscentIsStillACompleteGraphBound) {
  // kroA100 with the ascent forced onto 10 nearest neighbours: the value is a complete-graph 1-tree.
  const auto optima = test_support::read_tsplib_optima(ROBOTOUR_TSPLIB_DIR);
  for (const auto& o : optima) {
    if (o.name != "kroA100" && o.name != "a280") continue;
    const TsplibInstance inst = read_tsplib_instance(o.path);
    AscentSettings sparse;
    sparse.complete_ascent_max_nodes = 10;
    const TourBound b = tour_lower_bound(inst.problem, sparse, 0);
    const double gap = gap_of(o.optimum, b.value);
    std::printf("%-9s sparse ascent: bound %.3f gap %.3f %% (%d iterations)\n", o.name.c_str(), b.value, 100 * gap, b.iterations);
    EXPECT_LE(b.value, o.optimum);
    EXPECT_LT(gap, 0.02);
  }
}

TEST(LowerBound, SparseCostsWithLowerBoundsForUnlistedPairs) {
  // 60 random points; listed: each point's 6 nearest at their distance; unlisted: 0.8 × the distance
  // (a valid lower bound). The bound stays below the true optimum of the full matrix and close to
  // the full matrix's own bound.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coord(0, 100);
  const int n = 60;
  std::vector<double> x(n), y(n);
  for (int i = 0; i < n; ++i) x[i] = coord(rng), y[i] = coord(rng);
  const auto dist = [&](int a, int b) { return std::hypot(x[a] - x[b], y[a] - y[b]); };
  TourProblem dense;
  dense.cost = Eigen::MatrixXd::Zero(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) dense.cost(a, b) = a == b ? 0 : dist(a, b);
  std::vector<ListedCost> pairs;
  for (int a = 0; a < n; ++a) {
    std::vector<std::pair<double, int>> row;
    for (int b = 0; b < n; ++b)
      if (b != a) row.emplace_back(dist(a, b), b);
    std::sort(row.begin(), row.end());
    for (int k = 0; k < 6; ++k) pairs.emplace_back(a, row[k].second, row[k].first), pairs.emplace_back(row[k].second, a, row[k].first);
  }
  TourProblem sparse;
  sparse.sparse = std::make_shared<const SparseCosts>(
      make_sparse_costs(n, pairs, [&](int a, int b) { return 0.8 * dist(a, b); }, {}, 150.0, true));
  const TourBound full = tour_lower_bound(dense);
  const TourBound partial = tour_lower_bound(sparse);
  std::printf("full matrix bound %.3f, listed + 0.8 × distance bound %.3f\n", full.value, partial.value);
  EXPECT_LE(partial.value, full.value + 1e-9);  // every cost is ≤ the full matrix's
  EXPECT_GT(partial.value, 0.95 * full.value);  // a tour's edges are nearly all listed
  // The same problem open, with a fixed start, and asymmetric through the doubled graph.
  TourProblem open = dense;
  open.closed = false;
  open.start_cluster = 3;
  const TourBound ob = tour_lower_bound(open);
  EXPECT_LT(ob.value, full.value);
  EXPECT_GT(ob.value, 0.9 * full.value);
}

TEST(LowerBound, GtsplibStaysBelowBestKnown) {
  const std::string dir = ROBOTOUR_SOURCE_DIR "/tests/data/gtsplib";
  std::ifstream table(dir + "/BEST_KNOWN.tsv");
  std::string line;
  std::getline(table, line);
  int checked = 0;
  while (std::getline(table, line)) {
    std::istringstream row(line);
    std::string name;
    int dimension = 0, sets = 0;
    double best = 0;
    if (!(row >> name >> dimension >> sets >> best)) continue;
    const TsplibInstance inst = read_tsplib_instance(dir + "/" + name + ".gtsp");
    const TourBound b = tour_lower_bound(inst.problem);
    std::printf("%-9s sets %3d  best known %7.0f  bound %10.3f  gap %.3f %%  (%s)\n", name.c_str(), sets, best, b.value,
                100 * gap_of(best, b.value), b.method.c_str());
    EXPECT_LE(b.value, best) << name;
    EXPECT_GT(b.value, 0.5 * best) << name;
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

// The sparse bound problem prices an unsolved pair at max_j |Δq_j| / q̇_max,j (engine/
// sparse_sequencing.cpp): below every verified transfer's time, for optimised paths round the
// work plane (elbow3, every paper8 pair) and for straight lines of all six PUMA joints.
TEST(LowerBound, VelocityLimitTimeIsBelowEveryVerifiedTransfer) {
  const auto speed_bound = [](const RobotModel& m, const JointVec& a, const JointVec& b) {
    return (a - b).cwiseAbs().cwiseQuotient(m.velocity_limits).maxCoeff();
  };
  double least_ratio = std::numeric_limits<double>::infinity();
  {
    const RobotModel m = make_elbow3();
    TransferSolver solver(m, {test_support::paper8_work_plane()}, TransferSettings{});
    const auto q = test_support::paper8_configurations();
    for (std::size_t a = 0; a < q.size(); ++a)
      for (std::size_t b = 0; b < q.size(); ++b) {
        if (a == b) continue;
        const TransferResult r = solver.solve(q[a], q[b]);
        if (!std::isfinite(r.time)) continue;
        EXPECT_GE(r.time, speed_bound(m, q[a], q[b])) << a << " → " << b;
        least_ratio = std::min(least_ratio, r.time / speed_bound(m, q[a], q[b]));
      }
  }
  {
    const RobotModel m = make_puma560_6dof();
    TransferSettings straight;
    straight.optimize_path = false;
    TransferSolver solver(m, {}, straight);
    std::mt19937 rng(2);
    int solved = 0;
    for (int k = 0; k < 40; ++k) {
      JointVec a(m.dof()), b(m.dof());
      for (int j = 0; j < m.dof(); ++j) {
        std::uniform_real_distribution<double> in(0.8 * m.lower[j], 0.8 * m.upper[j]);
        a[j] = in(rng), b[j] = in(rng);
      }
      const TransferResult r = solver.solve(a, b);
      if (!std::isfinite(r.time)) continue;
      ++solved;
      EXPECT_GE(r.time, speed_bound(m, a, b)) << k;
      least_ratio = std::min(least_ratio, r.time / speed_bound(m, a, b));
    }
    EXPECT_GT(solved, 10);
  }
  std::printf("least verified time / velocity-limit bound: %.4f\n", least_ratio);
}

// The node multipliers of the clustered bound (tour_lower_bound.cpp, docs/lower_bounds.md
// "Clusters, one node in and out"): on small random clustered problems, never above the DP
// optimum and never below the cluster graph alone (its first round is that graph), and tighter on
// some.
TEST(LowerBound, NodeMultipliersNeverLoosenTheClusterBoundNorPassTheOptimum) {
  std::mt19937 rng(29);
  AscentSettings plain_graph;
  plain_graph.cluster_rounds = 0;
  int clustered = 0, tighter = 0;
  double ratio_before = 0.0, ratio_after = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const int clusters = 4 + trial % 5;  // 4..8
    TourProblem p = test_support::random_tour_problem(rng, clusters, 2 + trial % 3, true, trial % 5 == 0 ? 0.2 : 0.0);
    if (p.one_node_per_cluster()) continue;
    const double optimum = held_karp(p).cost;
    const TourBound before = tour_lower_bound(p, plain_graph, 0);
    const TourBound after = tour_lower_bound(p, {}, 0);
    ASSERT_LE(after.value, optimum) << "trial " << trial << " " << after.method;
    ASSERT_GE(after.value, before.value) << "trial " << trial;
    if (!std::isfinite(optimum)) continue;
    ++clustered;
    ratio_before += before.value / optimum;
    ratio_after += after.value / optimum;
    if (after.value > before.value) ++tighter;
  }
  ASSERT_GT(clustered, 100);
  std::printf("mean bound / optimum over %d clustered instances: %.4f without, %.4f with node multipliers "
              "(tighter on %d)\n",
              clustered, ratio_before / clustered, ratio_after / clustered, tighter);
  EXPECT_GT(tighter, clustered / 4);
}

TEST(LowerBound, NodeMultipliersForbidEnteringAndLeavingByDifferentNodes) {
  // Five clusters on a ring, two nodes each: "in" and "out". Only out(i) → in(i + 1) is cheap (1),
  // every other pair costs 10. The cluster graph sees a ring of cheap edges (bound 5), but a tour
  // uses one node per cluster for both of its edges, so at most two ring edges are cheap: the
  // optimum is 2·1 + 3·10 = 32. The multipliers must recover most of that.
  const int m = 5;
  TourProblem p;
  for (int c = 0; c < m; ++c) p.cluster.push_back(c), p.cluster.push_back(c);
  p.cost = Eigen::MatrixXd::Constant(2 * m, 2 * m, 10.0);
  for (int c = 0; c < m; ++c) {
    const int out = 2 * c + 1, in_next = 2 * ((c + 1) % m);
    p.cost(out, in_next) = p.cost(in_next, out) = 1.0;
  }
  const double optimum = held_karp(p).cost;
  ASSERT_EQ(optimum, 32.0);
  AscentSettings plain_graph;
  plain_graph.cluster_rounds = 0;
  const TourBound before = tour_lower_bound(p, plain_graph, 0);
  const TourBound after = tour_lower_bound(p, {}, 0);
  std::printf("ring of in/out clusters: optimum %.1f, cluster graph %.3f (%s), node multipliers %.3f (%s)\n", optimum,
              before.value, before.method.c_str(), after.value, after.method.c_str());
  EXPECT_LE(after.value, optimum);
  EXPECT_GT(after.value, 2.0 * before.value);
}

namespace {

// A clustered problem shaped like a robot's: `points` task points in the unit square, each with
// `configs` configurations that sit at the point plus an offset of up to `spread` in a second
// pair of coordinates (an arm's other joints), the cost of two configurations the distance in
// all four coordinates. Configurations of one point are far apart in the offsets, so a tour
// that enters a point by one and leaves by another is much cheaper on the cluster graph.
TourProblem configuration_problem(std::mt19937& rng, int points, int configs, double spread) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::array<double, 4>> at;
  TourProblem p;
  for (int c = 0; c < points; ++c) {
    const double x = unit(rng), y = unit(rng);
    for (int k = 0; k < configs; ++k) {
      at.push_back({x, y, spread * unit(rng), spread * unit(rng)});
      p.cluster.push_back(c);
    }
  }
  const int n = static_cast<int>(at.size());
  p.cost = Eigen::MatrixXd::Zero(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      double d2 = 0.0;
      for (int j = 0; j < 4; ++j) d2 += (at[u(a)][u(j)] - at[u(b)][u(j)]) * (at[u(a)][u(j)] - at[u(b)][u(j)]);
      p.cost(a, b) = std::sqrt(d2);
    }
  return p;
}

}  // namespace

// The configuration branching (branched_cluster_bound.hpp, docs/lower_bounds.md "Branching on the
// configurations"): on small random clustered instances, uniform and robot-shaped, never above
// the DP optimum, never below its own unsplit root, and on the robot-shaped ones far above the
// cluster graph and mostly at the optimum.
TEST(LowerBound, BranchedClusterBoundNeverPassesTheOptimumAndClosesMostOfTheClusterGap) {
  std::mt19937 rng(53);
  int shaped = 0, at_optimum = 0, tighter = 0;
  double ratio_root = 0.0, ratio_branched = 0.0;
  for (int trial = 0; trial < 120; ++trial) {
    const bool uniform = trial % 3 == 0;
    TourProblem p = uniform ? test_support::random_tour_problem(rng, 5 + trial % 5, 3, true, trial % 6 == 0 ? 0.2 : 0.0)
                            : configuration_problem(rng, 5 + trial % 5, 2 + trial % 3, 0.5);
    if (p.one_node_per_cluster()) continue;
    const double optimum = held_karp(p).cost;
    const BranchedBound b = branched_cluster_bound(p);
    ASSERT_LE(b.value, optimum) << "trial " << trial;
    ASSERT_GE(b.value, b.root) << "trial " << trial;
    if (uniform || !std::isfinite(optimum)) continue;
    ++shaped;
    ratio_root += b.root / optimum;
    ratio_branched += b.value / optimum;
    if (b.value > b.root) ++tighter;
    if (b.value >= optimum * (1 - 1e-6)) ++at_optimum;
  }
  std::printf("robot-shaped: mean bound / optimum over %d instances: cluster graph %.4f, branched %.4f (tighter on %d, "
              "at the optimum on %d)\n",
              shaped, ratio_root / shaped, ratio_branched / shaped, tighter, at_optimum);
  EXPECT_GT(tighter, shaped / 2);
  EXPECT_GT(at_optimum, shaped / 2);
  EXPECT_GT(ratio_branched / shaped, 0.99);
}

// The ring of in/out clusters (above): the branching forces each cluster's two edges to one node.
TEST(LowerBound, BranchedClusterBoundForbidsEnteringAndLeavingByDifferentNodes) {
  const int m = 5;
  TourProblem p;
  for (int c = 0; c < m; ++c) p.cluster.push_back(c), p.cluster.push_back(c);
  p.cost = Eigen::MatrixXd::Constant(2 * m, 2 * m, 10.0);
  for (int c = 0; c < m; ++c) {
    const int out = 2 * c + 1, in_next = 2 * ((c + 1) % m);
    p.cost(out, in_next) = p.cost(in_next, out) = 1.0;
  }
  const BranchedBound b = branched_cluster_bound(p);
  std::printf("ring of in/out clusters: cluster graph %.3f, branched %.3f (%d leaves split)\n", b.root, b.value, b.expanded);
  EXPECT_LE(b.value, 32.0);
  EXPECT_GT(b.value, 32.0 * (1 - 1e-6));
  EXPECT_LT(b.root, 6.0);
}

// The work limit ends the search: with none left the bound is the unsplit root's.
TEST(LowerBound, BranchedClusterBoundStopsAtItsWorkLimit) {
  std::mt19937 rng(59);
  const TourProblem p = configuration_problem(rng, 9, 4, 0.5);
  const BranchedBound none = branched_cluster_bound(p, {}, 0.0), some = branched_cluster_bound(p);
  EXPECT_EQ(none.expanded, 0);
  EXPECT_EQ(none.value, none.root);
  EXPECT_GT(some.expanded, 0);
  EXPECT_GT(some.value, none.value);
}

namespace {

// The exact costs of a dense problem, checking that only estimated pairs are asked for.
ExactCosts exact_from(const TourProblem& dense, const TourProblem& sparse, std::size_t* asked) {
  return [&dense, &sparse, asked](const std::vector<std::pair<int, int>>& pairs) {
    std::vector<double> out;
    for (const auto& [a, b] : pairs) {
      EXPECT_EQ(sparse.sparse->slot(a, b), SparseCosts::npos) << a << " " << b;
      out.push_back(dense.cost(a, b));
    }
    *asked += pairs.size();
    return out;
  };
}

// The priced bound of `sparse` (its estimated pairs priced at their `dense` costs) and the plain
// bound, after the checks every priced bound must pass: never above the optimum, its first round
// the plain bound to the bit, never below it, and exactly the pairs it asked for priced.
struct PricedAndPlain {
  PricedBound priced;
  double plain = 0.0;
};
PricedAndPlain priced_and_plain(const TourProblem& dense, const TourProblem& sparse, double optimum, int trial) {
  std::size_t asked = 0;
  const PricedBound priced = priced_lower_bound(sparse, exact_from(dense, sparse, &asked), kBoundRounds, {}, 0);
  const TourBound plain = tour_lower_bound(sparse, {}, 0);
  EXPECT_LE(priced.bound.value, optimum) << "trial " << trial;
  EXPECT_EQ(priced.values.empty() ? -1.0 : priced.values.front(), plain.value) << "trial " << trial;
  EXPECT_GE(priced.bound.value, plain.value) << "trial " << trial;
  EXPECT_EQ(priced.priced, asked) << "trial " << trial;
  return {priced, plain.value};
}

}  // namespace

// The priced bound (tour_lower_bound.hpp, docs/lower_bounds.md "Pricing the 1-tree's estimated
// pairs"): on small random instances whose unlisted pairs are priced far below their cost, never
// above the DP optimum, its first round tour_lower_bound's bound to the bit, never below it, and
// far tighter once the pairs are priced.
TEST(LowerBound, PricedBoundNeverPassesTheOptimumAndStartsFromThePlainBound) {
  std::mt19937 rng(41);
  int tighter = 0;
  double ratio_plain = 0.0, ratio_priced = 0.0;
  const int trials = 60;
  for (int trial = 0; trial < trials; ++trial) {
    const int n = 7 + trial % 6;  // 7..12 points in the unit square
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<double> x(u(n)), y(u(n));
    for (int i = 0; i < n; ++i) x[u(i)] = unit(rng), y[u(i)] = unit(rng);
    TourProblem dense;
    dense.cost = Eigen::MatrixXd::Zero(n, n);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) dense.cost(a, b) = std::hypot(x[u(a)] - x[u(b)], y[u(a)] - y[u(b)]);
    const TourProblem sparse = test_support::with_estimates(dense, 2, 0.3, 0.2);
    const double optimum = held_karp(dense).cost;
    const auto [priced, plain] = priced_and_plain(dense, sparse, optimum, trial);
    ratio_plain += plain / optimum;
    ratio_priced += priced.bound.value / optimum;
    if (priced.bound.value > plain) ++tighter;
  }
  std::printf("mean bound / optimum over %d instances, unlisted pairs at 0.3 × their cost: %.4f, priced %.4f "
              "(tighter on %d)\n",
              trials, ratio_plain / trials, ratio_priced / trials, tighter);
  EXPECT_GT(tighter, trials / 2);
  EXPECT_GT(ratio_priced / trials, 0.9);
}

// The priced bound of clustered problems (priced_cluster_bound.hpp): on small random clustered
// instances whose unlisted node pairs are priced far below their cost, never above the DP
// optimum, its first round tour_lower_bound's bound to the bit, never below it, tighter on most
// once the node pairs behind the cluster graph are priced, and only estimated pairs asked for.
TEST(LowerBound, PricedClusterBoundNeverPassesTheOptimumAndStartsFromThePlainBound) {
  std::mt19937 rng(47);
  int tighter = 0;
  double ratio_plain = 0.0, ratio_priced = 0.0, ratio_dense = 0.0;
  const int trials = 40;
  for (int trial = 0; trial < trials; ++trial) {
    TourProblem dense = test_support::random_tour_problem(rng, 6 + trial % 4, 3, true, 0.0);
    if (dense.one_node_per_cluster()) continue;
    TourProblem sparse = test_support::with_estimates(dense, 2, 0.3, 0.2);
    sparse.cluster = dense.cluster;
    const double optimum = held_karp(dense).cost;
    const auto [priced, plain] = priced_and_plain(dense, sparse, optimum, trial);
    ratio_plain += plain / optimum;
    ratio_priced += priced.bound.value / optimum;
    ratio_dense += tour_lower_bound(dense, {}, 0).value / optimum;
    if (priced.bound.value > plain) {
      ++tighter;
      EXPECT_EQ(priced.bound.method.rfind("cluster 1-tree, pairs priced", 0), 0u) << "trial " << trial << " " << priced.bound.method;
    }
  }
  std::printf("clustered: mean bound / optimum over %d instances, unlisted pairs at 0.3 × their cost: %.4f, priced "
              "%.4f (tighter on %d), every pair exact %.4f\n",
              trials, ratio_plain / trials, ratio_priced / trials, tighter, ratio_dense / trials);
  EXPECT_GT(tighter, trials / 2);
  EXPECT_GT(ratio_priced / trials, 0.8);
}

// On the bundled TSPLIB instances with five listed partners per city and every other pair at
// half its length: the priced bound stays below the proven optimum and comes within 1 % of the
// dense matrix's own bound, where the estimates alone are far below it. a280 also with the ascent
// on candidate edges (the path of problems above 400 nodes).
TEST(LowerBound, PricedBoundOnTsplibStaysBelowTheOptimumAndReachesTheDenseBound) {
  const auto optima = test_support::read_tsplib_optima(ROBOTOUR_TSPLIB_DIR);
  int checked = 0;
  for (const auto& o : optima) {
    if (o.type != "TSP") continue;
    const TsplibInstance inst = read_tsplib_instance(o.path);
    const TourProblem sparse = test_support::with_estimates(inst.problem, 5, 0.5, 0.4);
    AscentSettings settings;
    if (o.name == "a280") settings.complete_ascent_max_nodes = 100;
    const TourBound dense = tour_lower_bound(inst.problem, settings, 0);
    const TourBound plain = tour_lower_bound(sparse, settings, 0);
    std::size_t asked = 0;
    const PricedBound priced = priced_lower_bound(sparse, exact_from(inst.problem, sparse, &asked), kBoundRounds,
                                                  settings, 0);
    std::printf("%-9s optimum %7.0f  dense bound %10.3f  estimates %10.3f  priced %10.3f (%d rounds, %zu pairs, %s)\n",
                o.name.c_str(), o.optimum, dense.value, plain.value, priced.bound.value, priced.rounds, priced.priced,
                priced.settled ? "settled" : "not settled");
    EXPECT_LE(priced.bound.value, o.optimum) << o.name;
    EXPECT_LT(plain.value, 0.97 * dense.value) << o.name;
    EXPECT_GT(priced.bound.value, 0.99 * dense.value) << o.name;
    EXPECT_EQ(priced.bound.method, "1-tree, pairs priced") << o.name;
    ++checked;
  }
  EXPECT_EQ(checked, 6);
}

// A pair whose exact cost is unknown (NaN) keeps its estimate: with none known the bound is the
// estimates' own, after one round. Start penalties of the wrong size are refused.
TEST(LowerBound, PricedBoundKeepsEstimatesWithoutExactCosts) {
  const auto optima = test_support::read_tsplib_optima(ROBOTOUR_TSPLIB_DIR);
  const TsplibInstance inst = read_tsplib_instance(optima.front().path);
  const TourProblem sparse = test_support::with_estimates(inst.problem, 5, 0.5, 0.4);
  const ExactCosts unknown = [](const std::vector<std::pair<int, int>>& pairs) {
    return std::vector<double>(pairs.size(), std::numeric_limits<double>::quiet_NaN());
  };
  const PricedBound priced = priced_lower_bound(sparse, unknown, kBoundRounds, {}, 0);
  EXPECT_EQ(priced.bound.value, tour_lower_bound(sparse, {}, 0).value);
  EXPECT_EQ(priced.rounds, 1);
  EXPECT_GT(priced.priced, 0u);
  const std::vector<double> wrong(3, 0.0);
  EXPECT_THROW(held_karp_bound({10, [](int, int) { return 1.0; }, {}, {}}, {}, nullptr, &wrong), std::invalid_argument);
}

// Any start penalties give a bound: random ones on small instances never pass the DP optimum.
TEST(LowerBound, AnyStartPenaltiesGiveABound) {
  std::mt19937 rng(43);
  for (int trial = 0; trial < 40; ++trial) {
    TourProblem p = test_support::random_tour_problem(rng, 6 + trial % 5, 1, true, 0.0);
    const int n = p.n_nodes();
    const double optimum = held_karp(p).cost;
    std::normal_distribution<double> noise(0.0, 0.3 * p.cost.maxCoeff());
    std::vector<double> start(u(n));
    for (double& s : start) s = noise(rng);
    const BoundGraph g{n, [&p](int a, int b) { return p.cost(a, b); }, {}, {}};
    const OneTreeBound b = held_karp_bound(g, {}, nullptr, &start);
    ASSERT_LE(b.value, optimum) << "trial " << trial;
  }
}
