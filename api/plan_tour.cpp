// plan_tour: value types turned into the engine's job plan, then the planning stages of
// `robotour run` (engine/tour_planner.hpp), so both give the same tours.
#include <fmt/format.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "api/api_internal.hpp"
#include "api/plan_settings.hpp"
#include "api/signal_scope.hpp"
#include "engine/commands.hpp"
#include "engine/signals.hpp"
#include "engine/tour_planner.hpp"
#include "io/input_error.hpp"
#include "io/points_csv.hpp"
#include "solvers/robot/ik.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/pose_ik.hpp"

namespace robotour::api {

namespace {

// The task points as a job's: finite, distinct, put onto the planes they lie on.
void place_points(const std::vector<Eigen::Vector3d>& points, const PlanSettings& settings, JobPlan& plan) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite()) throw InputError("argument", fmt::format("points[{}]", i), "expected a finite point (m)");
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j)
      if ((points[i] - points[j]).norm() < kDuplicatePointDistance)
        throw InputError("argument", "points",
                         fmt::format("points {} and {} (0-based) coincide; every task point must be distinct", i, j));
  if (!(settings.plane_tolerance >= 0.0 && settings.plane_tolerance <= kMaxPlaneTolerance))
    throw InputError("argument", "plane_tolerance",
                     fmt::format("expected 0 to {:g} m, got {}", kMaxPlaneTolerance, settings.plane_tolerance));
  plan.plane_tolerance = settings.plane_tolerance;
  PointsOnPlanes placed = place_points_on_planes(points, plan.cell.planes, plan.plane_tolerance);
  if (!placed.beyond.empty()) {
    const PlaneOffset& b = placed.beyond.front();
    throw InputError("argument", fmt::format("points[{}]", b.point),
                     fmt::format("{} point(s) beyond an obstacle plane by more than plane_tolerance = {:g} m; the first, "
                                 "P{}, is {:.3e} m beyond obstacles[{}]",
                                 placed.beyond.size(), plan.plane_tolerance, b.point + 1, b.distance, b.plane));
  }
  plan.points = std::move(placed.points);
  plan.moved_onto_planes = std::move(placed.moved);
}

IkSelection ik_selection(const std::vector<std::string>& ik) {
  IkSelection out;  // the job file's default, front_up
  if (ik.empty()) return out;
  if (ik.size() == 1 && ik.front() == "all") {
    out.all = true;
    out.branches.assign(kIkBranchNames.begin(), kIkBranchNames.end());
    return out;
  }
  out.branches.clear();
  for (const std::string& b : ik) {
    if (std::find(kIkBranchNames.begin(), kIkBranchNames.end(), b) == kIkBranchNames.end())
      throw InputError("argument", "ik",
                       "expected all or branch names (front_up, front_down, back_up, back_down), got '" + b + "'");
    if (std::find(out.branches.begin(), out.branches.end(), b) != out.branches.end())
      throw InputError("argument", "ik", "branch '" + b + "' is listed twice");
    out.branches.push_back(b);
  }
  return out;
}

// Six-axis arms: the tool axis at each point and the sampled rotations about it.
void tool_axes(const PlanSettings& settings, JobPlan& plan) {
  if (settings.normals.size() != plan.points.size())
    throw InputError("argument", "normals",
                     fmt::format("a six-axis arm needs the surface normal at every point ({}), got {}", plan.points.size(),
                                 settings.normals.size()));
  for (std::size_t i = 0; i < settings.normals.size(); ++i) {
    const Eigen::Vector3d& n = settings.normals[i];
    if (!n.allFinite() || !(n.norm() > 0.0))
      throw InputError("argument", fmt::format("normals[{}]", i), "expected a finite, nonzero normal");
    plan.normals.push_back(unit_surface_normal(n));  // as a points CSV's nx, ny, nz
  }
  plan.tool_angles_deg = settings.tool_rotation_deg.empty() ? ToolRotation{}.angles() : settings.tool_rotation_deg;
  if (plan.tool_angles_deg.size() > static_cast<std::size_t>(kMaxToolRotations))
    throw InputError("argument", "tool_rotation_deg", fmt::format("expected at most {} rotations", kMaxToolRotations));
  for (std::size_t k = 0; k < plan.tool_angles_deg.size(); ++k) {
    const std::string key = fmt::format("tool_rotation_deg[{}]", k);
    const double a = plan.tool_angles_deg[k];
    if (!std::isfinite(a)) throw InputError("argument", key, "expected a finite angle (degrees)");
    const std::vector<double> earlier(plan.tool_angles_deg.begin(), plan.tool_angles_deg.begin() + static_cast<std::ptrdiff_t>(k));
    const std::string problem = tool_angle_problem(a, fmt::format("{}", a), earlier);
    if (!problem.empty()) throw InputError("argument", key, problem);
  }
}

