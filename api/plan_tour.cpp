// plan_tour: value types turned into the engine's job plan (points_plan, which run_job builds a
// job's plan by too, api/pipeline.cpp), then the planning stages of `robotour run`
// (engine/pipeline/tour_planner.hpp), so both give the same tours.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "api/api_internal.hpp"
#include "api/plan_settings.hpp"
#include "api/run_scope.hpp"
#include "engine/pipeline/run_outcome.hpp"
#include "engine/pipeline/signals.hpp"
#include "engine/pipeline/tour_planner.hpp"
#include "io/input_error.hpp"
#include "io/points_csv.hpp"
#include "solvers/robot/ik.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/pose_ik.hpp"

namespace robotour::api {

namespace {

// The task points as a job's: finite, at least two, distinct, put onto the planes they lie on.
void place_points(const std::vector<Eigen::Vector3d>& points, const PlanSettings& settings, const PlanSource& source,
                  JobPlan& plan) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite()) throw InputError("argument", fmt::format("points[{}]", i), "expected a finite point (m)");
  check_argument(point_count_problem(points.size()), "points");
  check_argument(distinct_points_problem(points), "points");
  check_argument(plane_tolerance_problem(settings.plane_tolerance, argument_text(settings.plane_tolerance)),
                 "plane_tolerance");
  plan.plane_tolerance = settings.plane_tolerance;
  PointsOnPlanes placed = place_points_on_planes(points, plan.cell.planes, plan.plane_tolerance);
  if (!placed.beyond.empty()) {
    if (source.job())
      throw InputError(source.job_file, "task.points",
                       points_beyond_problem(points, plan.cell.planes, placed.beyond, plan.plane_tolerance,
                                             "task.plane_tolerance"));
    throw InputError("argument", "points",
                     points_beyond_problem(points, plan.cell.planes, placed.beyond, plan.plane_tolerance, "plane_tolerance"));
  }
  plan.points = std::move(placed.points);
  plan.moved_onto_planes = std::move(placed.moved);
}

// task.ik as a list of names: one name is the job file's scalar (reported as `ik`), a longer list
// its list (`ik[k]`).
IkSelection ik_selection(const std::vector<std::string>& ik) {
  if (ik.empty()) return IkSelection{};  // the job file's default, front_up
  if (ik.size() == 1 && ik.front() == "all") return IkSelection::every();
  IkSelection out;
  out.branches.clear();
  for (std::size_t k = 0; k < ik.size(); ++k) {
    check_argument(ik_branch_problem(ik[k], out.branches), ik.size() == 1 ? "ik" : fmt::format("ik[{}]", k));
    out.branches.push_back(ik[k]);
  }
  return out;
}

// The surface normals a task gives (normals, normal) made unit as a job's are (a points CSV's
// nx, ny, nz; task.normal).
TaskNormals task_normals(const PlanSettings& settings, std::size_t points, const PlanSource& source) {
  TaskNormals out;
  if (!settings.normals.empty()) {
    if (settings.normals.size() != points)
      throw InputError("argument", "normals",
                       fmt::format("expected one surface normal per point ({}), got {}", points, settings.normals.size()));
    for (std::size_t i = 0; i < points; ++i) {
      const Eigen::Vector3d& n = settings.normals[i];
      const std::string key = fmt::format("normals[{}]", i);
      if (!n.allFinite()) throw InputError("argument", key, "expected a finite surface normal");
      check_argument(surface_normal_problem(n, fmt::format("{}, {}, {}", n.x(), n.y(), n.z())), key);
      // A job's normals are unit already (its points reader made them so); unit_surface_normal
      // again could move their last bits.
      out.per_point.push_back(source.job() ? n : unit_surface_normal(n));
    }
  }
  if (settings.normal) {
    if (!settings.normal->allFinite()) throw InputError("argument", "normal", "expected a finite direction");
    check_argument(task_normal_problem(*settings.normal), "normal");
    out.common = unit_task_normal(*settings.normal);
  }
  return out;
}

