// `robotour transfer` from the command line: every optimiser a job may name is accepted by
// --optimizer, and the robot comes from a preset or, as for `robotour ik`, from a URDF chain
// (--urdf FILE --joints ...), which gives the preset's transfer when the file is the preset's arm.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "solvers/transfer/transfer_types.hpp"
#include "tests/support/cli_run.hpp"

using robotour::test_support::run_robotour;

namespace {

const std::string kRobots = std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/robots/";
const std::string kPair3 = " --qa 0,0.3,0.5 --qb 1,0.8,-0.4 --grid 20 --json";
const std::string kPair6 = " --qa 0,-0.5,0.6,0,0.4,0 --qb 0.9,-0.2,0.2,0.5,0.8,-0.6 --grid 20 --json";

nlohmann::json transfer_json(const std::string& args) {
  const auto run = run_robotour("transfer " + args, 300);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  return run.exit_code == 0 ? nlohmann::json::parse(run.output) : nlohmann::json{};
}

}  // namespace

TEST(CliTransfer, OptimizerTakesEveryOptimiserOfTheJobSchema) {
  for (const robotour::PathOptimizer o : robotour::kPathOptimizers) {
    const std::string name = robotour::to_string(o);
    SCOPED_TRACE(name);
    const nlohmann::json j = transfer_json("--robot elbow3 --optimizer '" + name + "'" + kPair3);
    EXPECT_EQ(j.value("optimizer", ""), name);
    EXPECT_TRUE(std::isfinite(j.value("time", NAN)));
  }
  for (const char* refused : {"newton", "ipopt", "pattern"}) {  // a misspelling, and measured optimisers
    const auto unknown = run_robotour("transfer --robot elbow3 --optimizer " + std::string(refused) + kPair3, 60);
    EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
    EXPECT_NE(unknown.output.find("--optimizer"), std::string::npos) << unknown.output;
  }
}

TEST(CliTransfer, UrdfChainGivesThePresetsTransfer) {
  // The straight joint line: the TOPP-RA time depends continuously on the model, which the URDF
  // reproduces to rounding (test_urdf, Elbow3FileEqualsPreset and the six-joint PUMA).
  const nlohmann::json preset3 = transfer_json("--robot elbow3 --straight-only" + kPair3);
  const nlohmann::json urdf3 = transfer_json("--urdf " + kRobots + "elbow3.urdf --straight-only" + kPair3);
  EXPECT_EQ(urdf3.value("robot", ""), "elbow3");
  EXPECT_NEAR(urdf3.value("time", NAN), preset3.value("time", NAN), 1e-9 * preset3.value("time", NAN));
  const std::string joints6 = " --joints waist,shoulder,elbow,wrist_roll,wrist_bend,wrist_swivel";
  const nlohmann::json preset6 = transfer_json("--robot puma560_6dof --straight-only" + kPair6);
  const nlohmann::json urdf6 = transfer_json("--urdf " + kRobots + "puma560.urdf" + joints6 + " --straight-only" + kPair6);
  EXPECT_EQ(urdf6["qa"].size(), 6U);
  EXPECT_NEAR(urdf6.value("time", NAN), preset6.value("time", NAN), 1e-9 * preset6.value("time", NAN));
  // And the optimised transfer of the URDF arm is a verified one.
  const nlohmann::json optimised = transfer_json("--urdf " + kRobots + "elbow3.urdf" + kPair3);
  EXPECT_LE(optimised.value("time", NAN), urdf3.value("time", NAN));
}

TEST(CliTransfer, RobotOptionsAreCheckedLikeIk) {
  struct Case {
    std::string args, expected;
  };
  const Case cases[] = {
      {"--robot elbow3 --urdf " + kRobots + "elbow3.urdf" + kPair3, "either --robot PRESET or --urdf"},
      {"--robot elbow3 --joints waist,shoulder,elbow" + kPair3, "--joints"},
      {"--urdf " + kRobots + "missing.urdf" + kPair3, "missing.urdf"},
      {"--urdf " + kRobots + "puma560.urdf --joints waist,shoulder,nosuchjoint" + kPair3, "nosuchjoint"},
      {"--urdf " + kRobots + "elbow3.urdf --qa 0,0 --qb 1,1,1", "qa"},
      {std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/example_annotated.yaml --from 1 --to 2 --urdf " + kRobots + "elbow3.urdf",
       "not both"},
  };
  for (const Case& c : cases) {
    const auto run = run_robotour("transfer " + c.args, 60);
    EXPECT_EQ(run.exit_code, 2) << c.args << "\n" << run.output;
    EXPECT_NE(run.output.find(c.expected), std::string::npos) << c.args << "\n" << run.output;
  }
  const auto ik = run_robotour("ik --robot puma560_6dof --joints a,b,c,d,e,f --q 0,0,0,0,0,0", 60);
  EXPECT_EQ(ik.exit_code, 2) << ik.output;
  EXPECT_NE(ik.output.find("--joints"), std::string::npos) << ik.output;
}
