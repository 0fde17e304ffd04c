#include "engine/cli/cli_robot.hpp"

#include <sstream>
#include <vector>

#include "io/input_error.hpp"
#include "io/urdf_loader.hpp"
#include "solvers/robot/presets.hpp"

namespace robotour {

namespace {

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  return out;
}

}  // namespace

void add_robot_options(CLI::App& cmd, CliRobot& robot, const std::string& presets, const std::string& joints) {
  cmd.add_option("--robot", robot.preset, "Robot preset (" + presets + ")");
  cmd.add_option("--urdf", robot.urdf, "URDF file (with --joints)");
  cmd.add_option("--joints", robot.joints, "The URDF's moving joints " + joints + " (base to tip)");
}

bool robot_given(const CliRobot& robot) { return !robot.preset.empty() || !robot.urdf.empty() || !robot.joints.empty(); }

RobotModel cli_robot_model(const CliRobot& robot, const std::string& command) {
  if (robot.preset.empty() == robot.urdf.empty())
    throw InputError("command line", command, "give either --robot PRESET or --urdf FILE.urdf --joints J1,...");
  if (!robot.joints.empty() && robot.urdf.empty())
    throw InputError("command line", "--joints", "names the joints of a --urdf file; a preset has its own");
  RobotModel model;
  if (!robot.preset.empty()) {
    model = make_preset(robot.preset);
  } else {
    UrdfChainSpec spec;
    spec.file = robot.urdf;
    spec.joints = split_names(robot.joints);
    model = load_urdf_model(spec);
  }
  model.validate();
  return model;
}

}  // namespace robotour
