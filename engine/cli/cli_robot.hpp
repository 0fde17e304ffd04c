#pragma once
// The robot of a one-shot command (`ik`, `transfer`): a preset (--robot NAME) or a chain of a URDF
// file (--urdf FILE --joints J1,...), the same options and the same checks for every command.
#include <CLI/CLI.hpp>
#include <string>

#include "solvers/robot/robot_model.hpp"

namespace robotour {

struct CliRobot {
  std::string preset;  // --robot
  std::string urdf;    // --urdf
  std::string joints;  // --joints, comma-separated, base to tip; empty: the URDF loader's default
};

// Adds --robot, --urdf and --joints to `cmd`. `presets` names the presets the command accepts and
// `joints` describes the joints it needs, for the help text.
void add_robot_options(CLI::App& cmd, CliRobot& robot, const std::string& presets, const std::string& joints);

// Whether any of the three options was given.
bool robot_given(const CliRobot& robot);

// The validated model; exactly one of --robot and --urdf is required, and --joints goes with
// --urdf (InputError otherwise, naming the option). `command` names the command in the errors.
RobotModel cli_robot_model(const CliRobot& robot, const std::string& command);

}  // namespace robotour
