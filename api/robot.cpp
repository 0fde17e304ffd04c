// The public Robot: presets, URDF chains and job robots, with kinematics and dynamics.
#include <fmt/format.h>

#include "api/api_internal.hpp"
#include "api/plan_settings.hpp"
#include "engine/pipeline/job_plan.hpp"
#include "io/input_error.hpp"
#include "io/urdf_loader.hpp"
#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/ik.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/pose_ik.hpp"
#include "solvers/robot/presets.hpp"

namespace robotour::api {

namespace {

std::shared_ptr<const Robot::Impl> shared(RobotModel model, CellRobot cell = {}) {
  auto impl = std::make_shared<Robot::Impl>();
  impl->model = std::move(model);
  impl->cell = std::move(cell);
  if (impl->cell.source.empty()) impl->cell.source = impl->model.name;
  return impl;
}

std::vector<IkSolution> to_public(const std::vector<robotour::IkSolution>& solutions) {
  std::vector<IkSolution> out;
  for (const robotour::IkSolution& s : solutions) out.push_back({s.branch, s.q});
  return out;
}

}  // namespace

void check_configuration(const RobotModel& model, const Eigen::VectorXd& q, const char* argument) {
  if (q.size() != model.dof())
    throw InputError("argument", argument,
                     fmt::format("expected {} joint angles (robot '{}' has {} joints), got {}", model.dof(), model.name,
                                 model.dof(), q.size()));
  if (!q.allFinite()) throw InputError("argument", argument, "expected finite joint angles in radians");
}

Robot::Robot(const std::string& preset)
    : impl_(reporting_errors([&] {
        RobotModel model = make_preset(preset);
        model.validate();
        return shared(std::move(model));
      })) {}

Robot Robot::from_urdf(const std::string& path, const std::string& base_link, const std::string& tip_link,
                       const Eigen::Vector3d& tool_offset, const std::vector<std::string>& joints, double tool_radius) {
  return reporting_errors([&] {
    check_argument(tool_radius == 0.0 ? std::string() : tool_radius_problem(tool_radius, tool_offset, argument_text(tool_radius)),
                   "tool_radius");
    UrdfChainSpec spec;
    spec.file = path;
    spec.base_link = base_link;
    spec.tip_link = tip_link;
    spec.joints = joints;
    RobotModel model = load_urdf_model(spec);
    // A tool as a job's robot.tool gives it (engine/pipeline/job_plan.cpp): the flange stays guarded.
    if (tool_offset != Eigen::Vector3d::Zero()) {
      model.guarded_points.push_back(model.tip);
      model.tip += tool_offset;
    }
    try {
      model.validate();
    } catch (const ModelError& e) {
      throw InputError(path, "robot", e.what());
    }
    CellRobot cell;
    cell.urdf = spec;
    cell.tool_offset = tool_offset;
    cell.tool_radius_m = tool_radius;
    cell.source = path;
    return Robot(shared(std::move(model), std::move(cell)));
  });
}

Robot robot_of_job(const JobConfig& job) { return Robot(shared(build_robot(job), cell_robot(job.robot))); }

Robot Robot::from_job(const std::string& job_path) {
  return reporting_errors([&] { return robot_of_job(parse_job_file(job_path)); });
}

std::vector<std::string> Robot::presets() { return preset_names(); }

std::string Robot::name() const { return impl_->model.name; }
int Robot::dof() const { return impl_->model.dof(); }
std::vector<std::string> Robot::joint_names() const {
  std::vector<std::string> names;
  for (const JointModel& j : impl_->model.joints) names.push_back(j.name);
  return names;
}
Eigen::VectorXd Robot::torque_limits() const { return impl_->model.torque_limits; }
Eigen::VectorXd Robot::velocity_limits() const { return impl_->model.velocity_limits; }
Eigen::VectorXd Robot::lower() const { return impl_->model.lower; }
Eigen::VectorXd Robot::upper() const { return impl_->model.upper; }

Eigen::Vector3d Robot::fk(const Eigen::VectorXd& q) const {
  return reporting_errors([&] {
    check_configuration(impl_->model, q, "q");
    return Eigen::Vector3d(tip_position(impl_->model, q));
  });
}

Eigen::Matrix3d Robot::flange_rotation(const Eigen::VectorXd& q) const {
  return reporting_errors([&] {
    check_configuration(impl_->model, q, "q");
    return Eigen::Matrix3d(tool_pose(impl_->model, q).flange_rotation);
  });
}

std::vector<IkSolution> Robot::ik(const Eigen::Vector3d& tip) const {
  return reporting_errors([&] {
    if (impl_->model.dof() != kPositioningDof)
      throw InputError("argument", "ik", fmt::format("tool-point IK takes a {}-joint arm; robot '{}' has {} joints: give "
                                                     "the flange rotation as well",
                                                     kPositioningDof, impl_->model.name, impl_->model.dof()));
    return to_public(solve_ik(impl_->model, tip));
  });
}

std::vector<IkSolution> Robot::ik(const Eigen::Vector3d& tip, const Eigen::Matrix3d& flange_rotation) const {
  return reporting_errors([&] {
    if (impl_->model.dof() < kPoseDof)
      throw InputError("argument", "ik", fmt::format("pose IK takes an arm of {} or more joints; robot '{}' has {}",
                                                     kPoseDof, impl_->model.name, impl_->model.dof()));
    return to_public(solve_pose_ik(impl_->model, PoseTarget{tip, flange_rotation}));
  });
}

Eigen::VectorXd Robot::inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                        const Eigen::VectorXd& qdd) const {
  return reporting_errors([&] {
    check_configuration(impl_->model, q, "q");
    check_configuration(impl_->model, qd, "qd");
    check_configuration(impl_->model, qdd, "qdd");
    const JointVec q_(q), qd_(qd), qdd_(qdd);
    return Eigen::VectorXd(robotour::inverse_dynamics(impl_->model, q_, qd_, qdd_));
  });
}

Eigen::VectorXd Robot::gravity_torques(const Eigen::VectorXd& q) const {
  return reporting_errors([&] {
    check_configuration(impl_->model, q, "q");
    return Eigen::VectorXd(robotour::gravity_torques(impl_->model, q));
  });
}

Eigen::MatrixXd Robot::mass_matrix(const Eigen::VectorXd& q) const {
  return reporting_errors([&] {
    check_configuration(impl_->model, q, "q");
    return Eigen::MatrixXd(robotour::mass_matrix(impl_->model, q));
  });
}

}  // namespace robotour::api
