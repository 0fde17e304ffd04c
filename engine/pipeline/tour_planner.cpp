#include "engine/pipeline/tour_planner.hpp"

#include <fmt/format.h>
#include <tbb/info.h>

#include <chrono>
#include <limits>
#include <memory>
#include <mutex>

#include "engine/pipeline/configurations.hpp"
#include "engine/pipeline/refine_tour.hpp"
#include "engine/pipeline/signals.hpp"
#include "io/input_error.hpp"
#include "io/transfer_cache.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/transfer/path_geometry.hpp"

namespace robotour {

namespace {

// The arm's certified acceleration map, built once per robot in a process. It is a function of
// the model alone (its fingerprint covers the geometry, the inertias, the limits and the
// friction), and building it costs a three-axis arm about 1.5 s, more than sequencing a small
// sparse job: a library caller planning job after job for one robot, and the tests, pay it once.
// Only the last robot's map is kept, so that a process planning many robots holds one map.
std::shared_ptr<const AccelerationMap> acceleration_map_of(const RobotModel& model) {
  static std::mutex mutex;
  static std::string fingerprint;
  static std::shared_ptr<const AccelerationMap> map;
  const std::lock_guard lock(mutex);
  std::string key = model.fingerprint();
  if (!map || key != fingerprint) {
    map = std::make_shared<const AccelerationMap>(model);
    fingerprint = std::move(key);
  }
  return map;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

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

}  // namespace

std::string matrix_interruption(MatrixStop stop, const MatrixStats& st, bool cached, Caller caller) {
  if (stop == MatrixStop::interrupted_choosing)
    return fmt::format("interrupted while choosing the candidate transfers; nothing was solved yet. Rerun {}.",
                       rerun_what(caller));
  return fmt::format("interrupted: {} of {} transfers available ({} solved now, {} from cache); {}", st.total - st.missing,
                     st.total, st.solved, st.from_cache,
                     cached ? fmt::format("they are cached. Rerun {} to resume.", rerun_what(caller))
                            : std::string("the cache is disabled, so nothing was kept."));
}

InterruptedError TourPlanner::interrupted_solving(const std::string& what) const {
  return InterruptedError("interrupted while solving " + what + "; " +
                          (cache_ ? fmt::format("the finished ones are cached: rerun {} to resume.", rerun_what(caller_))
                                  : std::string("the cache is disabled, so nothing was kept.")));
}

TourPlanner::TourPlanner(const JobPlan& plan, Caller caller) : plan_(plan), caller_(caller), tour_(plan.tour) {
  const auto t_ik = std::chrono::steady_clock::now();
  run_.configs = compute_configurations(plan, &run_.dropped_for_collision);
  run_.points = plan.points;
  tour_.velocity_limits = plan.model.velocity_limits;
  if (plan.start_home) add_home_start(plan, run_.points, run_.configs, tour_);
  run_.timing.ik_s = seconds_since(t_ik);
  plan_matrix_and_record();
}

TourPlanner::TourPlanner(const JobPlan& plan, std::vector<Configuration> configs, Caller caller)
    : plan_(plan), caller_(caller), tour_(plan.tour) {
  run_.configs = std::move(configs);
  run_.points = plan.points;
  tour_.velocity_limits = plan.model.velocity_limits;
  plan_matrix_and_record();
}

void TourPlanner::plan_matrix_and_record() {
  const JobPlan& plan = plan_;
  matrix_plan_ = plan_matrix(plan, run_.configs, tour_);
  run_.job = plan.name;
  run_.robot = plan.model.name;
  run_.model = plan.model;
  run_.cell = plan.cell;
  run_.closed = plan.tour.closed;
  run_.threads = plan.threads > 0 ? plan.threads : tbb::info::default_concurrency();
  run_.seed = plan.ga.seed;
  run_.transfer = plan.transfer;
  run_.candidates = matrix_plan_.sparse ? plan.candidates : 0;
}

MatrixStop TourPlanner::solve_matrix(TransferCache* cache, ProgressMode progress, bool solve_missing) {
  cache_ = cache;
  options_.cache = cache;
  options_.progress = progress;
  options_.solve_missing = solve_missing;
  options_.threads = plan_.threads;
  const std::vector<Configuration>& configs = run_.configs;
  const auto t_matrix = std::chrono::steady_clock::now();
  if (matrix_plan_.sparse) {
    candidates_ = choose_candidates(plan_.model, plan_.cell, plan_.transfer, configs, run_.points, plan_.candidates, progress);
    if (candidates_.interrupted) return MatrixStop::interrupted_choosing;
    matrix_.matrix = TransferMatrix::sparse(static_cast<int>(configs.size()), candidates_.pairs);
    matrix_.interrupted =
        !fill_transfer_matrix(plan_.model, plan_.cell, plan_.transfer, configs, options_, matrix_.matrix, matrix_.stats);
    matrix_.seconds = seconds_since(t_matrix);
  } else {
    matrix_ = solve_transfer_matrix(plan_.model, plan_.cell, plan_.transfer, configs, options_);
  }
  run_.timing.matrix_s = matrix_.seconds;
  run_.timing.candidates_s = candidates_.seconds;
  return matrix_.interrupted ? MatrixStop::interrupted_solving : MatrixStop::complete;
}

void TourPlanner::sequence(const std::string& job_file) {
  const MatrixStats& st = matrix_.stats;
  if (st.missing > 0)
    throw InputError(plan_.cache_path, "", fmt::format("the cached matrix is incomplete ({} of {} transfers missing); "
                                                       "run `robotour matrix {}` first", st.missing, st.total, job_file));
  run_.matrix = std::move(matrix_.matrix);
  run_.stats = matrix_.stats;
  // Sparse: a tour's transfer outside the candidate set is solved exactly here, then cached.
  // `sequence` only looks them up: it never writes the cache.
  double on_demand_s = 0;
  const SolveOnDemand on_demand = [&](TransferMatrix& m, const std::vector<ConfigPair>& pairs) {
    const auto t0 = std::chrono::steady_clock::now();
    m.add_pairs(pairs);
    MatrixRunOptions more = options_;
    more.label = "on-demand transfers";
    const bool complete = fill_transfer_matrix(plan_.model, plan_.cell, plan_.transfer, run_.configs, more, m, run_.stats);
    on_demand_s += seconds_since(t0);
    if (!complete)
      throw interrupted_solving("the transfers a tour needs outside the candidate set");
    if (run_.stats.missing > 0)
      throw InputError(plan_.cache_path, "",
                       fmt::format("the tours need {} transfers outside the candidate set that the cache does not hold; "
                                   "`sequence` never solves: use `robotour run {}`", run_.stats.missing, job_file));
  };
  // The sparse sequencers' lower bound prices the pairs they do not hold from the arm's certified
  // accelerations; a dense matrix holds every pair and does not need them.
  if (matrix_plan_.sparse && !tour_.acceleration) tour_.acceleration = acceleration_map_of(plan_.model);
  // The pairs the bound's 1-trees take outside the matrix: solved (or looked up, for `sequence`)
  // like on-demand pairs and cached, but kept out of the matrix, so the GA's problem is the same.
  if (matrix_plan_.sparse)
    tour_.exact_times = [this](const std::vector<ConfigPair>& pairs) {
      TransferMatrix priced = TransferMatrix::sparse(static_cast<int>(run_.configs.size()), pairs);
      MatrixRunOptions more = options_;
      more.label = "lower-bound transfers";
      MatrixStats stats;
      if (!fill_transfer_matrix(plan_.model, plan_.cell, plan_.transfer, run_.configs, more, priced, stats))
        throw interrupted_solving("the transfers of the lower bound");
      std::vector<double> times;
      times.reserve(pairs.size());
      for (const auto& [a, b] : pairs) {
        const std::size_t s = priced.index(a, b);
        const bool known = priced.solved[s] && is_feasible(priced.results[s].status);
        times.push_back(known ? priced.results[s].time : std::numeric_limits<double>::quiet_NaN());
      }
      return times;
    };
  run_.tours = sequence_tours(run_.points, run_.configs, run_.matrix, tour_, plan_.ga, plan_.threads, on_demand);
  if (interrupt_requested())
    throw InterruptedError("interrupted during sequencing; no output was written. The transfer matrix is " +
                           (cache_ ? fmt::format("cached: rerun {} to resume.", rerun_what(caller_))
                                   : std::string("not cached (the cache is disabled).")));
  if (plan_.refine_grid > 0) refine_run_tours({plan_, tour_, cache_, caller_}, run_);
  run_.timing.sequence_s = run_.tours.seconds - on_demand_s;
  run_.timing.on_demand_s = on_demand_s;
}

}  // namespace robotour
