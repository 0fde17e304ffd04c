// The torque-aware lower estimate of a transfer's time (docs/lower_bounds.md, "A torque-aware
// transfer bound"): never above a verified transfer's time nor above the collocation reference's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "solvers/robot/acceleration_bound.hpp"
#include "solvers/transfer/collocation/collocation_solver.hpp"
#include "solvers/transfer/transfer_solver.hpp"
#include "tests/support/bound_arms.hpp"

namespace robotour {
namespace {

using test_support::Arm;

JointVec random_in_limits(const RobotModel& m, std::mt19937_64& rng) {
  JointVec q(m.dof());
  for (int j = 0; j < m.dof(); ++j) q[j] = std::uniform_real_distribution<double>(m.lower[j], m.upper[j])(rng);
  return q;
}

// The engine's estimate of a pair it has not solved (engine/pipeline/sparse_sequencing.cpp).
double estimate(const AccelerationMap& map, const RobotModel& m, const JointVec& qa, const JointVec& qb) {
  constexpr double kMargin = 1e-6;
  return rest_to_rest_transfer_bound(map, qa, qb, m.velocity_limits * (1.0 + kMargin)) / (1.0 + kMargin);
}

// Random pairs, short (where the torque limits dominate) and long: the estimate is never above
// the verified time, and the collocation reference (a free path, faster than the Hermite paths)
// on the shorter elbow3 pairs. Prints how close it comes.
TEST(TransferBound, NeverAboveVerifiedTimesNorTheCollocationReference) {
  struct Case {
    Arm arm;
    int pairs;
    int collocated;
  };
  for (const Case& c : {Case{{"elbow3", make_elbow3()}, 24, 4}, Case{{"puma560", make_puma560()}, 16, 0},
                        Case{{"ur5", shipped::load_ur5()}, 4, 0}}) {
    const RobotModel& m = c.arm.model;
    const AccelerationMap map(m);
    TransferSolver solver(m, {}, TransferSettings{});
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    double worst = 0.0, sum = 0.0, worst_velocity = 0.0;
    int counted = 0;
    for (int k = 0; k < c.pairs; ++k) {
      const JointVec qa = random_in_limits(m, rng);
      JointVec qb = random_in_limits(m, rng);
      if (k % 2 == 0) {  // a short move: up to 0.3 rad per joint
        for (int j = 0; j < m.dof(); ++j)
          qb[j] = std::clamp(qa[j] + 0.3 * unit(rng), m.lower[j], m.upper[j]);
      }
      const TransferResult r = solver.solve(qa, qb);
      if (!is_feasible(r.status)) continue;
      const double e = estimate(map, m, qa, qb);
      EXPECT_LE(e, r.time) << c.arm.name << " pair " << k;
      double velocity = 0.0;
      for (int j = 0; j < m.dof(); ++j) velocity = std::max(velocity, std::abs(qb[j] - qa[j]) / m.velocity_limits[j]);
      EXPECT_GE(e, velocity * (1.0 - 1e-5)) << c.arm.name << " pair " << k;
      worst = std::max(worst, e / r.time);
      worst_velocity = std::max(worst_velocity, velocity / r.time);
      sum += e / r.time;
      ++counted;
      if (k < 2 * c.collocated && k % 2 == 0) {
        const HermitePath path(qa, qb, r.slopes);
        const CollocationSettings settings;
        const PathGeometry geometry(m, {});
        const CollocationResult col = solve_collocation(
            m, geometry, warm_start_from_profile(m, path, solver.verify(qa, qb, r.slopes), settings.intervals), settings);
        if (col.converged) {
          EXPECT_LE(e, col.time) << c.arm.name << " pair " << k << " (collocation)";
        }
        std::printf("%s pair %d: estimate %.4f s, collocation %.4f s (%s), verified %.4f s\n", c.arm.name.c_str(), k, e,
                    col.time, col.converged ? "converged" : "not converged", r.time);
      }
    }
    ASSERT_GT(counted, 0);
    std::printf("%s: %d pairs, estimate / verified time: mean %.3f, largest %.3f (velocity-limit time: largest %.3f)\n",
                c.arm.name.c_str(), counted, sum / counted, worst, worst_velocity);
  }
}

}  // namespace
}  // namespace robotour
