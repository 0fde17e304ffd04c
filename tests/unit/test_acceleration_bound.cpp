// The certified joint-acceleration bound (solvers/robot/acceleration_bound.hpp) and the
// torque-aware lower estimate of a transfer's time it gives (docs/lower_bounds.md, "A
// torque-aware transfer bound"): never passed by the accelerations of random admissible states,
// never above a verified transfer's time nor above the collocation reference's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/shipped_arms.hpp"
#include "solvers/robot/acceleration_bound.hpp"
#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/forward_dynamics.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/transfer/collocation/collocation_solver.hpp"
#include "solvers/transfer/transfer_solver.hpp"

namespace robotour {
namespace {

JointVec random_in_limits(const RobotModel& m, std::mt19937_64& rng) {
  JointVec q(m.dof());
  for (int j = 0; j < m.dof(); ++j) q[j] = std::uniform_real_distribution<double>(m.lower[j], m.upper[j])(rng);
  return q;
}

struct Arm {
  std::string name;
  RobotModel model;
};

std::vector<Arm> arms() {
  return {{"elbow3", make_elbow3()}, {"puma560", make_puma560()}, {"puma560_6dof", make_puma560_6dof()},
          {"ur5", shipped::load_ur5()}};
}

// Random states (any angles, |q̇| ≤ v, τ at random corners and inside the torque box): the
// accelerations forward dynamics gives stay within the bound. Prints the largest ratio met, the
// bound's slack.
TEST(AccelerationBound, NoAdmissibleStatePassesIt) {
  constexpr int kStates = 4000;
  for (const Arm& arm : arms()) {
    const RobotModel& m = arm.model;
    const AccelerationBound bound = certified_acceleration_bound(m);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    JointVec worst = JointVec::Zero(m.dof());
    for (int k = 0; k < kStates; ++k) {
      JointVec q(m.dof()), qd(m.dof()), tau(m.dof());
      for (int j = 0; j < m.dof(); ++j) {
        q[j] = std::numbers::pi * unit(rng) * 2.0;
        qd[j] = m.velocity_limits[j] * unit(rng);
        tau[j] = m.torque_limits[j] * (k % 2 == 0 ? (unit(rng) < 0 ? -1.0 : 1.0) : unit(rng));
      }
      const JointVec qdd = forward_dynamics(m, q, qd, tau);
      worst = worst.cwiseMax(qdd.cwiseAbs());
      for (int j = 0; j < m.dof(); ++j) EXPECT_LE(std::abs(qdd[j]), bound.limit[j]) << arm.name << " joint " << j;
    }
    std::ostringstream line;
    line << arm.name << ": " << bound.boxes << " boxes, " << bound.unresolved << " unresolved, limits";
    for (int j = 0; j < m.dof(); ++j) line << " " << bound.limit[j];
    line << " rad/s², largest sampled / limit";
    for (int j = 0; j < m.dof(); ++j) line << " " << worst[j] / bound.limit[j];
    std::printf("%s\n", line.str().c_str());
  }
}

// Random boxes of angles (any centre, half-widths up to 1 rad) and random admissible states in
// them: the accelerations stay within the map's bound over the box.
TEST(AccelerationMap, NoAdmissibleStateInABoxPassesItsBound) {
  constexpr int kBoxes = 300, kStatesPerBox = 20;
  for (const Arm& arm : arms()) {
    const RobotModel& m = arm.model;
    const AccelerationMap map(m);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> unit(-1.0, 1.0), share(0.0, 1.0);
    double slack = 0.0;  // the largest sampled / bound over the finite bounds
    for (int b = 0; b < kBoxes; ++b) {
      JointVec lo(m.dof()), hi(m.dof());
      for (int j = 0; j < m.dof(); ++j) {
        const double c = 4.0 * unit(rng), half = share(rng);
        lo[j] = c - half;
        hi[j] = c + half;
      }
      const AccelerationRange range = map.over(lo, hi);
      const JointVec bound = range.upper.cwiseMax(-range.lower);
      for (int k = 0; k < kStatesPerBox; ++k) {
        JointVec q(m.dof()), qd(m.dof()), tau(m.dof());
        for (int j = 0; j < m.dof(); ++j) {
          q[j] = lo[j] + (hi[j] - lo[j]) * share(rng);
          qd[j] = m.velocity_limits[j] * unit(rng);
          tau[j] = m.torque_limits[j] * (unit(rng) < 0 ? -1.0 : 1.0);
        }
        const JointVec qdd = forward_dynamics(m, q, qd, tau);
        for (int j = 0; j < m.dof(); ++j) {
          EXPECT_LE(qdd[j], range.upper[j]) << arm.name << " joint " << j;
          EXPECT_GE(qdd[j], range.lower[j]) << arm.name << " joint " << j;
          if (std::isfinite(bound[j])) slack = std::max(slack, std::abs(qdd[j]) / bound[j]);
        }
      }
    }
    std::printf("%s: %d unresolved cells, largest sampled / bound %.3f\n", arm.name.c_str(), map.unresolved_cells(),
                slack);
  }
}

// The closed forms of rest_to_rest_time: bang-bang up to d = v²/A, continuous there, and the
// velocity-limit time without an acceleration bound.
TEST(RestToRestTime, ClosedForms) {
  EXPECT_DOUBLE_EQ(rest_to_rest_time(0.5, 2.0, 8.0), 2.0 * std::sqrt(0.5 / 8.0));
  EXPECT_DOUBLE_EQ(rest_to_rest_time(3.0, 2.0, 8.0), 3.0 / 2.0 + 2.0 / 8.0);
  EXPECT_NEAR(rest_to_rest_time(0.5, 2.0, 8.0 * (1 + 1e-12)), rest_to_rest_time(0.5 * (1 + 1e-9), 2.0, 8.0), 1e-8);
  EXPECT_DOUBLE_EQ(rest_to_rest_time(3.0, 2.0, std::numeric_limits<double>::infinity()), 1.5);
  // Towards the goal at most 2, against it 8 rad/s²: V = 1.6 at t = 0.8, braking 0.2 s, 0.8 rad.
  EXPECT_NEAR(rest_to_rest_time(0.8, 5.0, 2.0, 8.0), 1.0, 1e-15);
  EXPECT_NEAR(rest_to_rest_time(0.8, 5.0, 8.0, 2.0), 1.0, 1e-15);
  // The same with a speed limit of 1: ramps 0.5 s and 0.125 s (0.3125 rad), the rest at 1 rad/s.
  EXPECT_NEAR(rest_to_rest_time(1.0, 1.0, 2.0, 8.0), 0.625 + 0.6875, 1e-15);
  for (double d : {0.01, 0.3, 3.0})
    EXPECT_DOUBLE_EQ(rest_to_rest_time(d, 2.0, 8.0, 8.0), rest_to_rest_time(d, 2.0, 8.0)) << d;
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
