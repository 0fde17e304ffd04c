// URDF loading: the shipped jobs/robots/*.urdf equal the presets (kinematics, dynamics, limits),
// locked and side-branch bodies are lumped, a chain outside the elbow family gets numerical IK,
// and every kind of bad URDF gives an InputError naming the file and the problem.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "io/input_error.hpp"
#include "io/urdf_loader.hpp"
#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/ik.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/presets.hpp"

using namespace robotour;

// The joint count of the 3-joint arms (elbow3, puma560) used here.
constexpr int kArmDof = 3;

namespace {
constexpr double kPi = std::numbers::pi;
const std::string kRobots = std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/robots/";

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "robotour_test_urdf_" + name + ".urdf";
  std::ofstream(path) << text;
  return path;
}

void replace_once(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << "test URDF has no '" << from << "'";
  text.replace(at, from.size(), to);
}

// The kinematics and dynamics of a and b agree; `limits`: their bounds and joint names too.
void expect_same_robot(const RobotModel& a, const RobotModel& b, bool limits = true) {
  ASSERT_EQ(a.dof(), b.dof());
  const int dof = a.dof();
  if (limits) {
    EXPECT_LT((a.lower - b.lower).norm(), 1e-12);
    EXPECT_LT((a.upper - b.upper).norm(), 1e-12);
    EXPECT_EQ(a.torque_limits, b.torque_limits);
    EXPECT_EQ(a.velocity_limits, b.velocity_limits);
  }
  for (int i = 0; i < dof; ++i) EXPECT_EQ(a.joints[i].name, b.joints[i].name);
  EXPECT_EQ(has_closed_form_ik(a), has_closed_form_ik(b));
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> angle(-kPi, kPi), rate(-3, 3), accel(-20, 20);
  for (int k = 0; k < 200; ++k) {
    JointVec q(dof), qd(dof), qdd(dof);
    for (int i = 0; i < dof; ++i) {
      q[i] = angle(rng);
      qd[i] = rate(rng);
      qdd[i] = accel(rng);
    }
    EXPECT_LT((tip_position(a, q) - tip_position(b, q)).norm(), 1e-12);
    const JointVec ta = rnea<double>(a, q, qd, qdd), tb = rnea<double>(b, q, qd, qdd);
    EXPECT_LT((ta - tb).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + tb.cwiseAbs().maxCoeff())) << "q = " << q.transpose();
  }
}

// A small elbow arm written out in full, for the error cases to break one piece at a time.
const std::string kArm = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="2"/>
  </joint>
  <link name="l1">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="2"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial>
  </link>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-1.5" upper="2.5" effort="100" velocity="2"/>
  </joint>
  <link name="l2">
    <inertial><origin xyz="0.3 0 0" rpy="0 0 0"/><mass value="5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.15" iyz="0" izz="0.15"/></inertial>
  </link>
  <joint name="j3" type="revolute">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0.6 0 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.8" upper="2.8" effort="40" velocity="3"/>
  </joint>
  <link name="l3">
    <inertial><origin xyz="0.25 0 0" rpy="0 0 0"/><mass value="3"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.06"/></inertial>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="l3"/><child link="flange"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.1" effort="10" velocity="0.5"/>
  </joint>
  <link name="flange"/>
  <joint name="camera_mount" type="fixed">
    <parent link="l2"/><child link="camera"/>
    <origin xyz="0.3 0 0.1" rpy="0 0 0"/>
  </joint>
  <link name="camera">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
</robot>
)";

UrdfChainSpec arm_spec(const std::string& path) {
  UrdfChainSpec s;
  s.file = path;
  s.base_link = "base";
  s.tip_link = "flange";
  return s;
}
}  // namespace

TEST(Urdf, Elbow3FileEqualsPreset) {
  UrdfChainSpec spec;
  spec.file = kRobots + "elbow3.urdf";
  const RobotModel m = load_urdf_model(spec);  // default base (root) and tip (the only leaf)
  EXPECT_EQ(m.name, "elbow3");
  expect_same_robot(m, make_elbow3());
}