// task.tool_rotation: its angles_deg, else its step over [min_deg, max_deg] (the job file's
// defaults for what is unset).
std::vector<double> tool_angles(const PlanSettings& settings) {
  const std::vector<double>& angles = settings.tool_rotation_deg;
  const bool stepped = settings.tool_rotation_step_deg || settings.tool_rotation_min_deg || settings.tool_rotation_max_deg;
  if (!angles.empty()) {
    if (stepped)
      throw InputError("argument", "tool_rotation_deg",
                       "the angles list the rotations themselves; leave tool_rotation_step_deg, tool_rotation_min_deg "
                       "and tool_rotation_max_deg unset (or give those instead)");
    check_argument(tool_angle_count_problem(angles.size(), fmt::format("a list of {} items", angles.size())),
                   "tool_rotation_deg");
    for (std::size_t k = 0; k < angles.size(); ++k) {
      const std::string key = fmt::format("tool_rotation_deg[{}]", k);
      if (!std::isfinite(angles[k])) throw InputError("argument", key, "expected a finite angle (degrees)");
      const std::vector<double> earlier(angles.begin(), angles.begin() + static_cast<std::ptrdiff_t>(k));
      check_argument(tool_angle_problem(angles[k], argument_text(angles[k]), earlier), key);
    }
    return angles;
  }
  ToolRotation rotation;
  if (settings.tool_rotation_step_deg) {
    rotation.step_deg = *settings.tool_rotation_step_deg;
    check_argument(tool_step_problem(rotation.step_deg, argument_text(rotation.step_deg)), "tool_rotation_step_deg");
  }
  if (settings.tool_rotation_min_deg) {
    rotation.min_deg = *settings.tool_rotation_min_deg;
    check_argument(tool_angle_problem(rotation.min_deg, argument_text(rotation.min_deg), {}), "tool_rotation_min_deg");
  }
  if (settings.tool_rotation_max_deg) {
    rotation.max_deg = *settings.tool_rotation_max_deg;
    check_argument(tool_angle_problem(rotation.max_deg, argument_text(rotation.max_deg), {}), "tool_rotation_max_deg");
  }
  check_argument(tool_range_problem(rotation.min_deg, rotation.max_deg),
                 settings.tool_rotation_max_deg ? "tool_rotation_max_deg" : "tool_rotation_min_deg");
  check_argument(tool_step_count_problem(rotation), "tool_rotation_step_deg");
  return rotation.angles();
}

// The tool axes and the standoff, through the job's engine code (engine/pipeline/job_plan.hpp).
void tool_axes(const PlanSettings& settings, const PlanSource& source, JobPlan& plan) {
  check_argument(standoff_problem(settings.standoff_m, argument_text(settings.standoff_m)), "standoff_m");
  const TaskNormals normals = task_normals(settings, plan.points.size(), source);
  const std::vector<double> angles = tool_angles(settings);
  if (const std::optional<std::size_t> i = place_tool_axes(plan, normals, plan.cell.planes, settings.standoff_m, angles)) {
    const Vec3& p = plan.points[*i];
    if (source.job())
      throw InputError(source.job_file, "task.normal",
                       fmt::format("P{} ({:.6f}, {:.6f}, {:.6f}) has no surface normal for the tool axis of a six-axis "
                                   "arm: give the points CSV nx,ny,nz columns, set task.normal, or put the point on an "
                                   "obstacle plane",
                                   *i + 1, p.x(), p.y(), p.z()));
    throw InputError("argument", "normals",
                     fmt::format("points[{}] ({:.6f}, {:.6f}, {:.6f}) has no surface normal {}: give normals (one per "
                                 "point) or normal, or put the point on an obstacle plane",
                                 *i, p.x(), p.y(), p.z(),
                                 plan.model.dof() >= kPoseDof ? "for the tool axis of a six-axis arm" : "for standoff_m"));
  }
}

// What both forms share: the robot, the cell, the tour's and the solvers' settings.
JobPlan job_plan(const Robot& robot, const Obstacles& obstacles, const PlanSettings& settings, const PlanSource& source = {}) {
  JobPlan plan;
  plan.job_file = source.job() ? source.job_file : "argument";  // where the engine's messages say a bad value came from
  plan.name = settings.name;
  plan.model = robot.impl().model;
  plan.cell = cell_for(plan.model, obstacles);
  plan.transfer = engine_settings(settings.transfer);  // a job's transfer: keys' bounds
  check_argument(refine_grid_problem(settings.refine_grid, plan.transfer.grid, "grid",
                                     argument_text(static_cast<long long>(settings.refine_grid))),
                 "refine_grid");
  plan.refine_grid = settings.refine_grid;
  check_argument(refine_knots_problem(settings.refine_knots, settings.refine_grid, plan.cell.checks_collision(),
                                      "refine_grid", argument_text(static_cast<long long>(settings.refine_knots))),
                 "refine_knots");
  plan.refine_knots = settings.refine_knots;
  plan.tour.closed = settings.closed;
  plan.ga = ga_settings(settings);
  plan.matrix_mode = matrix_mode(settings.matrix);
  if (settings.candidates) {
    check_argument(candidates_problem(*settings.candidates, argument_text(static_cast<long long>(*settings.candidates))),
                   "candidates");
    plan.candidates = *settings.candidates;
  }
  if (settings.threads < 0) throw InputError("argument", "threads", "expected 0 (all cores) or a positive count");
  plan.threads = settings.threads;
  return plan;
}

