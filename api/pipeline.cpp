// The batch pipeline, a layer over the library API: the job file read into the API's values (a
// Robot, the task points, Obstacles, PlanSettings), the engine's plan built from them by
// plan_tour's own points_plan (api/plan_tour.cpp), then TourPlanner's stages with the console
// lines between them and the outputs after them.
#include "api/pipeline.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

#include "api/api_internal.hpp"
#include "api/run_scope.hpp"
#include "engine/output/outputs.hpp"
#include "engine/output/tour_gap_json.hpp"
#include "engine/pipeline/signals.hpp"
#include "engine/pipeline/tour_planner.hpp"
#include "io/cell_from_job.hpp"
#include "io/input_error.hpp"
#include "io/job_file.hpp"
#include "io/trajectory_export.hpp"
#include "io/transfer_cache.hpp"
#include "solvers/robot/pose_ik.hpp"
#include "solvers/tour/ga/ga_fields.hpp"

namespace robotour {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void print_tour_line(const JobPlan& plan, const MethodTour& t) {
  std::string order;  // the paper's way: 1-based, a closed tour back to its first point
  for (int p : t.order) order += fmt::format("{}{}", order.empty() ? "" : "-", p + 1);
  if (plan.tour.closed && !t.order.empty()) order += fmt::format("-{}", t.order.front() + 1);
  std::cout << fmt::format("  {:<13} {:>9.4f} s  {:>8.3f} m  {:>8.3f} rad  {}\n", t.method, t.total_time, t.path_length,
                           t.angular_travel, order);
}


// Task points plus the home start, if any (the home configuration's point index is the last).
std::size_t points_with_home(const JobPlan& plan) { return plan.points.size() + (plan.start_home ? 1 : 0); }

// What `robotour validate` prints: the effective job, the robot as used, the configurations.
void print_validation(const std::string& job_file, const JobPlan& plan, const std::vector<Configuration>& configs,
                      const MatrixPlan& matrix, int dropped_for_collision) {
  std::cout << "# " << job_file << ": valid\n" << plan.effective_config;
  const RobotModel& m = plan.model;
  std::cout << fmt::format("# robot {} as used (preset/URDF values with the job's overrides):\n", m.name);
  for (int j = 0; j < m.dof(); ++j)
    std::cout << fmt::format("#   joint {} {:<9} |tau| <= {:g} N·m, |qd| <= {:g} rad/s, q in [{:.4f}, {:.4f}] rad\n", j + 1,
                             m.joints[j].name, m.torque_limits[j], m.velocity_limits[j], m.lower[j], m.upper[j]);
  if (matrix.sparse)
    std::cout << fmt::format("# {} points, {} configurations\n", plan.points.size(), configs.size());
  else
    std::cout << fmt::format("# {} points, {} configurations, {} directed transfers to solve\n", plan.points.size(),
                             configs.size(), matrix.directed_pairs);
  std::cout << "# " << describe(matrix, plan) << "\n";
  if (!plan.normals.empty())
    std::cout << fmt::format("# tool: approach axis -n at every point, {} sampled rotation(s) about it (task.tool_rotation)\n",
                             plan.tool_angles_deg.size());
  if (plan.cell.checks_collision()) {
    const CollisionModel& c = *plan.cell.collision;
    std::cout << fmt::format("# robot cell: {} solid obstacle(s), {} link shape(s), clearance {:g} m, self-collision {}; "
                             "{} pair(s) checked on every transfer; {} configuration(s) dropped for collision at their "
                             "task pose\n",
                             c.cell().obstacles.size(), c.link_count(), c.cell().settings.clearance,
                             c.cell().settings.self ? "on" : "off", c.pairs().size(), dropped_for_collision);
  }
  std::vector<std::size_t> per_point(points_with_home(plan), 0);
  for (const Configuration& c : configs) ++per_point[static_cast<std::size_t>(c.point)];
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    const std::string normal = plan.normals.empty() ? std::string()
                                                    : fmt::format(", normal ({:+.6f}, {:+.6f}, {:+.6f})", plan.normals[i].x(),
                                                                  plan.normals[i].y(), plan.normals[i].z());
    std::cout << fmt::format("#   P{}{}: {} configuration(s)\n", i + 1, normal, per_point[i]);
  }
  for (const Configuration& c : configs) {
    std::cout << fmt::format("#   P{} {:<10} q = ({:+.6f}) rad\n", c.point + 1, c.branch, fmt::join(c.q, ", "));
  }
  if (!plan.moved_onto_planes.empty()) {
    std::cout << fmt::format("# {} point(s) lay within task.plane_tolerance = {:g} m of an obstacle plane and were projected "
                             "onto it (distance > 0: beyond the plane):\n",
                             plan.moved_onto_planes.size(), plan.plane_tolerance);
    for (const PlaneOffset& m : plan.moved_onto_planes)
      std::cout << fmt::format("#   P{} {:+.3e} m from obstacles[{}]\n", m.point + 1, m.distance, m.plane);
  }
}

