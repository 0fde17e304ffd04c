#include "engine/pipeline/job_plan.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>

#include "io/cell_from_job.hpp"
#include "io/input_error.hpp"
#include "io/job_file.hpp"
#include "io/trajectory_export.hpp"
#include "io/urdf_loader.hpp"
#include "solvers/robot/ik.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/transfer/path_geometry.hpp"

namespace robotour {

RobotModel build_robot(const JobConfig& job) {
  const RobotConfig& rc = job.robot;
  RobotModel model;
  if (rc.is_urdf()) {
    model = load_urdf_model(urdf_chain_spec(rc));
  } else {
    try {
      model = make_preset(rc.model);
    } catch (const ModelError& e) {
      throw InputError(job.job_file, "robot.model", e.what());
    }
  }
  // Overrides have one value per joint (the job file reader checked their ranges, not the count).
  const int dof = model.dof();
  auto per_joint = [&](const std::string& key, std::size_t given) {
    if (given != static_cast<std::size_t>(dof))
      throw InputError(job.job_file, key,
                       fmt::format("expected {} values, one per joint of robot '{}', got {}", dof, model.name, given));
  };
  auto set = [&](const std::optional<JointVec>& value, const char* key, JointVec& into) {
    if (!value) return;
    per_joint(key, static_cast<std::size_t>(value->size()));
    into = *value;
  };
  set(rc.torque_limits, "robot.torque_limits", model.torque_limits);
  set(rc.velocity_limits, "robot.velocity_limits", model.velocity_limits);
  if (rc.position_limits) {
    per_joint("robot.position_limits", rc.position_limits->size());
    for (int j = 0; j < dof; ++j) {
      model.lower[j] = (*rc.position_limits)[j][0];
      model.upper[j] = (*rc.position_limits)[j][1];
    }
  }
  set(rc.viscous, "robot.viscous", model.viscous);
  set(rc.coulomb, "robot.coulomb", model.coulomb);
  // A tool: the tip moves to the tool tip, and the flange it leaves becomes a guarded point, so
  // the obstacle planes keep both out (the payload then sits at the tool tip).
  if (rc.tool_offset != Vec3::Zero()) {
    model.guarded_points.push_back(model.tip);
    model.tip += rc.tool_offset;
  }
  try {
    if (rc.payload > 0) model.add_payload(rc.payload);
    model.validate();
  } catch (const ModelError& e) {
    throw InputError(job.job_file, "robot", e.what());
  }
  return model;
}

std::optional<std::size_t> place_tool_axes(JobPlan& plan, const TaskNormals& normals,
                                           const std::vector<PlaneObstacle>& planes, double standoff_m,
                                           const std::vector<double>& tool_angles_deg) {
  const bool pose = plan.model.dof() >= kPoseDof;
  if (!pose && !(standoff_m > 0)) return std::nullopt;
  std::vector<Vec3> out;
  if (!normals.per_point.empty()) {
    out = normals.per_point;
  } else if (normals.common) {
    out.assign(plan.points.size(), *normals.common);
  } else {
    for (std::size_t i = 0; i < plan.points.size(); ++i) {
      const auto on = std::find_if(planes.begin(), planes.end(), [&](const PlaneObstacle& o) {
        return std::abs(o.normal.dot(plan.points[i] - o.point)) <= PathGeometry::kTolerance;
      });
      if (on == planes.end()) return i;
      out.push_back(-on->normal);
    }
  }
  // task.standoff_m: the tool tip visits each point this far out along its surface normal.
  for (std::size_t i = 0; i < out.size() && standoff_m > 0; ++i) plan.points[i] += standoff_m * out[i];
  if (pose) {
    plan.normals = std::move(out);
    plan.tool_angles_deg = tool_angles_deg;
  }
  return std::nullopt;
}

void set_job_outputs(const JobConfig& job, JobPlan& plan) {
  plan.out_dir = job.output.dir;
  plan.cache_path = job.output.cache;
  plan.trajectory_rate = job.output.trajectory_rate;
  for (const std::string& format : job.output.exports) {
    if (format == "urscript" && plan.model.dof() != kUrJoints)
      throw InputError(job.job_file, "output.export",
                       fmt::format("urscript drives six-joint UR arms; robot {} has {} joints", plan.model.name,
                                   plan.model.dof()));
    plan.exports.push_back(export_format_from_string(format));
  }
  plan.export_rate = job.output.export_rate;
  plan.effective_config = describe_job(job);
}

}  // namespace robotour
