// The PUMA 560 presets against published values: Robotics Toolbox gravity loads and the wrist
// centre in closed form, for the locked-wrist three-joint model and the six-joint arm.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/presets.hpp"
#include "tests/support/random_states.hpp"

using namespace robotour;
using robotour::test_support::uniform3;
using robotour::test_support::uniform_joints;

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

// Robotics Toolbox `gravload` with all six links (docs/robots.md); q4..q6 enter through the locked wrist.
TEST(Puma560, PublishedGravityAtZero) {
  const Vec3 g = gravity_torques(make_puma560(Vec3::Zero()), Vec3::Zero());
  EXPECT_NEAR(g[0], 0.0, 1e-3);
  EXPECT_NEAR(g[1], 37.4837, 1e-3);
  EXPECT_NEAR(g[2], 0.2489, 1e-3);
}

TEST(Puma560, PublishedGravityAtNominal) {
  const Vec3 g = gravity_torques(make_puma560(Vec3(0.0, kPi / 4, 0.0)), Vec3(0.0, kPi / 4, kPi));
  EXPECT_NEAR(g[0], 0.0, 1e-3);
  EXPECT_NEAR(g[1], 31.6399, 1e-3);
  EXPECT_NEAR(g[2], 6.0351, 1e-3);
}

// The six-joint PUMA 560 against the same published gravload values, all six joints (qz and qn).
TEST(Puma560SixJoints, PublishedGravityAtZeroAndNominal) {
  const RobotModel m = make_puma560_6dof();
  ASSERT_EQ(m.dof(), 6);
  const JointVec qz = JointVec::Zero(6), qn = joint_values({0.0, kPi / 4, kPi, 0.0, kPi / 4, 0.0});
  const JointVec at_zero = joint_values({0.0, 37.4837, 0.2489, 0.0, 0.0, 0.0});
  const JointVec at_nominal = joint_values({0.0, 31.6399, 6.0351, 0.0, 0.0283, 0.0});
  const JointVec gz = gravity_torques(m, qz), gn = gravity_torques(m, qn);
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(gz[j], at_zero[j], 1e-4) << "qz joint " << j + 1;  // published to 4 decimals
    EXPECT_NEAR(gn[j], at_nominal[j], 1e-4) << "qn joint " << j + 1;
  }
  // The locked-wrist model is the same arm: its three torques equal the moving arm's.
  const JointVec locked = gravity_torques(make_puma560(Vec3(0.0, kPi / 4, 0.0)), Vec3(0.0, kPi / 4, kPi));
  EXPECT_LT((locked - gn.head(3)).norm(), 1e-12);
}

TEST(Puma560SixJoints, TipIsTheWristCentreOfTheLockedModel) {
  std::mt19937 rng(17);
  for (int k = 0; k < 20; ++k) {
    const JointVec q = uniform_joints(rng, 6, -3.0, 3.0);
    const Vec3 wrist(q[3], q[4], q[5]);
    EXPECT_LT((tip_position(make_puma560_6dof(), q) - tip_position(make_puma560(wrist), q.head(3))).norm(), 1e-12);
  }
}

TEST(Puma560, TipIsTheWristCentre) {
  // Standard-DH wrist centre in closed form; at q = 0 Corke's fkine gives (0.4521, −0.15005, 0.4318).
  EXPECT_LT((tip_position(make_puma560(), Vec3::Zero()) - Vec3(0.4521, -0.15005, 0.4318)).norm(), 1e-12);
  std::mt19937 rng(7);
  const double a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318;
  for (int k = 0; k < 50; ++k) {
    const Vec3 q = uniform3(rng, -3.0, 3.0);
    const Vec3 tip = tip_position(make_puma560(uniform3(rng, -3.0, 3.0)), q);
    const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
    const double r = a2 * std::cos(q[1]) + a3 * std::cos(q[1] + q[2]) - d4 * std::sin(q[1] + q[2]);
    const double z = a2 * std::sin(q[1]) + a3 * std::sin(q[1] + q[2]) + d4 * std::cos(q[1] + q[2]);
    const Vec3 expect(c1 * r + s1 * d3, s1 * r - c1 * d3, z);
    EXPECT_LT((tip - expect).norm(), 1e-12) << "q = " << q.transpose();
  }
}
