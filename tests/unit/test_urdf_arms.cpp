// The industrial arms of jobs/robots/ (ABB IRB 120, UR5): they load with six moving joints, their
// kinematics reproduce the published dimensions at reference poses (written out here from the
// data sheets' figures, not from the URDF), and the pose-IK solver picks the closed form exactly
// for the spherical wrist.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/pose_ik.hpp"
#include "tests/support/shipped_arms.hpp"

using namespace robotour;
using robotour::shipped::load_irb120;
using robotour::shipped::load_ur5;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kExact = 1e-12;  // m / rad: the URDF numbers are the data sheet's, exactly

JointVec six(double a, double b, double c, double d, double e, double f) { return joint_values({a, b, c, d, e, f}); }

void expect_pose(const RobotModel& m, const JointVec& q, const Vec3& tip, const Vec3& approach) {
  const PoseTarget pose = tool_pose(m, q);
  EXPECT_LE((pose.tip - tip).norm(), kExact) << m.name << " tip " << pose.tip.transpose();
  EXPECT_LE((pose.flange_rotation.col(2) - approach).norm(), kExact) << m.name << " approach "
                                                                      << pose.flange_rotation.col(2).transpose();
}
}  // namespace

// IRB 120 product specification: axis 2 290 mm above the base, upper arm 270 mm, forearm offset
// 70 mm, axis 3 to the wrist centre 302 mm, wrist centre to the flange 72 mm.
TEST(UrdfArms, Irb120MatchesTheDataSheetDimensions) {
  const RobotModel m = load_irb120();
  ASSERT_EQ(m.dof(), 6);
  // The calibration position: upper arm vertical, forearm horizontal, the flange facing +x.
  expect_pose(m, JointVec::Zero(6), Vec3(0.302 + 0.072, 0.0, 0.290 + 0.270 + 0.070), Vec3::UnitX());
  // Forearm raised by axis 3 at −90°: it points up, its 70 mm offset now behind axis 3.
  expect_pose(m, six(0, 0, -kPi / 2, 0, 0, 0), Vec3(-0.070, 0.0, 0.290 + 0.270 + 0.302 + 0.072), Vec3::UnitZ());
  // Axis 1 at 90° and axis 5 at 90°: the arm faces +y and the flange points down.
  expect_pose(m, six(kPi / 2, 0, 0, 0, kPi / 2, 0), Vec3(0.0, 0.302, 0.630 - 0.072), -Vec3::UnitZ());
  // The published 580 mm reach: the wrist centre's largest distance from axis 2 (upper arm and
  // axis 3 → wrist centre in line).
  RobotData d;
  forward_kinematics(m, d, JointVec::Zero(6));
  const double reach = (d.world_origin[2] - d.world_origin[1]).norm() + (d.world_origin[4] - d.world_origin[2]).norm();
  EXPECT_NEAR(reach, 0.580, 0.5e-3);
  // Working ranges and speeds of the data sheet.
  const double lower[6] = {-165, -110, -110, -160, -120, -400}, upper[6] = {165, 110, 70, 160, 120, 400};
  const double speed[6] = {250, 250, 250, 320, 320, 420};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(m.lower[i], lower[i] * kDeg, kExact) << i;
    EXPECT_NEAR(m.upper[i], upper[i] * kDeg, kExact) << i;
    EXPECT_NEAR(m.velocity_limits[i], speed[i] * kDeg, kExact) << i;
  }
  EXPECT_TRUE(has_closed_form_pose_ik(m));
}

// UR5 (UR's standard-DH table): at q = 0 the flange is at (a2 + a3, −(d4 + d6), d1 − d5) with its
// z axis along −y.
TEST(UrdfArms, Ur5MatchesThePublishedDhTable) {
  const RobotModel m = load_ur5();
  ASSERT_EQ(m.dof(), 6);
  const double d1 = 0.089159, a2 = -0.425, a3 = -0.39225, d4 = 0.10915, d5 = 0.09465, d6 = 0.0823;
  expect_pose(m, JointVec::Zero(6), Vec3(a2 + a3, -(d4 + d6), d1 - d5), -Vec3::UnitY());
  // Shoulder lift −90°: the arm stands up, the wrist then points the flange along −y again.
  expect_pose(m, six(0, -kPi / 2, 0, 0, 0, 0), Vec3(-d5, -(d4 + d6), d1 - a2 - a3), -Vec3::UnitY());
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(m.lower[i], -2 * kPi, kExact);
    EXPECT_NEAR(m.upper[i], 2 * kPi, kExact);
    EXPECT_NEAR(m.velocity_limits[i], kPi, kExact);
  }
  EXPECT_FALSE(has_closed_form_pose_ik(m)) << "the UR5's wrist axes do not meet in one point";
}

// The IRB 120's estimated torque bounds hold the rated 3 kg payload against gravity anywhere in
// the working range with margin (the URDF comment: at least 2.1× the largest static load, which
// is 42.5, 17.6, 2.2 and 2.2 N·m on axes 2, 3, 4, 5 over these samples with ROS-Industrial's
// link inertials).
TEST(UrdfArms, Irb120EstimatedTorquesHoldTheRatedPayload) {
  RobotModel m = load_irb120();
  m.add_payload(3.0);
  std::mt19937 rng(7);
  JointVec worst = JointVec::Zero(6);
  for (int n = 0; n < 20000; ++n) {
    JointVec q(6);
    for (int i = 0; i < 6; ++i) q[i] = std::uniform_real_distribution<double>(m.lower[i], m.upper[i])(rng);
    worst = worst.cwiseMax(gravity_torques(m, q).cwiseAbs());
  }
  for (int i = 0; i < 6; ++i) EXPECT_GE(m.torque_limits[i], 1.5 * worst[i]) << "axis " << i + 1;
}

namespace {
// UR's standard DH link transform Rz(θ) Tz(d) Tx(a) Rx(α), written out (UR's support article).
Eigen::Matrix4d ur_dh_link(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d t;
  t << ct, -st * ca, st * sa, a * ct,
       st, ct * ca, -ct * sa, a * st,
       0, sa, ca, d,
       0, 0, 0, 1;
  return t;
}
}  // namespace

// The URScript export sends the model's joint angles to UR's controller unchanged
// (docs/exports.md): so the model's joint zero, order and signs must be UR's. UR's controller angles
// are the θ_i of its DH table (no offsets), so the DH product at q must give the model's flange pose
// at the same q, for any q.
TEST(UrdfArms, Ur5JointAnglesAreUrControllerAngles) {
  const RobotModel m = load_ur5();
  const double d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
  const double a[6] = {0, -0.425, -0.39225, 0, 0, 0};
  const double alpha[6] = {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  RobotData data;
  for (int trial = 0; trial < 200; ++trial) {
    JointVec q(6);
    for (int j = 0; j < 6; ++j) q[j] = angle(rng);
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    for (int j = 0; j < 6; ++j) t = t * ur_dh_link(q[j], d[j], a[j], alpha[j]);
    const Vec3 tip = forward_kinematics(m, data, q);
    EXPECT_LT((tip - t.block<3, 1>(0, 3)).norm(), 1e-12) << "trial " << trial;
    EXPECT_LT((data.world_rotation[5] - t.block<3, 3>(0, 0)).norm(), 1e-12) << "trial " << trial;
  }
}