TEST(Urdf, Puma560FileEqualsPreset) {
  UrdfChainSpec spec;
  spec.file = kRobots + "puma560.urdf";
  spec.base_link = "base_link";
  spec.tip_link = "link6";
  spec.joints = {"waist", "shoulder", "elbow"};
  expect_same_robot(load_urdf_model(spec), make_puma560());
  spec.locked = {{"wrist_roll", 0.5}, {"wrist_bend", kPi / 4}, {"wrist_swivel", -1.0}};
  const RobotModel locked = load_urdf_model(spec);
  expect_same_robot(locked, make_puma560(Vec3(0.5, kPi / 4, -1.0)));
  // And still the published gravity load (docs/robots.md, q5 = π/4).
  const Vec3 g = gravity_torques(load_urdf_model([&] {
    UrdfChainSpec s = spec;
    s.locked = {{"wrist_bend", kPi / 4}};
    return s;
  }()), Vec3(0, kPi / 4, kPi));
  EXPECT_NEAR(g[1], 31.6399, 1e-3);
  EXPECT_NEAR(g[2], 6.0351, 1e-3);
}

// The same URDF with all six joints named moves the wrist: the six-joint preset.
TEST(Urdf, Puma560WithSixMovingJointsIsTheSixJointPreset) {
  UrdfChainSpec spec;
  spec.file = kRobots + "puma560.urdf";
  spec.base_link = "base_link";
  spec.tip_link = "link6";
  spec.joints = {"waist", "shoulder", "elbow", "wrist_roll", "wrist_bend", "wrist_swivel"};
  const RobotModel m = load_urdf_model(spec);
  EXPECT_EQ(m.dof(), 6);
  expect_same_robot(m, make_puma560_6dof());
  spec.joints.push_back("waist");
  EXPECT_THROW(load_urdf_model(spec), InputError);  // listed twice / out of order
}

TEST(Urdf, LockedJointsAndSideBranchesAreCarried) {
  const std::string path = write_temp("arm", kArm);
  const RobotModel m = load_urdf_model(arm_spec(path));
  EXPECT_EQ(m.joints[0].name, "j1");
  EXPECT_EQ(m.joints[2].name, "j3");
  EXPECT_DOUBLE_EQ(m.torque_limits[2], 40.0);
  EXPECT_DOUBLE_EQ(m.lower[1], -1.5);
  EXPECT_TRUE(has_closed_form_ik(m));
  // Stretched out: the tip is at 0.6 + 0.5 m, the camera's 0.5 kg rides on link 2 at 0.3 m.
  EXPECT_LT((tip_position(m, Vec3::Zero()) - Vec3(1.1, 0, 0.5)).norm(), 1e-12);
  EXPECT_NEAR(gravity_torques(m, Vec3::Zero())[1], 9.81 * (5 * 0.3 + 0.5 * 0.3 + 3 * 0.85), 1e-10);
  // Locking the prismatic joint at 0.1 m pushes the tip out.
  UrdfChainSpec spec = arm_spec(path);
  spec.locked["slide"] = 0.1;
  EXPECT_LT((tip_position(load_urdf_model(spec), Vec3::Zero()) - Vec3(1.2, 0, 0.5)).norm(), 1e-12);
}

TEST(Urdf, TiltedShoulderUsesNumericalIk) {
  std::string text = kArm;
  replace_once(text, R"(<origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 -1 0"/>)",
               R"(<origin xyz="0 0 0.1" rpy="0.4 0 0"/><axis xyz="0 -1 0"/>)");
  const RobotModel m = load_urdf_model(arm_spec(write_temp("tilted", text)));
  EXPECT_FALSE(has_closed_form_ik(m));
  std::mt19937 rng(32);
  for (int k = 0; k < 40; ++k) {
    Vec3 q;
    for (int i = 0; i < kArmDof; ++i) q[i] = std::uniform_real_distribution<double>(m.lower[i], m.upper[i])(rng);
    const Vec3 p = tip_position(m, q);
    const auto sols = solve_ik(m, p);
    ASSERT_FALSE(sols.empty()) << "q = " << q.transpose();
    bool found = false;
    for (const auto& s : sols) {
      EXPECT_LT((tip_position(m, s.q) - p).norm(), 1e-9);
      found = found || (s.q - q).norm() < 1e-6;
    }
    EXPECT_TRUE(found) << "q = " << q.transpose();
  }
}

