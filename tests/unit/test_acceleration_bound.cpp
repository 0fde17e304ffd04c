// The certified joint-acceleration bound (solvers/robot/acceleration_bound.hpp): never passed by
// the accelerations of random admissible states. Its map over boxes of angles is
// test_acceleration_map.cpp's, the rest-to-rest times test_rest_to_rest_time.cpp's and the
// transfer bound they give test_transfer_bound.cpp's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <sstream>

#include "solvers/robot/acceleration_bound.hpp"
#include "solvers/robot/forward_dynamics.hpp"
#include "tests/support/bound_arms.hpp"

namespace robotour {
namespace {

using test_support::Arm;
using test_support::arms;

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

}  // namespace
}  // namespace robotour