// What both forms share: the robot, the cell, the tour's and the solvers' settings.
JobPlan job_plan(const Robot& robot, const Obstacles& obstacles, const PlanSettings& settings) {
  JobPlan plan;
  plan.job_file = "argument";  // where the engine's messages say a bad value came from
  plan.name = "plan_tour";
  plan.model = robot.impl().model;
  plan.cell = cell_for(plan.model, obstacles);
  plan.transfer = engine_settings(settings.transfer);
  if (settings.refine_grid != 0 && !(settings.refine_grid > plan.transfer.grid && settings.refine_grid <= kMaxRefineGrid))
    throw InputError("argument", "refine_grid",
                     fmt::format("expected 0 (off) or a grid finer than the transfer grid ({}) up to {}, got {}",
                                 plan.transfer.grid, kMaxRefineGrid, settings.refine_grid));
  plan.refine_grid = settings.refine_grid;
  plan.tour.closed = settings.closed;
  plan.ga = ga_settings(settings);
  plan.matrix_mode = matrix_mode(settings.matrix);
  if (settings.candidates) plan.candidates = *settings.candidates;
  if (settings.threads < 0) throw InputError("argument", "threads", "expected 0 (all cores) or a positive count");
  plan.threads = settings.threads;
  return plan;
}

// The first point, the candidate count against the number of points: as a job file checks them.
void check_tour(const PlanSettings& settings, JobPlan& plan) {
  const int n = static_cast<int>(plan.points.size());
  if (n < 2) throw InputError("argument", "points", fmt::format("a tour needs at least 2 points, got {}", n));
  if (settings.start < -1 || settings.start >= n)
    throw InputError("argument", "start", fmt::format("expected -1 (free) or a point index 0..{}, got {}", n - 1, settings.start));
  plan.tour.start_point = settings.start;
  if (settings.candidates && (*settings.candidates < 1 || *settings.candidates > kMaxCandidates))
    throw InputError("argument", "candidates", fmt::format("expected 1 to {}, got {}", kMaxCandidates, *settings.candidates));
  if (resolve_matrix_mode(plan.matrix_mode, n) == MatrixMode::sparse && plan.candidates >= n)
    throw InputError("argument", "candidates",
                     fmt::format("expected fewer candidate successors than points ({}), got {}; lower it or use matrix "
                                 "dense",
                                 n, plan.candidates));
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The matrix and sequencing stages with the caller's cache, threads and signals.
Plan run_planner(TourPlanner& planner, const PlanSettings& settings, Cache* cache,
                 std::chrono::steady_clock::time_point t_start) {
  std::optional<tbb::global_control> pool;
  if (settings.threads > 0)
    pool.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(settings.threads));
  TransferCache* store = cache && cache->impl().cache ? &*cache->impl().cache : nullptr;
  SignalScope signals(settings.handle_signals);
  const MatrixStop stop =
      planner.solve_matrix(store, settings.progress ? ProgressMode::always : ProgressMode::never, true);
  if (stop != MatrixStop::complete) {
    clear_interrupt();
    const MatrixStats& st = planner.matrix().stats;
    // The command line's words (engine/pipeline.cpp), for the same situations.
    if (stop == MatrixStop::interrupted_choosing)
      throw InterruptedError("interrupted while choosing the candidate transfers; nothing was solved yet");
    throw InterruptedError(fmt::format("interrupted: {} of {} transfers available ({} solved now, {} from cache); {}",
                                       st.total - st.missing, st.total, st.solved, st.from_cache,
                                       store ? "they are cached. Rerun the same call to resume."
                                             : "no cache was given, so nothing was kept."));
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

Plan plan_tour(const Robot& robot, const std::vector<Eigen::Vector3d>& points, const Obstacles& obstacles,
               const PlanSettings& settings, Cache* cache) {
  return reporting_errors([&] {
    const auto t_start = std::chrono::steady_clock::now();
    JobPlan plan = job_plan(robot, obstacles, settings);
    place_points(points, settings, plan);
    check_tour(settings, plan);
    plan.ik = ik_selection(settings.ik);
    if (plan.model.dof() >= kPoseDof)
      tool_axes(settings, plan);
    else if (plan.model.dof() != kPositioningDof)
      throw InputError("argument", "robot",
                       fmt::format("robot '{}' has {} moving joints; tours over points plan for arms of {} joints (the "
                                   "tool point) or of {} or more (the tool pose); give configurations instead",
                                   plan.model.name, plan.model.dof(), kPositioningDof, kPoseDof));
    if (settings.start_home) {
      if (settings.start >= 0) throw InputError("argument", "start_home", "a tour starts at home or at `start`, not both");
      plan.start_home = true;
    }
    TourPlanner planner(plan);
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
    TourPlanner planner(plan, std::move(configs));
    return run_planner(planner, settings, cache, t_start);
  });
}

}  // namespace robotour::api