// The job's cache, or none. `sequence` only reads: it never creates, appends to or compacts one.
std::optional<TransferCache> open_cache(const std::string& job_file, const JobPlan& plan, Stage stage) {
  if (plan.cache_path.empty()) {
    if (stage == Stage::sequence)
      throw InputError(job_file, "output.cache", "`sequence` needs the cache filled by `robotour matrix`, but the cache is disabled");
    return std::nullopt;
  }
  if (std::filesystem::is_directory(plan.cache_path))
    throw InputError(plan.cache_path, "output.cache", "is a directory; expected the path of a cache file (or none)");
  if (stage == Stage::sequence && !std::filesystem::exists(plan.cache_path))
    throw InputError(plan.cache_path, "", fmt::format("no transfer cache here; run `robotour matrix {}` first", job_file));
  std::optional<TransferCache> cache(stage == Stage::sequence ? TransferCache::open_read_only(plan.cache_path)
                                                              : TransferCache::open(plan.cache_path));
  for (const std::string& w : cache->warnings()) spdlog::warn("cache {}: {}", plan.cache_path, w);
  return cache;
}

void print_tours(const JobPlan& plan, const SequencingOutcome& tours) {
  std::cout << fmt::format("tours ({} points, {} tour):\n", plan.points.size(), plan.tour.closed ? "closed" : "open");
  for (const MethodTour* t : {&tours.min_time, &tours.min_distance, &tours.min_angle}) print_tour_line(plan, *t);
  const auto pct = [&](double base) {
    return std::isfinite(base) && base > 0 ? fmt::format("{:.2f} % faster", 100.0 * (base - tours.min_time.total_time) / base)
                                           : std::string("infinitely faster (the baseline uses an infeasible transfer)");
  };
  std::cout << fmt::format("min_time is {} than min_distance and {} than min_angle (GA: {} generations, stopped by {}); {}\n",
                           pct(tours.min_distance.total_time), pct(tours.min_angle.total_time), tours.ga.generations,
                           tours.ga.stop_reason, tour_gap_text(tours.gap, " s"));
}


// A job file's task:, transfer: and sequence: keys as plan_tour's settings, every one given (the
// job file's defaults filled in), so that the plan built from them is the job's.
api::PlanSettings plan_settings_of(const JobConfig& job, const RunOverrides& overrides) {
  api::PlanSettings s;
  s.name = job.name;
  const TransferSettings& t = job.transfer;
  s.transfer.grid = t.grid;
  s.transfer.optimize_path = t.optimize_path;
  s.transfer.starts = t.starts;
  s.transfer.check_factor = t.check_factor;
  s.transfer.tolerance = t.tolerance;
  s.transfer.max_iterations = t.max_iterations;
  s.transfer.optimizer = to_string(t.optimizer);
  s.transfer.start_tolerance = t.start_tolerance;
  s.transfer.same_basin_distance = t.same_basin_distance;
  s.refine_grid = job.refine_grid;
  s.refine_knots = job.refine_knots;
  const TaskConfig& task = job.task;
  s.closed = task.tour == TourKind::closed;
  if (task.start.kind == TourStart::Kind::point) s.start = task.start.point;
  s.start_home = task.start.kind == TourStart::Kind::home;
  s.ik = task.ik.all ? std::vector<std::string>{"all"} : task.ik.branches;
  s.normals.assign(task.normals.begin(), task.normals.end());
  if (task.normal) s.normal = *task.normal;
  if (!task.tool_rotation.angles_deg.empty()) {
    s.tool_rotation_deg = task.tool_rotation.angles_deg;
  } else {
    s.tool_rotation_step_deg = task.tool_rotation.step_deg;
    s.tool_rotation_min_deg = task.tool_rotation.min_deg;
    s.tool_rotation_max_deg = task.tool_rotation.max_deg;
  }
  s.standoff_m = task.standoff_m;
  s.plane_tolerance = task.plane_tolerance;
  const SequenceConfig& q = job.sequence;
  s.matrix = to_string(q.matrix);
  s.candidates = q.candidates;
  // The GA's fields of scope job (solvers/tour/ga/ga_fields.hpp), the ones a job sets; every
  // value type converts to GaValue exactly (int: long long), so the job's settings reach the GA
  // bit for bit.
  for_each_ga_setting_field([&](const auto& field) {
    if (field.scope == GaSettingScope::job) s.ga[field.name] = q.ga.*field.member;
  });
  s.threads = overrides.threads.value_or(0);
  s.handle_signals = true;  // Ctrl-C ends the GA at its next epoch (then exit 4)
  return s;
}

}  // namespace