TEST(Urdf, ContinuousWaistHasNoPositionLimits) {
  std::string text = kArm;
  replace_once(text, R"(<joint name="j1" type="revolute">)", R"(<joint name="j1" type="continuous">)");
  const RobotModel m = load_urdf_model(arm_spec(write_temp("continuous", text)));
  EXPECT_LT(m.lower[0], -1e6);
  EXPECT_GT(m.upper[0], 1e6);
  EXPECT_DOUBLE_EQ(m.torque_limits[0], 100.0);
  const auto sols = solve_ik(m, Vec3(-0.5, -0.5, 0.6));  // azimuth −135°: the waist turns either way
  ASSERT_FALSE(sols.empty());
  EXPECT_EQ(sols[0].branch, "front_up");
  EXPECT_NEAR(sols[0].q[0], -0.75 * kPi, 1e-12);
}

TEST(Urdf, ZeroMassZeroInertiaLinkIsFine) {
  std::string text = kArm;
  replace_once(text, R"(<mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>)",
               R"(<mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>)");
  EXPECT_NO_THROW(load_urdf_model(arm_spec(write_temp("massless", text))));
}

TEST(Urdf, Utf8TextLoads) {  // the UTF-8 check below refuses only what is not UTF-8
  std::string text = kArm;
  replace_once(text, "</robot>", "<!-- Gelenk für Bohrköpfe, 20 °, ≤ 1 m -->\n</robot>");
  EXPECT_NO_THROW(load_urdf_model(arm_spec(write_temp("utf8_comment", text))));
}

namespace {
struct BadCase {
  const char* label;
  std::string from, to;  // text edit applied to kArm ("" = none)
  std::function<void(UrdfChainSpec&)> tweak;
  std::string expect;  // words the message must contain
};
}  // namespace

