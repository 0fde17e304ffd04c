// Pose IK (tip position and flange rotation): FK(IK(pose)) = pose on random reachable poses, the
// original configuration among the solutions, the closed form against the numerical solver, the
// PUMA's eight branches, unreachable targets and the joint limits.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/pose_ik.hpp"
#include "solvers/robot/presets.hpp"
#include "tests/support/shipped_arms.hpp"

using namespace robotour;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kPoseMatch = 1e-9;    // m and rad: FK of every solution against the target
constexpr double kSameSolution = 1e-6;  // rad: the same configuration found by two routes
constexpr int kRandomPoses = 1000;

JointVec random_config(const RobotModel& m, std::mt19937& rng) {
  JointVec q(m.dof());
  for (int i = 0; i < m.dof(); ++i) q[i] = std::uniform_real_distribution<double>(m.lower[i], m.upper[i])(rng);
  return q;
}

double rotation_error(const Mat3& a, const Mat3& b) { return Eigen::AngleAxisd(a * b.transpose()).angle(); }

bool inside_limits(const RobotModel& m, const JointVec& q) {
  for (int i = 0; i < m.dof(); ++i)
    if (q[i] < m.lower[i] || q[i] > m.upper[i]) return false;
  return true;
}

bool contains(const std::vector<IkSolution>& sols, const JointVec& q) {
  for (const IkSolution& s : sols)
    if (same_configuration(s.q, q, kSameSolution)) return true;
  return false;
}

RobotModel without_limits(RobotModel m) {
  m.lower = JointVec::Constant(m.dof(), -kUnboundedLimit);
  m.upper = JointVec::Constant(m.dof(), kUnboundedLimit);
  return m;
}

// Random q within the limits -> FK -> IK: every solution reproduces the pose and lies within the
// limits, and q is among them.
void check_round_trip(const RobotModel& m, int poses, unsigned seed,
                      std::vector<IkSolution> (*solver)(const RobotModel&, const PoseTarget&)) {
  std::mt19937 rng(seed);
  for (int n = 0; n < poses; ++n) {
    const JointVec q = random_config(m, rng);
    const PoseTarget target = tool_pose(m, q);
    const std::vector<IkSolution> sols = solver(m, target);
    ASSERT_TRUE(contains(sols, q)) << m.name << " pose " << n << ": the original configuration is not among "
                                   << sols.size() << " solutions";
    for (const IkSolution& s : sols) {
      const PoseTarget got = tool_pose(m, s.q);
      ASSERT_LE((got.tip - target.tip).norm(), kPoseMatch) << m.name << " " << s.branch;
      ASSERT_LE(rotation_error(got.flange_rotation, target.flange_rotation), kPoseMatch) << m.name << " " << s.branch;
      ASSERT_TRUE(inside_limits(m, s.q)) << m.name << " " << s.branch;
    }
  }
}
}  // namespace

TEST(PoseIk, Puma560ClosedFormIsDetected) {
  EXPECT_TRUE(has_closed_form_pose_ik(make_puma560_6dof()));
}

TEST(PoseIk, Puma560RoundTripClosedForm) { check_round_trip(make_puma560_6dof(), kRandomPoses, 11, solve_pose_ik); }

TEST(PoseIk, Puma560RoundTripNumerical) {
  check_round_trip(make_puma560_6dof(), kRandomPoses / 10, 12, solve_pose_ik_numerical);
}

void check_closed_form_against_numerical(const RobotModel& m, int poses, unsigned seed) {
  std::mt19937 rng(seed);
  for (int n = 0; n < poses; ++n) {
    const PoseTarget target = tool_pose(m, random_config(m, rng));
    const std::vector<IkSolution> closed = solve_pose_ik(m, target), numerical = solve_pose_ik_numerical(m, target);
    ASSERT_EQ(closed.size(), numerical.size()) << m.name << " pose " << n;
    for (const IkSolution& s : closed) EXPECT_TRUE(contains(numerical, s.q)) << m.name << " pose " << n << " " << s.branch;
  }
}

