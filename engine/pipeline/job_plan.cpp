#include "engine/pipeline/job_plan.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>

#include "engine/pipeline/signals.hpp"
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

JobPlan load_job_plan(const std::string& job_file, const RunOverrides& overrides) {
  JobConfig job = parse_job_file(job_file);
  if (overrides.out_dir) job.output.dir = *overrides.out_dir;
  if (overrides.cache) job.output.cache = *overrides.cache == "none" ? std::string() : *overrides.cache;
  if (overrides.seed) job.sequence.ga.seed = *overrides.seed;

  JobPlan plan;
  plan.job_file = job.job_file;
  plan.name = job.name;
  plan.model = build_robot(job);
  plan.plane_tolerance = job.task.plane_tolerance;
  PointsOnPlanes placed = place_points_on_planes(job.task.points, job.obstacles, plan.plane_tolerance);
  if (!placed.beyond.empty())
    throw InputError(job.job_file, "task.points",
                     points_beyond_problem(job.task.points, job.obstacles, placed.beyond, job.task.plane_tolerance,
                                           "task.plane_tolerance"));
  plan.points = std::move(placed.points);
  plan.moved_onto_planes = std::move(placed.moved);
  plan.ik = job.task.ik;
  if (const std::optional<std::size_t> i = place_tool_axes(plan, {job.task.normals, job.task.normal}, job.obstacles,
                                                           job.task.standoff_m, job.task.tool_rotation.angles())) {
    const Vec3& p = plan.points[*i];
    throw InputError(job.job_file, "task.normal",
                     fmt::format("P{} ({:.6f}, {:.6f}, {:.6f}) has no surface normal for the tool axis of a six-axis "
                                 "arm: give the points CSV nx,ny,nz columns, set task.normal, or put the point on an "
                                 "obstacle plane",
                                 *i + 1, p.x(), p.y(), p.z()));
  }
  if (plan.model.dof() < kPoseDof && plan.model.dof() != kPositioningDof) {
    throw InputError(job.job_file, "robot.model",
                     fmt::format("robot '{}' has {} moving joints; jobs plan for arms of {} joints (the tool point) or "
                                 "of {} or more (the tool pose: point and approach axis)",
                                 plan.model.name, plan.model.dof(), kPositioningDof, kPoseDof));
  }
  plan.tour.closed = job.task.tour == TourKind::closed;
  if (job.task.start.kind == TourStart::Kind::point) plan.tour.start_point = job.task.start.point;
  plan.start_home = job.task.start.kind == TourStart::Kind::home;
  plan.cell = cell_model_from_job(job, plan.model);
  plan.transfer = job.transfer;
  plan.refine_grid = job.refine_grid;
  plan.refine_knots = job.refine_knots;
  const SequenceConfig& s = job.sequence;
  plan.ga = s.ga;  // the whole record: a setting added to GaSettings cannot be left behind here
  plan.ga.stop = &interrupt_flag();  // Ctrl-C ends the GA at its next epoch (then exit 4)
  plan.matrix_mode = s.matrix;
  plan.candidates = s.candidates;
  plan.threads = overrides.threads.value_or(0);
  set_job_outputs(job, plan);
  return plan;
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