TEST(Urdf, BadInputNamesFileAndProblem) {
  const auto none = [](UrdfChainSpec&) {};
  const std::vector<BadCase> cases = {
      {"missing_file", "", "", [](UrdfChainSpec& s) { s.file += ".absent"; }, "not found"},
      {"not_xml", "<robot name=\"arm\">", "<robot name=\"arm\"><link>", none, "not a valid URDF"},
      {"no_base", "", "", [](UrdfChainSpec& s) { s.base_link = "plinth"; }, "link 'plinth' not found"},
      {"no_tip", "", "", [](UrdfChainSpec& s) { s.tip_link = "gripper"; }, "link 'gripper' not found"},
      {"no_joint", "", "", [](UrdfChainSpec& s) { s.joints = {"j1", "j2", "j9"}; }, "joint 'j9' not found"},
      {"not_serial", "", "", [](UrdfChainSpec& s) { s.base_link = "l3"; s.tip_link = "camera"; }, "no serial chain"},
      {"joint_off_chain", "", "", [](UrdfChainSpec& s) { s.tip_link = "camera"; s.joints = {"j1", "j2", "j3"}; },
       "joint 'j3' is not on the chain"},
      {"prismatic_positioning", "", "", [](UrdfChainSpec& s) { s.joints = {"j1", "j2", "slide"}; },
       "'slide' is prismatic"},
      {"two_joints_listed", "", "", [](UrdfChainSpec& s) { s.joints = {"j1", "j2"}; }, "3 to 7 moving joints expected, got 2"},
      {"two_revolute", "<joint name=\"j3\" type=\"revolute\">", "<joint name=\"j3\" type=\"prismatic\">", none,
       "has 2 revolute joints"},
      {"out_of_order", "", "", [](UrdfChainSpec& s) { s.joints = {"j2", "j1", "j3"}; }, "from base to tip"},
      {"negative_mass", "<mass value=\"5\"/>", "<mass value=\"-5\"/>", none, "link 'l2' inertial: mass must be >= 0"},
      {"zero_mass_inertia", "<mass value=\"5\"/>", "<mass value=\"0\"/>", none, "zero mass with a non-zero inertia"},
      {"not_positive_definite", "ixx=\"0.01\" ixy=\"0\"", "ixx=\"0.01\" ixy=\"0.2\"", none, "not positive definite"},
      {"lower_above_upper", "lower=\"-1.5\" upper=\"2.5\"", "lower=\"2.5\" upper=\"-1.5\"", none,
       "joint 'j2' limit: lower (2.5) must be below upper (-1.5)"},
      {"zero_effort", "effort=\"40\"", "effort=\"0\"", none, "joint 'j3' limit: effort"},
      {"negative_velocity", "effort=\"40\" velocity=\"3\"", "effort=\"40\" velocity=\"-3\"", none,
       "joint 'j3' limit: velocity must be > 0"},
      {"continuous_without_limit", R"(<joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="2"/>)",
       R"(<joint name="j1" type="continuous">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/><axis xyz="0 0 1"/>)",
       none, "joint 'j1' limit: needs <limit"},
      {"zero_axis", R"(<axis xyz="0 -1 0"/>)", R"(<axis xyz="0 0 0"/>)", none, "axis"},
      {"lock_unknown", "", "", [](UrdfChainSpec& s) { s.locked["wrist"] = 0.1; }, "locked: joint 'wrist' not found"},
      {"lock_positioning", "", "", [](UrdfChainSpec& s) { s.locked["j2"] = 0.1; }, "'j2' is a positioning joint"},
      {"lock_outside_limits", "", "", [](UrdfChainSpec& s) { s.locked["slide"] = 0.3; }, "outside its limits"},
      {"triangle_inequality", "iyy=\"0.15\" iyz=\"0\" izz=\"0.15\"", "iyy=\"0.15\" iyz=\"0\" izz=\"0.5\"", none,
       "triangle inequality"},
      // Found by fuzz_urdf: a joint loop was accepted, and urdfdom leaked the model (a shared_ptr cycle).
      {"self_loop_joint", R"(<parent link="l2"/><child link="camera"/>)", R"(<parent link="camera"/><child link="camera"/>)",
       none, "joint 'camera_mount': connects link 'camera' to itself"},
      // Found by fuzz_urdf: a loop that leaves two roots (or none) made urdfdom reject the file and
      // leak the loop inside parseURDF, so the loader checks the joint graph before urdfdom does.
      {"two_joint_loop", R"(<parent link="base"/><child link="l1"/>)", R"(<parent link="l2"/><child link="l1"/>)",
       none, "the joints form a loop through link"},
      {"second_parent", R"(<parent link="l2"/><child link="camera"/>)", R"(<parent link="l2"/><child link="l1"/>)",
       none, "link 'l1' already has the parent joint"},
      // Found by fuzz_urdf: a file ending in a UTF-8 lead byte made TinyXML read past its end
      // (heap-buffer-overflow); a Latin-1 byte is refused alike.
      {"truncated_utf8", "</robot>", "</robot>\n\xf4", none, "not UTF-8 text"},
      {"latin1_byte", "</robot>", "<!-- f\xfcr -->\n</robot>", none, "not UTF-8 text"},
  };
  for (const BadCase& c : cases) {
    std::string text = kArm;
    if (!c.from.empty()) replace_once(text, c.from, c.to);
    UrdfChainSpec spec = arm_spec(write_temp(c.label, text));
    c.tweak(spec);
    try {
      load_urdf_model(spec);
      ADD_FAILURE() << c.label << ": no error";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.file, spec.file) << c.label;
      EXPECT_NE(what.find(spec.file), std::string::npos) << c.label << ": " << what;
      EXPECT_NE(what.find(c.expect), std::string::npos) << c.label << ": " << what;
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.label << ": wrong exception type: " << e.what();
    }
  }
}
