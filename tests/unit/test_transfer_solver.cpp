// The transfer solver end to end: verification bounds, time-reversal symmetry and mirroring,
// optimised ≤ straight, the docs/problem.md work plane as an obstacle, joint limits, infeasible and
// degenerate pairs, determinism across solver objects and threads, and the default optimiser
// against the Ipopt reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "solvers/path/hermite_path.hpp"
#include "solvers/path/path_grid.hpp"
#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/toppra/toppra.hpp"
#include "solvers/transfer/ipopt_optimizer.hpp"
#include "solvers/transfer/transfer_solver.hpp"
#include "tests/support/paper8_fixture.hpp"

using namespace robotour;

namespace {

// Independent check of a verified result: rebuild its time law and evaluate the full inverse
// dynamics (not the path projection) at check_factor × N points, stretched by the reported α.
double worst_bound_ratio(const RobotModel& model, const Vec3& qa, const Vec3& qb, const TransferResult& r,
                         const TransferSettings& settings) {
  const HermitePath path(qa, qb, r.slopes);
  PathGrid grid;
  grid.compute(model, path, settings.grid);
  Toppra toppra;
  EXPECT_TRUE(toppra.solve(model, grid).ok());
  const int f = settings.check_factor, n = settings.grid;
  const double alpha = r.alpha;
  double worst = 0.0;
  for (int k = 0; k < n; ++k)
    for (int i = 0; i <= f; ++i) {
      const double s = (k + static_cast<double>(i) / f) / n;
      const double x = std::max(0.0, toppra.x()[k] + (toppra.x()[k + 1] - toppra.x()[k]) * i / f);
      const double sd = std::sqrt(x) / alpha, sdd = toppra.a()[k] / (alpha * alpha);
      JointVec q, dq, ddq;
      path.evaluate(s, q, dq, ddq);
      Vec3 tau = inverse_dynamics<double>(model, q, dq * sd, dq * sdd + ddq * sd * sd);
      // At the rest points the motion is about to start (or has just ended) along q': Coulomb
      // friction already acts in that direction, as in the verification.
      if (sd == 0.0) tau += model.coulomb.cwiseProduct(dq.cwiseSign());
      worst = std::max(worst, tau.cwiseAbs().cwiseQuotient(model.torque_limits).maxCoeff());
      worst = std::max(worst, (dq * sd).cwiseAbs().cwiseQuotient(model.velocity_limits).maxCoeff());
    }
  return worst;
}

}  // namespace

TEST(TransferSolver, StraightLineIsVerifiedOnTheFineGrid) {
  const RobotModel model = make_elbow3();
  TransferSettings settings;
  settings.optimize_path = false;
  TransferSolver solver(model, {}, settings);
  const auto q = test_support::paper8_configurations();
  for (int a = 0; a < 8; ++a) {
    const int b = (a + 3) % 8;
    const TransferResult r = solver.solve(q[a], q[b]);
    ASSERT_EQ(r.status, TransferStatus::straight) << r.message;
    EXPECT_EQ(r.time, r.straight_time);
    EXPECT_GE(r.alpha, 1.0);
    EXPECT_LE(r.max_torque_ratio, 1.0 + 1e-9);
    EXPECT_LE(r.max_velocity_ratio, 1.0 + 1e-9);
    EXPECT_GT(std::max(r.max_torque_ratio, r.max_velocity_ratio), 0.999);  // time-optimal: a bound is hit
    EXPECT_LE(worst_bound_ratio(model, q[a], q[b], r, settings), 1.0 + 1e-9);
    EXPECT_NEAR(r.angular_travel, (q[b] - q[a]).cwiseAbs().sum(), 1e-12);
  }
}

