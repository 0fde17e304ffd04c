#include "engine/pipeline.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

#include "engine/candidate_set.hpp"
#include "engine/configurations.hpp"
#include "engine/commands.hpp"
#include "engine/cli.hpp"
#include "engine/matrix_plan.hpp"
#include "engine/outputs.hpp"
#include "engine/refine_tour.hpp"
#include "engine/scheduler.hpp"
#include "engine/signals.hpp"
#include "engine/tour_gap_json.hpp"
#include "io/input_error.hpp"
#include "io/transfer_cache.hpp"
#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/ik.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/transfer/path_geometry.hpp"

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

}  // namespace

namespace {

// `start: home`: the home pose q = 0 joins as one more "point" (the last) where the tour starts.
void add_home_start(const JobPlan& plan, std::vector<Vec3>& points, std::vector<Configuration>& configs,
                    TourOptions& tour) {
  const int home = static_cast<int>(points.size());
  const JointVec zero = JointVec::Zero(plan.model.dof());
  const Vec3 tip = tip_position(plan.model, zero);
  const PathGeometry geometry(plan.model, plan.cell.planes, plan.cell.collision);  // the tip and, behind a tool, the flange
  for (std::size_t k = 0; k < plan.cell.planes.size(); ++k)
    if (geometry.plane_value(plan.cell.planes[k], zero, 0.0) > PathGeometry::kTolerance)
      throw InputError(plan.job_file, "task.start",
                       fmt::format("the home configuration q = 0 puts the tool (tip at ({:.3f}, {:.3f}, {:.3f})) on the "
                                   "forbidden side of obstacles[{}]; no transfer can start there",
                                   tip.x(), tip.y(), tip.z(), k));
  for (int j = 0; j < plan.model.dof(); ++j)
    if (plan.model.lower[j] > 0.0 || plan.model.upper[j] < 0.0)
      throw InputError(plan.job_file, "task.start", fmt::format("the home configuration q = 0 is outside joint {}'s limits", j + 1));
  points.push_back(tip);
  configs.push_back({home, "home", zero});
  tour.start_point = home;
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

}  // namespace

int run_job(const std::string& job_file, Stage stage, const RunOverrides& overrides, JobOutcome* outcome) {
  const auto t_start = std::chrono::steady_clock::now();
  const JobPlan plan = load_job_plan(job_file, overrides);
  if (outcome) outcome->out_dir = plan.out_dir;
  InterruptGuard guard;  // from here on, SIGINT/SIGTERM end the run with exit 4, never half-written
  const int threads = plan.threads > 0 ? plan.threads : tbb::info::default_concurrency();
  tbb::global_control pool_size(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));

  // 1. Configurations.
  const auto t_ik = std::chrono::steady_clock::now();
  int dropped_for_collision = 0;
  std::vector<Configuration> configs = compute_configurations(plan, &dropped_for_collision);
  std::vector<Vec3> points = plan.points;
  TourOptions tour = plan.tour;
  tour.velocity_limits = plan.model.velocity_limits;
  if (plan.start_home) add_home_start(plan, points, configs, tour);
  const double ik_s = seconds_since(t_ik);
  const MatrixPlan matrix_plan = plan_matrix(plan, configs, tour);  // the memory guard: before any transfer
  if (stage == Stage::validate) {
    print_validation(job_file, plan, configs, matrix_plan, dropped_for_collision);
    return kExitOk;
  }
  spdlog::info("{}", describe(matrix_plan, plan));

