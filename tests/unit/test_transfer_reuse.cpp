// What the transfer solver's work-saving shortcuts promise: a joint-limit row carries no bound
// only where no slopes in the box can reach the limit, the verifier's cutoff stops only paths
// whose verified time could not be below it, and the evaluators' reuse of the last solve (or
// forward kinematics) at the same slopes gives the bits of a fresh evaluation, and SLSQP's
// skipped gradients leave every iterate as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "solvers/path/hermite_path.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/transfer/nlopt_optimizer.hpp"
#include "solvers/transfer/path_geometry.hpp"
#include "solvers/transfer/sampled_constraints.hpp"
#include "solvers/transfer/slope_evaluator.hpp"
#include "solvers/transfer/start_slopes.hpp"
#include "solvers/transfer/verification.hpp"
#include "tests/support/paper8_fixture.hpp"
#include "tests/support/tilted20_fixture.hpp"

using namespace robotour;
using namespace robotour::test_support;

namespace {

constexpr int kSamples = 20;

Slopes slopes(std::initializer_list<double> v) {
  Slopes u(static_cast<int>(v.size()));
  int i = 0;
  for (double x : v) u[i++] = x;
  return u;
}

}  // namespace

TEST(TransferReuse, JointLimitRowsLoseTheirBoundOnlyWhereTheBoxCannotReachTheLimit) {
  const RobotModel m = make_elbow3();
  const PathGeometry geometry(m, {});
  // Joint 2 starts 0.1 rad inside its upper limit and moves 0.8 rad away: near qa its rows are
  // reachable by the box (half-width 3 × 0.8 rad), joints 1 and 3 stay far from theirs.
  const JointVec qa = Vec3(0.2, m.upper[1] - 0.1, -0.3);
  const JointVec qb = Vec3(0.5, m.upper[1] - 0.9, 0.1);
  const Slopes w = StartSlopes::box_half_widths(qa, qb);
  SampledConstraints rows(m, geometry, kSamples);
  rows.set_endpoints(qa, qb);
  const std::vector<double> lower_before = rows.lower(), upper_before = rows.upper();
  rows.drop_unreachable_limits(w);
  const int dof = m.dof();
  int dropped = 0, kept = 0;
  std::vector<int> dropped_rows;
  for (int i = 0; i < kSamples; ++i) {
    const double s = static_cast<double>(i + 1) / (kSamples + 1);
    for (int j = 0; j < dof; ++j) {
      const int row = i * dof + j;
      if (rows.upper()[row] < SampledConstraints::kNoBound) {
        ++kept;
        EXPECT_EQ(rows.upper()[row], upper_before[row]);
        EXPECT_EQ(rows.lower()[row], lower_before[row]);
        continue;
      }
      ++dropped;
      dropped_rows.push_back(row);
      EXPECT_LE(rows.lower()[row], -SampledConstraints::kNoBound);
      // q_j(s) is linear in u: its extremes over the box are at the box's corners.
      for (int corner = 0; corner < (1 << (2 * dof)); ++corner) {
        Slopes u(2 * dof);
        for (int c = 0; c < 2 * dof; ++c) u[c] = (corner >> c & 1) ? w[c] : -w[c];
        const double q = HermitePath(qa, qb, u).position(s)[j];
        ASSERT_GT(q, m.lower[j]) << "sample " << i << " joint " << j;
        ASSERT_LT(q, m.upper[j]) << "sample " << i << " joint " << j;
      }
    }
  }
  EXPECT_GT(dropped, 0);
  EXPECT_GT(kept, 0);  // joint 2 near qa
  // Called again with a box that reaches every limit, every row has its bounds back.
  rows.drop_unreachable_limits(w * 100.0);
  for (int row : dropped_rows) {
    EXPECT_EQ(rows.upper()[row], upper_before[row]);
    EXPECT_EQ(rows.lower()[row], lower_before[row]);
  }
}

TEST(TransferReuse, VerifierCutoffStopsOnlyPathsWhoseCoarseTimeIsNotBelowIt) {
  const RobotModel m = make_elbow3();
  const std::vector<Vec3> q = paper8_configurations();
  const PathGeometry geometry(m, {});  // the geometry check is not what the cutoff skips
  Verifier verifier(m, geometry, 50, 10);
  // Both directions: the verifier solves the canonical one and reverses the profile.
  for (const auto& [a, b] : {std::pair{q[0], q[3]}, std::pair{q[3], q[0]}}) {
    const HermitePath path(a, b, slopes({0.3, -0.2, 0.4, 0.1, 0.2, -0.3}));
    const VerifiedProfile full = verifier.verify(path);
    ASSERT_TRUE(full.feasible) << full.message;
    ASSERT_GE(full.alpha, 1.0);
    // A cutoff above the coarse time changes nothing, to the bit.
    const VerifiedProfile above = verifier.verify(path, Verifier::Geometry::unchecked, std::nextafter(full.coarse_time, 1e9));
    ASSERT_TRUE(above.feasible);
    EXPECT_EQ(above.time, full.time);
    EXPECT_EQ(above.alpha, full.alpha);
    EXPECT_EQ(above.x, full.x);
    EXPECT_EQ(above.a, full.a);
    // At or below it, the path is reported as not faster, with its coarse time.
    const VerifiedProfile at = verifier.verify(path, Verifier::Geometry::unchecked, full.coarse_time);
    EXPECT_FALSE(at.feasible);
    EXPECT_EQ(at.coarse_time, full.coarse_time);
    EXPECT_EQ(at.message, "not faster than the cutoff");
  }
}