// The job's plan: its values through the API's points_plan, then the job's outputs and cache.
JobPlan load_job_plan(const std::string& job_file, const RunOverrides& overrides) {
  JobConfig job = parse_job_file(job_file);
  if (overrides.out_dir) job.output.dir = *overrides.out_dir;
  if (overrides.cache) job.output.cache = *overrides.cache == "none" ? std::string() : *overrides.cache;
  if (overrides.seed) job.sequence.ga.seed = *overrides.seed;
  const api::Robot robot = api::robot_of_job(job);
  auto cell = std::make_shared<api::Obstacles::Impl>();
  cell->cell = cell_model_from_job(job, robot.impl().model);
  const api::Obstacles obstacles(std::move(cell));
  JobPlan plan = api::points_plan(robot, job.task.points, obstacles, plan_settings_of(job, overrides),
                                  api::PlanSource{job.job_file});
  set_job_outputs(job, plan);
  return plan;
}

int run_job(const std::string& job_file, Stage stage, const RunOverrides& overrides, Caller caller, JobOutcome* outcome) {
  const auto t_start = std::chrono::steady_clock::now();
  const JobPlan plan = load_job_plan(job_file, overrides);
  if (outcome) outcome->out_dir = plan.out_dir;
  // From here on, SIGINT/SIGTERM end the run with exit 4, never half-written.
  const api::RunScope scope(plan.threads, true);

  // 1. Configurations and the dense/sparse choice (the memory guard: before any transfer).
  TourPlanner planner(plan, caller);
  if (stage == Stage::validate) {
    print_validation(job_file, plan, planner.configurations(), planner.matrix_plan(), planner.dropped_for_collision());
    return kExitOk;
  }
  spdlog::info("{}", describe(planner.matrix_plan(), plan));

  // 2. Transfer matrix: every pair (dense) or the candidate pairs (sparse).
  if (stage != Stage::matrix) check_output_dir(plan.out_dir);
  std::optional<TransferCache> cache = open_cache(job_file, plan, stage);
  const MatrixStop stop = planner.solve_matrix(cache ? &*cache : nullptr, overrides.progress, stage != Stage::sequence);
  const MatrixOutcome& matrix = planner.matrix();
  const MatrixStats& st = matrix.stats;
  if (stop != MatrixStop::complete) {
    std::cerr << "robotour: " << matrix_interruption(stop, st, cache.has_value(), caller) << "\n";
    clear_interrupt();
    return kExitInterrupted;
  }
  const CandidateSet& candidates = planner.candidates();
  std::cout << fmt::format("transfers: {} total, {} solved, {} from cache, {} infeasible ({:.2f} s){}\n", st.total, st.solved,
                           st.from_cache, st.failed, matrix.seconds,
                           planner.matrix_plan().sparse ? fmt::format(" [sparse: {} candidate pairs of {} configurations, "
                                                                      "{:.2f} s choosing them]",
                                                                      candidates.pairs.size(), planner.configurations().size(),
                                                                      candidates.seconds)
                                                        : std::string());
  if (stage == Stage::matrix) return kExitOk;

  // 3. Tours (refined when the job asks), trajectory, outputs.
  planner.sequence(job_file);
  RunRecord run = planner.take_record();
  if (plan.refine_grid > 0) std::cout << describe(run.refinement, run.tours.min_time.total_time);
  run.trajectory_rate = plan.trajectory_rate;
  run.trajectory = sample_tour(run, plan.transfer, plan.trajectory_rate);
  run.min_distance_motion = sample_baseline_motion(run, run.tours.min_distance, plan.transfer, plan.trajectory_rate);
  run.min_angle_motion = sample_baseline_motion(run, run.tours.min_angle, plan.transfer, plan.trajectory_rate);
  run.exports = plan.exports;
  run.export_rate = plan.export_rate;
  run.timing.total_s = seconds_since(t_start);
  print_tours(plan, run.tours);
  write_outputs(plan.out_dir, run, true, caller);
  std::cout << "results: " << plan.out_dir << " (summary.json, trajectory.csv, results.h5, report.md)\n";
  return kExitOk;
}

}  // namespace robotour
