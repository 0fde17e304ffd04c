#include "engine/job_plan.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>

#include "engine/signals.hpp"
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

namespace {

// "2 task points lie beyond an obstacle plane by more than ...: P3 (x, y, z) is 1.000e-03 m beyond
// obstacles[0] (point ..., normal ...); ...". Points are 1-based as everywhere in the CLI.
std::string describe_points_beyond(const JobConfig& job, const std::vector<PlaneOffset>& beyond) {
  std::string text = fmt::format(
      "{} task point{} beyond an obstacle plane by more than task.plane_tolerance = {:g} m, where the tool may "
      "only touch it:",
      beyond.size(), beyond.size() == 1 ? " lies" : "s lie", job.task.plane_tolerance);
  for (const PlaneOffset& b : beyond) {
    const Vec3& x = job.task.points[b.point];
    const PlaneObstacle& o = job.obstacles[b.plane];
    text += fmt::format(
        "\n  P{} ({:.6f}, {:.6f}, {:.6f}) is {:.3e} m beyond obstacles[{}] (point ({:g}, {:g}, {:g}), normal "
        "({:.6g}, {:.6g}, {:.6g}))",
        b.point + 1, x.x(), x.y(), x.z(), b.distance, b.plane, o.point.x(), o.point.y(), o.point.z(), o.normal.x(),
        o.normal.y(), o.normal.z());
  }
  return text + "\nMove these points onto the plane or to its allowed side (or raise task.plane_tolerance if they "
                "are meant to lie on it).";
}

// The surface normal at each point: the CSV's, else task.normal, else (minus) the normal of the
// first obstacle plane the point lies on (obstacle normals point into the material, away from
// the free side). Points are already placed on their planes.
std::vector<Vec3> surface_normals(const JobConfig& job, const std::vector<Vec3>& points) {
  if (!job.task.normals.empty()) return job.task.normals;
  if (job.task.normal) return std::vector<Vec3>(points.size(), *job.task.normal);
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto on = std::find_if(job.obstacles.begin(), job.obstacles.end(), [&](const PlaneObstacle& o) {
      return std::abs(o.normal.dot(points[i] - o.point)) <= PathGeometry::kTolerance;
    });
    if (on == job.obstacles.end())
      throw InputError(job.job_file, "task.normal",
                       fmt::format("P{} ({:.6f}, {:.6f}, {:.6f}) has no surface normal for the tool axis of a six-axis "
                                   "arm: give the points CSV nx,ny,nz columns, set task.normal, or put the point on an "
                                   "obstacle plane",
                                   i + 1, points[i].x(), points[i].y(), points[i].z()));
    out.push_back(-on->normal);
  }
  return out;
}

}  // namespace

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
  if (!placed.beyond.empty()) throw InputError(job.job_file, "task.points", describe_points_beyond(job, placed.beyond));
  plan.points = std::move(placed.points);
  plan.moved_onto_planes = std::move(placed.moved);
  plan.ik = job.task.ik;
  const bool pose = plan.model.dof() >= kPoseDof;
  std::vector<Vec3> normals;
  if (pose || job.task.standoff_m > 0) normals = surface_normals(job, plan.points);
  // task.standoff_m: the tool tip visits each point this far out along its surface normal.
  for (std::size_t i = 0; i < normals.size() && job.task.standoff_m > 0; ++i) plan.points[i] += job.task.standoff_m * normals[i];
  if (pose) {
    plan.normals = std::move(normals);
    plan.tool_angles_deg = job.task.tool_rotation.angles();
  } else if (plan.model.dof() != kPositioningDof) {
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
  plan.threads = overrides.threads.value_or(0);
  plan.effective_config = describe_job(job);
  return plan;
}

}  // namespace robotour
