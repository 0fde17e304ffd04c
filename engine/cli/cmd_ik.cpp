// `robotour ik`: every pose-IK solution of one tool pose of a 6- or 7-joint arm (docs/robots.md,
// "Pose IK"), human-readable or as one JSON object. The pose is given as a configuration (--q:
// its forward kinematics) or as the tip position and the flange rotation (--tip, --rpy).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/cli/cli.hpp"
#include "engine/cli/cli_numbers.hpp"
#include "engine/cli/cli_robot.hpp"
#include "engine/cli/commands.hpp"
#include "io/input_error.hpp"
#include "solvers/robot/pose_ik.hpp"

namespace robotour {

namespace {

struct IkOptions {
  CliRobot robot;           // a preset, or a URDF file and its moving joints
  std::string q, tip, rpy;  // the pose: a configuration, or tip position + flange rotation
  bool json = false;
};

RobotModel ik_robot(const IkOptions& opts) {
  const RobotModel model = cli_robot_model(opts.robot, "ik");
  if (model.dof() < kPoseDof)
    throw InputError("command line", opts.robot.preset.empty() ? "--joints" : "--robot",
                     "robot '" + model.name + "' has " + std::to_string(model.dof()) +
                         " moving joints; pose IK needs 6 or 7 (e.g. --robot puma560_6dof, or name six joints)");
  return model;
}

Vec3 parse_vec3(const std::string& text, const std::string& option, const std::string& unit) {
  const std::vector<double> v = parse_number_list(text, option, 3, unit, "3 comma-separated numbers");
  return Vec3(v[0], v[1], v[2]);
}

PoseTarget ik_target(const IkOptions& opts, const RobotModel& model) {
  const bool by_pose = !opts.tip.empty() || !opts.rpy.empty();
  if (by_pose == !opts.q.empty())
    throw InputError("command line", "ik", "give either --q A,B,C,... or --tip X,Y,Z --rpy R,P,Y");
  if (!by_pose) return tool_pose(model, parse_configuration(opts.q, "--q", model));
  if (opts.tip.empty() || opts.rpy.empty())
    throw InputError("command line", opts.tip.empty() ? "--tip" : "--rpy", "--tip and --rpy go together");
  const Vec3 rpy = parse_vec3(opts.rpy, "--rpy", "roll, pitch, yaw in radians");
  // URDF's convention: fixed-axis roll about x, then pitch about y, then yaw about z.
  const Mat3 rotation = (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                         Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
                            .toRotationMatrix();
  return {parse_vec3(opts.tip, "--tip", "metres"), rotation};
}

std::vector<double> values(const JointVec& q) { return std::vector<double>(q.data(), q.data() + q.size()); }

int run_ik(const IkOptions& opts) {
  const RobotModel model = ik_robot(opts);
  const PoseTarget target = ik_target(opts, model);
  const std::vector<IkSolution> solutions = solve_pose_ik(model, target);
  if (solutions.empty())
    throw InputError("command line", opts.q.empty() ? "--tip/--rpy" : "--q",
                     "the pose is unreachable: " + pose_ik_failure_reason(model, target));
  const char* method = has_closed_form_pose_ik(model) ? "closed form" : "numerical";
  if (opts.json) {
    nlohmann::json sols = nlohmann::json::array();
    for (const IkSolution& s : solutions) sols.push_back({{"branch", s.branch}, {"q", values(s.q)}});
    nlohmann::json rotation = nlohmann::json::array();
    for (int r = 0; r < 3; ++r)
      rotation.push_back({target.flange_rotation(r, 0), target.flange_rotation(r, 1), target.flange_rotation(r, 2)});
    const nlohmann::json j = {{"robot", model.name},
                              {"joints", model.dof()},
                              {"method", method},
                              {"tip", {target.tip.x(), target.tip.y(), target.tip.z()}},
                              {"flange_rotation", rotation},
                              {"solutions", sols}};
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  const Vec3 approach = target.flange_rotation.col(2);
  std::cout << "robot      " << model.name << " (" << model.dof() << " joints, " << method << " pose IK)\n"
            << "tip        " << target.tip.x() << ", " << target.tip.y() << ", " << target.tip.z() << " m\n"
            << "approach   " << approach.x() << ", " << approach.y() << ", " << approach.z() << " (flange z)\n"
            << "solutions  " << solutions.size() << "\n";
  for (const IkSolution& s : solutions) {
    std::cout << "  " << s.branch << std::string(s.branch.size() < 18 ? 18 - s.branch.size() : 1, ' ');
    for (int i = 0; i < s.q.size(); ++i) std::cout << (i ? ", " : "") << s.q[i];
    std::cout << "\n";
  }
  return kExitOk;
}

}  // namespace

void add_ik_command(CLI::App& app, CommandAction& action) {
  auto opts = std::make_shared<IkOptions>();
  CLI::App* cmd = app.add_subcommand("ik", "Every pose-IK solution of one tool pose of a 6- or 7-joint arm");
  add_robot_options(*cmd, opts->robot, "one with 6 or 7 joints: puma560_6dof", "J1,...,J6");
  cmd->add_option("--q", opts->q, "The pose of this configuration A,B,C,... (rad, one angle per joint)");
  cmd->add_option("--tip", opts->tip, "Tip position X,Y,Z (m, world frame)");
  cmd->add_option("--rpy", opts->rpy, "Flange rotation as roll, pitch, yaw R,P,Y (rad, URDF convention)");
  cmd->add_flag("--json", opts->json, "Print one JSON object");
  cmd->callback([opts, &action] { action = [opts] { return run_ik(*opts); }; });
}

}  // namespace robotour