TEST(PoseIk, Puma560ClosedFormAgreesWithNumerical) { check_closed_form_against_numerical(make_puma560_6dof(), kRandomPoses / 10, 14); }

TEST(PoseIk, Irb120RoundTripClosedForm) { check_round_trip(shipped::load_irb120(), kRandomPoses, 21, solve_pose_ik); }

TEST(PoseIk, Irb120ClosedFormAgreesWithNumerical) { check_closed_form_against_numerical(shipped::load_irb120(), kRandomPoses / 10, 22); }

// The UR5's wrist is not spherical: solve_pose_ik is the numerical solver.
TEST(PoseIk, Ur5RoundTripNumerical) { check_round_trip(shipped::load_ur5(), kRandomPoses, 31, solve_pose_ik); }

// Without joint limits a generic PUMA pose has eight solutions (4 arm branches × 2 wrist
// branches), named in the documented order.
TEST(PoseIk, Puma560HasEightBranchesAwayFromSingularities) {
  const RobotModel m = without_limits(make_puma560_6dof());
  const std::vector<std::string> expected = {"front_up_noflip", "front_up_flip",  "front_down_noflip",
                                             "front_down_flip", "back_up_noflip", "back_up_flip",
                                             "back_down_noflip", "back_down_flip"};
  EXPECT_EQ(pose_branch_names(), expected);
  std::mt19937 rng(13);
  int checked = 0;
  for (int n = 0; n < kRandomPoses; ++n) {
    const JointVec q = random_config(make_puma560_6dof(), rng);
    if (std::abs(std::sin(q[4])) < 1e-3) continue;  // the wrist singularity (q5 = 0)
    const std::vector<IkSolution> sols = solve_pose_ik(m, tool_pose(m, q));
    ASSERT_EQ(sols.size(), 8u) << "pose " << n;
    for (std::size_t k = 0; k < sols.size(); ++k) EXPECT_EQ(sols[k].branch, expected[k]);
    for (std::size_t k = 0; k < sols.size(); k += 2) EXPECT_GE(sols[k].q[4], 0.0) << "noflip has q5 >= 0";
    ++checked;
  }
  EXPECT_GT(checked, kRandomPoses * 9 / 10);
}

// The wrist singularity (q5 = 0): only q4 + q6 matters; the closed form picks q4 = 0.
TEST(PoseIk, Puma560WristSingularityPicksZeroRoll) {
  const RobotModel m = make_puma560_6dof();
  const JointVec q = joint_values({0.3, 0.8, -1.9, 0.5, 0.0, 0.4});
  const PoseTarget target = tool_pose(m, q);
  const std::vector<IkSolution> sols = solve_pose_ik(m, target);
  ASSERT_FALSE(sols.empty());
  bool found = false;
  for (const IkSolution& s : sols) {
    const PoseTarget got = tool_pose(m, s.q);
    EXPECT_LE((got.tip - target.tip).norm(), kPoseMatch);
    EXPECT_LE(rotation_error(got.flange_rotation, target.flange_rotation), kPoseMatch);
    if (same_configuration(s.q, joint_values({0.3, 0.8, -1.9, 0.0, 0.0, 0.9}), kSameSolution)) found = true;
  }
  EXPECT_TRUE(found) << "the straight wrist is listed with q4 = 0, q6 = q4 + q6";
}