TEST(TransferSolver, FrictionlessTimesAreSymmetricAndMirrorsReproduceTheReversePath) {
  const RobotModel model = make_elbow3();
  TransferSolver solver(model, {}, TransferSettings{});
  const auto q = test_support::paper8_configurations();
  const Slopes bent = slope_values({0.9, 1.1, -1.6, 0.5, -0.7, 1.4});
  for (int a = 0; a < 8; a += 2) {
    const int b = (a + 5) % 8;
    for (const Slopes& u : {HermitePath::straight_slopes(q[a], q[b]), bent}) {
      const TransferResult fwd = solver.evaluate_path(q[a], q[b], u);
      const TransferResult rev = solver.evaluate_path(q[b], q[a], HermitePath::reversed_slopes(u));
      ASSERT_TRUE(is_feasible(fwd.status) && is_feasible(rev.status)) << fwd.message << rev.message;
      EXPECT_NEAR(rev.time / fwd.time, 1.0, 1e-9) << a << "->" << b;
      EXPECT_NEAR(rev.path_length, fwd.path_length, 1e-9);
      EXPECT_NEAR(rev.angular_travel, fwd.angular_travel, 1e-12);
    }
  }
  // mirror_result of an optimised transfer, re-verified on the reverse pair, gives the same time.
  const TransferResult r = solver.solve(q[1], q[6]);
  const TransferResult m = mirror_result(r);
  EXPECT_EQ(m.slopes, HermitePath::reversed_slopes(r.slopes));
  const TransferResult check = solver.evaluate_path(q[6], q[1], m.slopes);
  EXPECT_NEAR(check.time / r.time, 1.0, 1e-9);
}

TEST(TransferSolver, FrictionBreaksTheSymmetry) {
  RobotModel model = make_elbow3();
  model.viscous = Vec3(5.0, 8.0, 3.0);
  model.coulomb = Vec3(2.0, 4.0, 1.5);
  TransferSolver solver(model, {}, TransferSettings{});
  const auto q = test_support::paper8_configurations();
  const Slopes u = HermitePath::straight_slopes(q[0], q[7]);
  const TransferResult fwd = solver.evaluate_path(q[0], q[7], u);
  const TransferResult rev = solver.evaluate_path(q[7], q[0], HermitePath::reversed_slopes(u));
  ASSERT_TRUE(is_feasible(fwd.status) && is_feasible(rev.status));
  EXPECT_GT(std::abs(rev.time / fwd.time - 1.0), 1e-4);
  EXPECT_LE(fwd.max_torque_ratio, 1.0 + 1e-9);
  EXPECT_LE(rev.max_torque_ratio, 1.0 + 1e-9);
  EXPECT_LE(worst_bound_ratio(model, q[0], q[7], fwd, TransferSettings{}), 1.0 + 1e-9);
}

TEST(TransferSolver, OptimisedIsNeverSlowerThanStraight) {
  const RobotModel model = make_elbow3();
  TransferSolver solver(model, {}, TransferSettings{});
  const auto q = test_support::paper8_configurations();
  double best_gain = 0.0;
  for (int a = 0; a < 8; ++a) {
    const int b = (a * 5 + 3) % 8;
    if (a == b) continue;
    const TransferResult r = solver.solve(q[a], q[b]);
    ASSERT_TRUE(r.status == TransferStatus::optimal || r.status == TransferStatus::fallback) << r.message;
    EXPECT_LE(r.time, r.straight_time * (1.0 + 1e-12));
    EXPECT_LE(r.max_torque_ratio, 1.0 + 1e-9);
    EXPECT_LE(r.max_velocity_ratio, 1.0 + 1e-9);
    EXPECT_LE(worst_bound_ratio(model, q[a], q[b], r, TransferSettings{}), 1.0 + 1e-9);
    EXPECT_GT(r.iterations, 0);
    best_gain = std::max(best_gain, 1.0 - r.time / r.straight_time);
  }
  EXPECT_GT(best_gain, 0.005);  // the path shape does buy time somewhere
}

TEST(TransferSolver, WorkPlaneIsNeverCrossedAndJointLimitsHold) {
  const RobotModel model = make_elbow3();
  const PlaneObstacle plane = test_support::paper8_work_plane();
  TransferSolver solver(model, {plane}, TransferSettings{});
  const auto q = test_support::paper8_configurations();
  const int pairs[][2] = {{0, 1}, {1, 5}, {3, 6}, {2, 4}, {0, 4}};
  for (const auto& p : pairs) {
    const Vec3 &qa = q[p[0]], &qb = q[p[1]];
    const TransferResult r = solver.solve(qa, qb);
    ASSERT_TRUE(r.status == TransferStatus::optimal || r.status == TransferStatus::fallback)
        << p[0] << "->" << p[1] << ": " << r.message;
    EXPECT_TRUE(std::isfinite(r.time));
    EXPECT_LE(r.time, r.straight_time);  // the straight joint line bulges through the plane: +inf
    const HermitePath path(qa, qb, r.slopes);
    double worst = -1.0;
    for (int k = 0; k <= 5000; ++k) {
      const double s = k / 5000.0;
      const Vec3 qs = path.position(s);
      worst = std::max(worst, plane.normal.dot(tip_position(model, qs) - plane.point));
      EXPECT_TRUE((qs.array() >= model.lower.array()).all() && (qs.array() <= model.upper.array()).all());
    }
    EXPECT_LE(worst, 1e-9) << p[0] << "->" << p[1];
    EXPECT_LE(worst_bound_ratio(model, qa, qb, r, TransferSettings{}), 1.0 + 1e-9);
  }
}