TEST(TransferReuse, GradientAfterTheValueAtTheSameSlopesIsTheFreshGradient) {
  const RobotModel m = make_elbow3();
  const std::vector<Vec3> q = paper8_configurations();
  const PathGeometry geometry(m, {paper8_work_plane()});
  SlopeEvaluator reused(m, geometry, 25, 500), fresh(m, geometry, 25, 500);
  reused.set_pair(q[1], q[5]);
  fresh.set_pair(q[1], q[5]);
  const Slopes u = slopes({0.2, -0.4, 0.3, -0.1, 0.3, 0.2}), v = slopes({0.1, 0.1, -0.2, 0.3, -0.3, 0.1});
  Slopes g_reused, g_fresh;
  const double t = reused.time(u);
  ASSERT_TRUE(std::isfinite(t));
  EXPECT_EQ(reused.time_and_gradient(u, g_reused), t);
  EXPECT_EQ(reused.evaluations(), 1);  // one TOPP-RA solve for both
  EXPECT_EQ(fresh.time_and_gradient(u, g_fresh), t);
  EXPECT_EQ(g_reused, g_fresh);
  // Another point in between: the state follows the last solve, never a stale one.
  ASSERT_TRUE(std::isfinite(reused.time(v)));
  EXPECT_EQ(reused.time_and_gradient(u, g_reused), t);
  EXPECT_EQ(g_reused, g_fresh);
  EXPECT_EQ(reused.evaluations(), 3);
  // A new pair forgets the last solve.
  reused.set_pair(q[5], q[1]);
  fresh.set_pair(q[5], q[1]);
  EXPECT_EQ(reused.time(u), fresh.time(u));
}

TEST(TransferReuse, ConstraintJacobianAfterTheValuesAtTheSameSlopesIsTheFreshOne) {
  const RobotModel m = make_elbow3();
  const std::vector<Vec3> q = paper8_configurations();
  const PathGeometry geometry(m, {paper8_work_plane()});
  SampledConstraints reused(m, geometry, kSamples), fresh(m, geometry, kSamples);
  reused.set_endpoints(q[2], q[6]);
  fresh.set_endpoints(q[2], q[6]);
  const Slopes u = slopes({0.2, -0.4, 0.3, -0.1, 0.3, 0.2}), v = slopes({-0.3, 0.2, 0.1, 0.2, -0.1, 0.4});
  std::vector<double> g1(reused.count()), g2(reused.count());
  std::vector<double> j1(reused.jacobian_nonzeros()), j2(reused.jacobian_nonzeros());
  reused.evaluate(v, g1.data());
  reused.evaluate(u, g1.data());
  reused.jacobian(u, j1.data());
  fresh.jacobian(u, j2.data());
  fresh.evaluate(u, g2.data());
  EXPECT_EQ(g1, g2);
  EXPECT_EQ(j1, j2);
  // New end points: the kinematics of the same slopes are recomputed.
  reused.set_endpoints(q[3], q[6]);
  reused.evaluate(u, g1.data());
  SampledConstraints other(m, geometry, kSamples);
  other.set_endpoints(q[3], q[6]);
  other.evaluate(u, g2.data());
  EXPECT_EQ(g1, g2);
}

TEST(TransferReuse, SlsqpWithoutItsUnreadGradientsTakesTheSameIterates) {
  // The tilted plane with its clearance (constraint rows active on many pairs) and elbow3 without
  // obstacles; from the straight line and a bent start, on the optimiser's and the full grid.
  const Tilted20Task task = tilted20_task();
  const PathGeometry planes(task.model, task.obstacles), free_space(task.model, {});
  NloptPathOptimizer lazy, every(NloptPathOptimizer::Gradients::every);
  int runs = 0, gradients_lazy = 0, gradients_every = 0;
  for (const PathGeometry* geometry : {&planes, &free_space})
    for (int grid : {25, 50}) {
      SlopeEvaluator f_lazy(task.model, *geometry, grid, 500), f_every(task.model, *geometry, grid, 500);
      for (int a = 0; a < 20; a += 3) {
        const int b = (a * 7 + 5) % 20;
        if (a == b) continue;
        const JointVec& qa = task.configurations[a];
        const JointVec& qb = task.configurations[b];
        OptimizerLimits limits;
        limits.half_width = StartSlopes::box_half_widths(qa, qb);
        limits.tolerance = 1e-6;
        const Slopes straight = HermitePath::straight_slopes(qa, qb);
        Slopes bend = Slopes::Zero(straight.size());
        bend[1] = 0.4 * limits.half_width[1];
        bend[5] = -0.3 * limits.half_width[5];
        const Slopes bent = straight + bend;
        for (const Slopes& start : {straight, bent}) {
          f_lazy.set_pair(qa, qb);
          f_every.set_pair(qa, qb);
          const OptimizerRun x = lazy.run(f_lazy, start, limits);
          const OptimizerRun y = every.run(f_every, start, limits);
          ASSERT_EQ(x.found, y.found) << a << "-" << b;
          EXPECT_TRUE(same_bits(x.slopes, y.slopes)) << a << "-" << b;
          EXPECT_EQ(x.value, y.value);
          EXPECT_EQ(x.iterations, y.iterations);
          EXPECT_EQ(x.converged, y.converged);
          EXPECT_EQ(f_lazy.evaluations(), f_every.evaluations());
          gradients_lazy += f_lazy.gradients();
          gradients_every += f_every.gradients();
          ++runs;
        }
      }
    }
  EXPECT_GE(runs, 48);
  // About a third of SLSQP's gradient requests are at rejected first points of a line search.
  EXPECT_LT(gradients_lazy, 0.85 * gradients_every) << gradients_lazy << " of " << gradients_every;
}