// Close to the wrist singularity q4 is ill-conditioned (precision ~1e-16 / sin q5) and the polish
// has to hold the pose; the original stays among the solutions down to sin q5 = 1e-8. Near the
// stretched elbow likewise.
TEST(PoseIk, Puma560NearSingularPosesRoundTrip) {
  const RobotModel m = make_puma560_6dof();
  for (const double q5 : {1e-4, 1e-6, 1e-8, -1e-8, 1e-12}) {
    const JointVec q = joint_values({0.3, 0.8, -1.9, 0.5, q5, 0.4});
    const PoseTarget target = tool_pose(m, q);
    const std::vector<IkSolution> sols = solve_pose_ik(m, target);
    if (std::abs(q5) >= 1e-8) {
      EXPECT_TRUE(contains(sols, q)) << "q5 = " << q5;
    }
    ASSERT_FALSE(sols.empty());
    for (const IkSolution& s : sols) {
      const PoseTarget got = tool_pose(m, s.q);
      EXPECT_LE((got.tip - target.tip).norm(), kPoseMatch) << "q5 = " << q5 << " " << s.branch;
      EXPECT_LE(rotation_error(got.flange_rotation, target.flange_rotation), kPoseMatch) << "q5 = " << q5;
    }
  }
  // The elbow angle at which the forearm (a3, d4) lines up with the upper arm: q3 = −π/2 + atan(a3/d4).
  const double stretched = -kPi / 2 + std::atan2(0.0203, 0.4318);
  for (const double off : {1e-3, 1e-6}) {
    const JointVec q = joint_values({0.3, 0.8, stretched + off, 0.5, 0.7, 0.4});
    const PoseTarget target = tool_pose(m, q);
    const std::vector<IkSolution> sols = solve_pose_ik(m, target);
    EXPECT_TRUE(contains(sols, q)) << "elbow " << off << " from stretched";
    for (const IkSolution& s : sols) {
      const PoseTarget got = tool_pose(m, s.q);
      EXPECT_LE((got.tip - target.tip).norm(), kPoseMatch) << off << " " << s.branch;
      EXPECT_LE(rotation_error(got.flange_rotation, target.flange_rotation), kPoseMatch) << off;
    }
  }
}

TEST(PoseIk, UnreachableTargetsAreEmptyWithAReason) {
  const RobotModel m = make_puma560_6dof();
  const PoseTarget far{Vec3(2.0, 0.0, 0.0), Mat3::Identity()};
  EXPECT_TRUE(solve_pose_ik(m, far).empty());
  EXPECT_NE(pose_ik_failure_reason(m, far).find("out of reach"), std::string::npos) << pose_ik_failure_reason(m, far);
  EXPECT_TRUE(solve_pose_ik_numerical(m, far).empty());
  // Reachable by the arm, but the wrist would need |q5| = 143° > 100° on both wrist branches;
  // the first three joints are confined around q so that no other arm branch fits.
  RobotModel confined = m;
  const JointVec q = joint_values({0.3, 0.5, -1.5, 0.2, 2.5, 0.1});
  for (int i = 0; i < 3; ++i) {
    confined.lower[i] = q[i] - 0.01;
    confined.upper[i] = q[i] + 0.01;
  }
  const PoseTarget bent = tool_pose(m, q);
  EXPECT_EQ(solve_pose_ik(without_limits(m), bent).size(), 8u);
  EXPECT_TRUE(solve_pose_ik(confined, bent).empty());
  const std::string why = pose_ik_failure_reason(confined, bent);
  EXPECT_NE(why.find("outside the joint limits"), std::string::npos) << why;
  EXPECT_NE(why.find("wrist_bend"), std::string::npos) << why;
  const JointVec inside = joint_values({0.3, 0.5, -1.5, 0.2, 1.2, 0.1});
  EXPECT_EQ(pose_ik_failure_reason(m, tool_pose(m, inside)), "");
}

// A 7-joint S-R-S arm (the KUKA LBR iiwa 14's standard-DH geometry: d1 0.36, d3 0.42, d5 0.40,
// d7 0.126 m, alternating ±90° twists). Joint 3 is held at 0, which leaves a spherical wrist.
RobotModel seven_joint_arm() {
  RobotModel m = RobotModel::with_dof(7);
  m.name = "srs7";
  const double d[7] = {0.36, 0.0, 0.42, 0.0, 0.40, 0.0, 0.126};
  const double alpha[7] = {-kPi / 2, kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, kPi / 2, 0.0};
  const double limit_deg[7] = {170, 120, 170, 120, 170, 120, 175};
  const char* names[7] = {"a1", "a2", "a3", "a4", "a5", "a6", "a7"};
  for (int i = 0; i < 7; ++i) {
    m.joints[i].name = names[i];
    if (i > 0) {
      m.joints[i].rotation = Eigen::AngleAxisd(alpha[i - 1], Vec3::UnitX()).toRotationMatrix();
      m.joints[i].origin = Vec3(0.0, 0.0, d[i - 1]);
    }
    m.lower[i] = -limit_deg[i] * kPi / 180.0;
    m.upper[i] = limit_deg[i] * kPi / 180.0;
  }
  m.tip = Vec3(0.0, 0.0, d[6]);
  return m;
}