TEST(TransferSolver, StraightLineThroughTheWorkPlaneIsReportedAsSuch) {
  const RobotModel model = make_elbow3();
  TransferSettings settings;
  settings.optimize_path = false;
  TransferSolver solver(model, {test_support::paper8_work_plane()}, settings);
  const auto q = test_support::paper8_configurations();
  const TransferResult r = solver.solve(q[0], q[4]);
  EXPECT_EQ(r.status, TransferStatus::infeasible);
  EXPECT_TRUE(std::isinf(r.time));
  EXPECT_NE(r.message.find("plane"), std::string::npos) << r.message;
}

TEST(TransferSolver, JointLimitsConstrainTheOptimisedPath) {
  RobotModel model = make_elbow3();
  const auto q = test_support::paper8_configurations();
  const Vec3 qa = q[0], qb = q[7];
  // Elbow limit just beyond both end points: the path may not swing the elbow past it.
  model.upper[2] = std::max(qa[2], qb[2]) + 0.02;
  TransferSolver solver(model, {}, TransferSettings{});
  const TransferResult r = solver.solve(qa, qb);
  ASSERT_TRUE(is_feasible(r.status)) << r.message;
  JointVec lo, hi;
  HermitePath(qa, qb, r.slopes).joint_range(lo, hi);
  EXPECT_LE(hi[2], model.upper[2] + 1e-9);
  EXPECT_TRUE((lo.array() >= model.lower.array() - 1e-9).all());
}

TEST(TransferSolver, GravityBeyondTheTorqueBoundIsInfeasible) {
  RobotModel model = make_elbow3();
  model.torque_limits[1] = 40.0;  // the shoulder cannot hold the arm out
  TransferSolver solver(model, {}, TransferSettings{});
  const auto q = test_support::paper8_configurations();
  const TransferResult r = solver.solve(q[0], q[2]);
  EXPECT_EQ(r.status, TransferStatus::infeasible);
  EXPECT_TRUE(std::isinf(r.time));
  EXPECT_FALSE(std::isnan(r.straight_time));
  EXPECT_FALSE(std::isnan(r.path_length));
  EXPECT_FALSE(r.message.empty());
}

TEST(TransferSolver, NonFiniteConfigurationIsInfeasibleNotNaN) {
  TransferSolver solver(make_elbow3(), {}, TransferSettings{});
  const Vec3 q = test_support::paper8_configurations()[3];
  const TransferResult r = solver.solve(q, Vec3(q[0], std::nan(""), q[2]));
  EXPECT_EQ(r.status, TransferStatus::infeasible);
  EXPECT_TRUE(std::isinf(r.time));
  for (double v : r.slopes) EXPECT_FALSE(std::isnan(v));
}

TEST(TransferSolver, SameConfigurationIsDegenerate) {
  TransferSolver solver(make_elbow3(), {test_support::paper8_work_plane()}, TransferSettings{});
  const Vec3 q = test_support::paper8_configurations()[3];
  const TransferResult r = solver.solve(q, q);
  EXPECT_EQ(r.status, TransferStatus::degenerate);
  EXPECT_EQ(r.time, 0.0);
  EXPECT_EQ(r.straight_time, 0.0);
}

TEST(TransferSolver, ResultsAreDeterministicAcrossObjectsOrderAndThreads) {
  const RobotModel model = make_elbow3();
  const auto q = test_support::paper8_configurations();
  const int pairs[][2] = {{0, 3}, {5, 2}, {7, 1}};
  std::vector<TransferResult> first;
  {
    TransferSolver solver(model, {test_support::paper8_work_plane()}, TransferSettings{});
    for (const auto& p : pairs) first.push_back(solver.solve(q[p[0]], q[p[1]]));
  }
  auto same = [](const TransferResult& x, const TransferResult& y) {
    return x.time == y.time && x.slopes == y.slopes && x.status == y.status && x.iterations == y.iterations &&
           x.evaluations == y.evaluations && x.alpha == y.alpha;
  };
  // Reverse order, one solver object per thread, two threads at once.
  std::vector<TransferResult> second(3);
  auto work = [&](int parity) {
    TransferSolver solver(model, {test_support::paper8_work_plane()}, TransferSettings{});
    for (int i = 2; i >= 0; --i)
      if (i % 2 == parity) second[i] = solver.solve(q[pairs[i][0]], q[pairs[i][1]]);
  };
  std::thread t0(work, 0), t1(work, 1);
  t0.join();
  t1.join();
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(same(first[i], second[i])) << "pair " << i;
}