// The first point and the candidate count against the number of points, as a job file checks them.
void check_tour(const PlanSettings& settings, JobPlan& plan) {
  const std::size_t n = plan.points.size();
  check_argument(point_count_problem(n), "points");
  if (settings.start != -1)  // -1: free
    check_argument(start_point_problem(settings.start, n, argument_text(static_cast<long long>(settings.start))), "start");
  plan.tour.start_point = settings.start;
  check_argument(sparse_candidates_problem(plan.candidates, static_cast<int>(n), plan.matrix_mode, "matrix"),
                 "candidates");
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The matrix and sequencing stages with the caller's cache, inside the caller's RunScope (its
// threads and signals, set up before the planner as run_job sets them up).
Plan run_planner(TourPlanner& planner, const PlanSettings& settings, Cache* cache,
                 std::chrono::steady_clock::time_point t_start) {
  TransferCache* store = cache && cache->impl().cache ? &*cache->impl().cache : nullptr;
  const MatrixStop stop =
      planner.solve_matrix(store, settings.progress ? ProgressMode::always : ProgressMode::never, true);
  if (stop != MatrixStop::complete) {
    clear_interrupt();
    throw InterruptedError(matrix_interruption(stop, planner.matrix().stats, store != nullptr, Caller::call));
  }
  try {
    planner.sequence("argument");  // names no job: only the `sequence` stage (never run here) misses pairs
  } catch (const InterruptedError&) {
    clear_interrupt();
    throw;
  }
  return plan_of(planner.take_record(), seconds_since(t_start));
}

}  // namespace

JobPlan points_plan(const Robot& robot, const std::vector<Eigen::Vector3d>& points, const Obstacles& obstacles,
                    const PlanSettings& settings, const PlanSource& source) {
  JobPlan plan = job_plan(robot, obstacles, settings, source);
  place_points(points, settings, source, plan);
  check_tour(settings, plan);
  plan.ik = ik_selection(settings.ik);
  tool_axes(settings, source, plan);
  if (plan.model.dof() < kPoseDof && plan.model.dof() != kPositioningDof) {
    if (source.job())
      throw InputError(source.job_file, "robot.model",
                       fmt::format("robot '{}' has {} moving joints; jobs plan for arms of {} joints (the tool point) or "
                                   "of {} or more (the tool pose: point and approach axis)",
                                   plan.model.name, plan.model.dof(), kPositioningDof, kPoseDof));
    throw InputError("argument", "robot",
                     fmt::format("robot '{}' has {} moving joints; tours over points plan for arms of {} joints (the "
                                 "tool point) or of {} or more (the tool pose); give configurations instead",
                                 plan.model.name, plan.model.dof(), kPositioningDof, kPoseDof));
  }
  if (settings.start_home) {
    if (settings.start >= 0) throw InputError("argument", "start_home", "a tour starts at home or at `start`, not both");
    plan.start_home = true;
  }
  return plan;
}

Plan plan_tour(const Robot& robot, const std::vector<Eigen::Vector3d>& points, const Obstacles& obstacles,
               const PlanSettings& settings, Cache* cache) {
  return reporting_errors([&] {
    const auto t_start = std::chrono::steady_clock::now();
    const JobPlan plan = points_plan(robot, points, obstacles, settings);
    const RunScope scope(plan.threads, settings.handle_signals);
    TourPlanner planner(plan, Caller::call);
    return run_planner(planner, settings, cache, t_start);
  });
}

Plan plan_tour(const Robot& robot, const std::vector<Eigen::VectorXd>& configurations, const std::vector<int>& clusters,
               const Obstacles& obstacles, const PlanSettings& settings, Cache* cache) {
  return reporting_errors([&] {
    const auto t_start = std::chrono::steady_clock::now();
    JobPlan plan = job_plan(robot, obstacles, settings);
    if (!clusters.empty() && clusters.size() != configurations.size())
      throw InputError("argument", "clusters",
                       fmt::format("expected one cluster per configuration ({}), got {}", configurations.size(),
                                   clusters.size()));
    std::vector<Configuration> configs;
    for (std::size_t i = 0; i < configurations.size(); ++i) {
      check_configuration(plan.model, configurations[i], "configurations");
      const int point = clusters.empty() ? static_cast<int>(i) : clusters[i];
      if (point < 0) throw InputError("argument", "clusters", fmt::format("expected ids >= 0, got {}", point));
      configs.push_back({point, "", configurations[i]});
    }
    const int points = configs.empty() ? 0 : std::max_element(configs.begin(), configs.end(), [](const auto& a, const auto& b) {
                                               return a.point < b.point;
                                             })->point + 1;
    plan.points.assign(static_cast<std::size_t>(points), Vec3::Constant(std::nan("")));
    for (const Configuration& c : configs) {
      Vec3& p = plan.points[static_cast<std::size_t>(c.point)];
      if (std::isnan(p.x())) p = tip_position(plan.model, c.q);  // the first configuration of its point
    }
    for (int k = 0; k < points; ++k)
      if (std::isnan(plan.points[static_cast<std::size_t>(k)].x()))
        throw InputError("argument", "clusters", fmt::format("no configuration has cluster {}; ids must run 0..{}", k, points - 1));
    check_tour(settings, plan);
    const RunScope scope(plan.threads, settings.handle_signals);
    TourPlanner planner(plan, std::move(configs), Caller::call);
    return run_planner(planner, settings, cache, t_start);
  });
}

}  // namespace robotour::api
