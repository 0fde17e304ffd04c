// `robotour ik` end to end: the solutions it prints reproduce the pose (checked here with the
// library's forward kinematics), both ways of giving the pose agree, a URDF arm works, and bad
// input (a 3-joint robot, an unreachable pose, a wrong count) is exit 2 naming the option.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "solvers/robot/pose_ik.hpp"
#include "solvers/robot/presets.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/shipped_arms.hpp"

using namespace robotour;
using robotour::test_support::run_robotour;

namespace {
constexpr double kPoseMatch = 1e-9;  // the JSON carries full precision

// Runs `ik ... --json`, expects exit 0 and returns the parsed object.
nlohmann::json ik_json(const std::string& args) {
  const auto r = run_robotour("ik " + args + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return nlohmann::json::parse(r.output);
}

void expect_solutions_reach(const RobotModel& m, const nlohmann::json& j) {
  PoseTarget target;
  for (int i = 0; i < 3; ++i) {
    target.tip[i] = j["tip"][i];
    for (int c = 0; c < 3; ++c) target.flange_rotation(i, c) = j["flange_rotation"][i][c];
  }
  ASSERT_FALSE(j["solutions"].empty());
  for (const auto& s : j["solutions"]) {
    JointVec q(m.dof());
    for (int i = 0; i < m.dof(); ++i) q[i] = s["q"][i];
    const PoseTarget got = tool_pose(m, q);
    EXPECT_LE((got.tip - target.tip).norm(), kPoseMatch) << s["branch"];
    EXPECT_LE(Eigen::AngleAxisd(got.flange_rotation * target.flange_rotation.transpose()).angle(), kPoseMatch);
  }
}
}  // namespace

TEST(CliIk, PresetPoseFromAConfiguration) {
  const nlohmann::json j = ik_json("--robot puma560_6dof --q 0.3,0.8,-1.9,0.5,0.7,0.4");
  EXPECT_EQ(j["method"], "closed form");
  expect_solutions_reach(make_puma560_6dof(), j);
  bool found = false;
  for (const auto& s : j["solutions"]) found = found || s["branch"] == "front_down_noflip";
  EXPECT_TRUE(found);
}

TEST(CliIk, TipAndRpyGiveTheSamePoseAsTheConfiguration) {
  // The pose printed for --q, handed back as --tip and --rpy, gives the same solutions.
  const nlohmann::json a = ik_json("--robot puma560_6dof --q 0.1,0.6,-2.2,0.3,0.9,-0.5");
  const Mat3 r = [&] {
    Mat3 m;
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c) m(i, c) = a["flange_rotation"][i][c];
    return m;
  }();
  const Vec3 ypr = r.eulerAngles(2, 1, 0);  // R = Rz(yaw) Ry(pitch) Rx(roll)
  char args[400];
  std::snprintf(args, sizeof args, "--robot puma560_6dof --tip %.17g,%.17g,%.17g --rpy %.17g,%.17g,%.17g",
                static_cast<double>(a["tip"][0]), static_cast<double>(a["tip"][1]), static_cast<double>(a["tip"][2]),
                ypr[2], ypr[1], ypr[0]);
  const nlohmann::json b = ik_json(args);
  ASSERT_EQ(a["solutions"].size(), b["solutions"].size());
  for (std::size_t k = 0; k < a["solutions"].size(); ++k) {
    EXPECT_EQ(a["solutions"][k]["branch"], b["solutions"][k]["branch"]);
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(static_cast<double>(a["solutions"][k]["q"][i]), static_cast<double>(b["solutions"][k]["q"][i]), 1e-9);
  }
}

TEST(CliIk, UrdfArmWithNumericalIk) {
  const std::string file = std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/robots/ur5.urdf";
  const nlohmann::json j =
      ik_json("--urdf " + file + " --joints shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3 --q 0.4,-1.2,1.5,-1.9,-1.6,0.3");
  EXPECT_EQ(j["method"], "numerical");
  expect_solutions_reach(shipped::load_ur5(), j);
  const auto human = run_robotour("ik --urdf " + file +
                                  " --joints shoulder_pan,shoulder_lift,elbow,wrist_1,wrist_2,wrist_3 --q 0.4,-1.2,1.5,-1.9,-1.6,0.3");
  EXPECT_EQ(human.exit_code, 0) << human.output;
  EXPECT_NE(human.output.find("ik0"), std::string::npos) << human.output;
}

TEST(CliIk, BadInputIsExitTwoNamingTheOption) {
  struct Case {
    std::string args;
    std::vector<std::string> expect;
  };
  const std::vector<Case> cases = {
      {"--robot puma560 --q 0,0,0", {"--robot", "pose IK needs 6 or 7"}},
      {"--robot puma560_6dof --tip 2,0,0 --rpy 0,0,0", {"--tip/--rpy", "unreachable", "out of reach"}},
      {"--robot puma560_6dof --q 0,0,0", {"--q", "expected 6"}},
      {"--robot puma560_6dof --tip 0.5,0,x --rpy 0,0,0", {"--tip", "not a finite number"}},
      {"--robot puma560_6dof --tip 0.5,0,0", {"--rpy", "go together"}},
      {"--robot puma560_6dof", {"either --q"}},
      {"--q 0,0,0,0,0,0", {"either --robot"}},
      {"--robot nosuch --q 0,0,0,0,0,0", {"unknown robot preset"}},
  };
  for (const Case& c : cases) {
    const auto r = run_robotour("ik " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    for (const std::string& e : c.expect) EXPECT_NE(r.output.find(e), std::string::npos) << c.args << "\n" << r.output;
  }
}