// The default (SLSQP with the exact gradient) against the Ipopt reference (ipopt_optimizer.hpp)
// on docs/problem.md pairs with the work plane: never slower than the best start path, the plane
// never crossed on a grid 10× finer than the verification's, and within a few % of Ipopt's
// verified time (bench/log/transfer_solver.md "exact gradient of T*(u), SLSQP default" measures the gaps over
// all 56 ordered pairs; these are the pairs of the plane test above).
TEST(TransferSolver, DefaultCloseToIpopt) {
  const RobotModel model = make_elbow3();
  const PlaneObstacle plane = test_support::paper8_work_plane();
  const TransferSettings tested;
  TransferSolver solver(model, {plane}, tested),
      ipopt(model, {plane}, tested, std::make_unique<IpoptPathOptimizer>());
  const auto q = test_support::paper8_configurations();
  const int pairs[][2] = {{0, 1}, {1, 5}, {3, 6}, {2, 4}, {0, 4}};
  double gap_sum = 0.0, gap_max = -1.0;
  for (const auto& p : pairs) {
    const Vec3 &qa = q[p[0]], &qb = q[p[1]];
    const TransferResult rp = solver.solve(qa, qb), ri = ipopt.solve(qa, qb);
    ASSERT_EQ(rp.status, TransferStatus::optimal) << p[0] << "->" << p[1] << ": " << rp.message;
    ASSERT_TRUE(ri.status == TransferStatus::optimal || ri.status == TransferStatus::fallback) << ri.message;
    ASSERT_TRUE(std::isfinite(rp.time) && std::isfinite(ri.time));
    EXPECT_GT(rp.iterations, 0);
    double best_start = INFINITY;
    for (const Slopes& u : solver.start_slopes(qa, qb))
      best_start = std::min(best_start, solver.evaluate_path(qa, qb, u).time);
    ASSERT_TRUE(std::isfinite(best_start));
    EXPECT_LE(rp.time, best_start * (1.0 + 1e-12)) << p[0] << "->" << p[1];
    const HermitePath path(qa, qb, rp.slopes);
    double worst = -1.0;
    for (int k = 0; k <= 5000; ++k)
      worst = std::max(worst, plane.normal.dot(tip_position(model, path.position(k / 5000.0)) - plane.point));
    EXPECT_LE(worst, 1e-9) << p[0] << "->" << p[1];
    EXPECT_LE(worst_bound_ratio(model, qa, qb, rp, tested), 1.0 + 1e-9);
    const double gap = rp.time / ri.time - 1.0;
    gap_sum += gap;
    gap_max = std::max(gap_max, gap);
  }
  EXPECT_LE(gap_sum / std::size(pairs), 0.01);
  EXPECT_LE(gap_max, 0.05);
  std::printf("slsqp vs ipopt on %zu plane pairs: mean gap %.3f %%, max %.3f %%\n", std::size(pairs),
              100.0 * gap_sum / std::size(pairs), 100.0 * gap_max);
}

// `transfer.optimizer` offers the default alone; a name that is not offered (one of the
// optimisers that were measured against it, or a misspelling) is refused with the accepted list.
TEST(TransferSolver, OptimizerNamesRoundTrip) {
  for (PathOptimizer o : kPathOptimizers) EXPECT_EQ(path_optimizer_from_string(to_string(o)), o);
  EXPECT_EQ(std::size(kPathOptimizers), 1u);
  EXPECT_EQ(kPathOptimizers[0], TransferSettings{}.optimizer);
  for (const char* refused : {"newton", "pattern", "ipopt", "mma", "ccsaq", "cobyla", "pattern+slsqp"}) {
    try {
      path_optimizer_from_string(refused);
      ADD_FAILURE() << refused << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("expected slsqp"), std::string::npos) << e.what();
    }
  }
}