TEST(PoseIk, SevenJointsHoldTheThirdJoint) {
  const RobotModel m = seven_joint_arm();
  EXPECT_EQ(held_joint_value(m), 0.0);
  EXPECT_TRUE(has_closed_form_pose_ik(m));
  std::mt19937 rng(41);
  for (int n = 0; n < kRandomPoses / 5; ++n) {
    JointVec q = random_config(m, rng);
    const bool held = n % 2 == 0;  // half with the held joint at its value: q must come back
    if (held) q[kHeldJoint] = 0.0;
    const PoseTarget target = tool_pose(m, q);
    const std::vector<IkSolution> sols = solve_pose_ik(m, target);
    if (held) {
      ASSERT_TRUE(contains(sols, q)) << "pose " << n;
    }
    for (const IkSolution& s : sols) {
      ASSERT_EQ(s.q.size(), 7);
      EXPECT_EQ(s.q[kHeldJoint], 0.0);
      const PoseTarget got = tool_pose(m, s.q);
      ASSERT_LE((got.tip - target.tip).norm(), kPoseMatch);
      ASSERT_LE(rotation_error(got.flange_rotation, target.flange_rotation), kPoseMatch);
      ASSERT_TRUE(inside_limits(m, s.q));
    }
    if (held && n < 40) {  // the numerical route finds the same set
      const std::vector<IkSolution> numerical = solve_pose_ik_numerical(m, target);
      ASSERT_EQ(numerical.size(), sols.size()) << "pose " << n;
      for (const IkSolution& s : sols) EXPECT_TRUE(contains(numerical, s.q));
    }
  }
}

// Holding the redundant joint elsewhere recovers configurations with that value.
TEST(PoseIk, SevenJointsHeldAtAChosenValue) {
  const RobotModel m = seven_joint_arm();
  std::mt19937 rng(42);
  for (int n = 0; n < 50; ++n) {
    const JointVec q = random_config(m, rng);
    const PoseTarget target = tool_pose(m, q);
    const std::vector<IkSolution> sols = solve_pose_ik_holding(m, target, q[kHeldJoint]);
    ASSERT_TRUE(contains(sols, q)) << "pose " << n;
    for (const IkSolution& s : sols) EXPECT_EQ(s.q[kHeldJoint], q[kHeldJoint]);
  }
  EXPECT_THROW(solve_pose_ik_holding(m, tool_pose(m, JointVec::Zero(7)), 4.0), ModelError);  // beyond ±170°
  EXPECT_THROW(solve_pose_ik_holding(make_puma560_6dof(), tool_pose(make_puma560_6dof(), JointVec::Zero(6)), 0.0),
               ModelError);
}

TEST(PoseIk, RefusesShortChainsAndNonRotations) {
  EXPECT_THROW(solve_pose_ik(make_puma560(), PoseTarget{Vec3(0.5, 0, 0), Mat3::Identity()}), ModelError);
  EXPECT_THROW(solve_pose_ik(make_puma560_6dof(), PoseTarget{Vec3(0.5, 0, 0), 2.0 * Mat3::Identity()}),
               std::invalid_argument);
}

TEST(PoseIk, DeterministicAcrossCalls) {
  const RobotModel m = make_puma560_6dof();
  const PoseTarget target = tool_pose(m, joint_values({0.2, 0.7, -2.0, 0.4, 0.9, -0.3}));
  const auto a = solve_pose_ik_numerical(m, target), b = solve_pose_ik_numerical(m, target);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].branch, b[k].branch);
    EXPECT_EQ(a[k].q, b[k].q);
  }
}