  // 2. Transfer matrix: every pair (dense) or the candidate pairs (sparse).
  if (stage != Stage::matrix) check_output_dir(plan.out_dir);
  std::optional<TransferCache> cache = open_cache(job_file, plan, stage);
  MatrixRunOptions options;
  options.cache = cache ? &*cache : nullptr;
  options.progress = overrides.progress;
  options.solve_missing = stage != Stage::sequence;
  options.threads = plan.threads;
  const auto t_matrix = std::chrono::steady_clock::now();
  CandidateSet candidates;
  MatrixOutcome matrix;
  if (matrix_plan.sparse) {
    candidates = choose_candidates(plan.model, plan.cell, plan.transfer, configs, points, plan.candidates,
                                   overrides.progress);
    if (candidates.interrupted) {
      std::cerr << "robotour: interrupted while choosing the candidate transfers; nothing was solved yet. Rerun the "
                   "same command.\n";
      clear_interrupt();
      return kExitInterrupted;
    }
    matrix.matrix = TransferMatrix::sparse(static_cast<int>(configs.size()), candidates.pairs);
    matrix.interrupted =
        !fill_transfer_matrix(plan.model, plan.cell, plan.transfer, configs, options, matrix.matrix, matrix.stats);
    matrix.seconds = seconds_since(t_matrix);
  } else {
    matrix = solve_transfer_matrix(plan.model, plan.cell, plan.transfer, configs, options);
  }
  const MatrixStats& st = matrix.stats;
  if (matrix.interrupted) {
    std::cerr << fmt::format("robotour: interrupted: {} of {} transfers available ({} solved now, {} from cache); {}\n",
                             st.total - st.missing, st.total, st.solved, st.from_cache,
                             cache ? "they are cached. Rerun the same command to resume."
                                   : "the cache is disabled, so nothing was kept.");
    clear_interrupt();
    return kExitInterrupted;
  }
  std::cout << fmt::format("transfers: {} total, {} solved, {} from cache, {} infeasible ({:.2f} s){}\n", st.total, st.solved,
                           st.from_cache, st.failed, matrix.seconds,
                           matrix_plan.sparse ? fmt::format(" [sparse: {} candidate pairs of {} configurations, "
                                                            "{:.2f} s choosing them]",
                                                            candidates.pairs.size(), configs.size(), candidates.seconds)
                                              : std::string());
  if (stage == Stage::matrix) return kExitOk;
  if (st.missing > 0)
    throw InputError(plan.cache_path, "", fmt::format("the cached matrix is incomplete ({} of {} transfers missing); "
                                                      "run `robotour matrix {}` first", st.missing, st.total, job_file));

  // 3. Tours, trajectory, outputs.
  RunRecord run;
  run.job = plan.name;
  run.robot = plan.model.name;
  run.model = plan.model;
  run.points = points;
  run.configs = configs;
  run.cell = plan.cell;
  run.dropped_for_collision = dropped_for_collision;
  run.closed = plan.tour.closed;
  run.threads = threads;
  run.seed = plan.ga.seed;
  run.matrix = std::move(matrix.matrix);
  run.stats = matrix.stats;
  run.candidates = matrix_plan.sparse ? plan.candidates : 0;
  // Sparse: a tour's transfer outside the candidate set is solved exactly here, then cached.
  // `sequence` only looks them up: it never writes the cache.
  double on_demand_s = 0;
  const SolveOnDemand on_demand = [&](TransferMatrix& m, const std::vector<ConfigPair>& pairs) {
    const auto t0 = std::chrono::steady_clock::now();
    m.add_pairs(pairs);
    MatrixRunOptions more = options;
    more.label = "on-demand transfers";
    const bool complete = fill_transfer_matrix(plan.model, plan.cell, plan.transfer, configs, more, m, run.stats);
    on_demand_s += seconds_since(t0);
    if (!complete)
      throw InterruptedError("interrupted while solving the transfers a tour needs outside the candidate set; " +
                             std::string(cache ? "the finished ones are cached: rerun the same command to resume."
                                               : "the cache is disabled (--cache none), so nothing was kept."));
    if (run.stats.missing > 0)
      throw InputError(plan.cache_path, "",
                       fmt::format("the tours need {} transfers outside the candidate set that the cache does not hold; "
                                   "`sequence` never solves: use `robotour run {}`", run.stats.missing, job_file));
  };
  run.tours = sequence_tours(points, configs, run.matrix, tour, plan.ga, plan.threads, on_demand);
  if (interrupt_requested())
    throw InterruptedError("interrupted during sequencing; no output was written. The transfer matrix is " +
                           std::string(cache ? "cached: rerun the same command to resume." : "not cached (--cache none)."));
  // ---- Tour refinement (engine/refine_tour.hpp; transfer.refine_grid, 0 = off) ----
  if (plan.refine_grid > 0) {
    refine_run_tours({plan, tour, cache ? &*cache : nullptr}, run);
    std::cout << describe(run.refinement, run.tours.min_time.total_time);
  }
  // ---- end of tour refinement ----
  run.trajectory_rate = plan.trajectory_rate;
  run.trajectory = sample_tour(run, plan.transfer, plan.trajectory_rate);
  run.min_distance_motion = sample_baseline_motion(run, run.tours.min_distance, plan.transfer, plan.trajectory_rate);
  run.min_angle_motion = sample_baseline_motion(run, run.tours.min_angle, plan.transfer, plan.trajectory_rate);
  run.transfer = plan.transfer;
  run.exports = plan.exports;
  run.export_rate = plan.export_rate;
  run.timing = {ik_s, matrix.seconds, run.tours.seconds - on_demand_s, seconds_since(t_start)};
  run.timing.candidates_s = candidates.seconds;
  run.timing.on_demand_s = on_demand_s;
  print_tours(plan, run.tours);
  write_outputs(plan.out_dir, run, true);
  std::cout << "results: " << plan.out_dir << " (summary.json, trajectory.csv, results.h5, report.md)\n";
  return kExitOk;
}

}  // namespace robotour
