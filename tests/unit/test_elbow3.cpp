// Sanity checks of the hand-written elbow3 preset against docs/robots.md's closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/presets.hpp"

using namespace robotour;

TEST(Elbow3, ShoulderGravityAtZero) {
  const RobotModel m = make_elbow3();
  const Vec3 g = gravity_torques(m, Vec3::Zero());
  EXPECT_NEAR(g[1], 8 * 9.81 * 0.4 + 4 * 9.81 * 1.2 + 2 * 9.81 * 1.6, 1e-9);
  EXPECT_NEAR(g[1], 109.87, 5e-3);
  EXPECT_NEAR(g[0], 0.0, 1e-12);
}

TEST(Elbow3, TipMatchesClosedForm) {
  const RobotModel m = make_elbow3();
  for (int k = 0; k < 50; ++k) {
    const Vec3 q = Vec3::Random() * 2.0;
    const double r = 0.8 * std::cos(q[1]) + 0.8 * std::cos(q[1] + q[2]);
    const Vec3 expect(r * std::cos(q[0]), r * std::sin(q[0]), 0.5 + 0.8 * std::sin(q[1]) + 0.8 * std::sin(q[1] + q[2]));
    EXPECT_LT((tip_position(m, q) - expect).norm(), 1e-12);
  }
}

TEST(Elbow3, PathDynamicsReassemblesRnea) {
  const RobotModel m = make_elbow3();
  for (int k = 0; k < 20; ++k) {
    const Vec3 q = Vec3::Random(), dq = Vec3::Random(), ddq = Vec3::Random();
    const double sd = 0.7, sdd = -0.3;
    const PathDynamicsPoint p = path_dynamics(m, q, dq, ddq);
    const Vec3 tau = inverse_dynamics<double>(m, q, dq * sd, ddq * sd * sd + dq * sdd);
    EXPECT_LT((p.m * sdd + p.c * sd * sd + p.v * sd + p.g - tau).norm(), 1e-10);
  }
}
