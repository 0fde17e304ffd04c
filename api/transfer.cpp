// solve_transfer and Transfer::sample: one pair through the engine's TransferSolver, exactly as
// `robotour transfer` solves it.
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "api/api_internal.hpp"
#include "api/plan_settings.hpp"
#include "engine/pipeline/run_outcome.hpp"
#include "io/input_error.hpp"
#include "solvers/transfer/trajectory_sampler.hpp"
#include "solvers/transfer/transfer_fields.hpp"
#include "solvers/transfer/transfer_refiner.hpp"
#include "solvers/transfer/transfer_solver.hpp"

namespace robotour::api {

robotour::TransferSettings engine_settings(const TransferSettings& s) {
  robotour::TransferSettings out;  // the command line's defaults
  if (s.grid) out.grid = *s.grid;
  if (s.optimize_path) out.optimize_path = *s.optimize_path;
  if (s.starts) out.starts = *s.starts;
  if (s.check_factor) out.check_factor = *s.check_factor;
  if (s.tolerance) out.tolerance = *s.tolerance;
  if (s.max_iterations) out.max_iterations = *s.max_iterations;
  if (s.optimizer) {
    try {
      out.optimizer = path_optimizer_from_string(*s.optimizer);
    } catch (const std::invalid_argument& e) {
      throw InputError("argument", "optimizer", e.what());  // the job file's words
    }
  }
  if (s.start_tolerance) out.start_tolerance = *s.start_tolerance;
  if (s.same_basin_distance) out.same_basin_distance = *s.same_basin_distance;
  // Each value within its field table's bounds, as a job file's transfer: keys (io/job_file.hpp,
  // transfer_setting_problem): one rule for solve_transfer, solve_matrix and plan_tour.
  for_each_setting_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    const T value = out.*field.member;
    if constexpr (std::is_same_v<T, int>)
      check_argument(transfer_setting_problem(field, value, argument_text(static_cast<long long>(value))), field.name);
    else if constexpr (std::is_same_v<T, double>)
      check_argument(transfer_setting_problem(field, value, argument_text(value)), field.name);
  });
  return out;
}

Transfer transfer_of(const RobotModel& model, const robotour::TransferSettings& settings, const Eigen::VectorXd& qa,
                     const Eigen::VectorXd& qb, const TransferResult& r) {
  auto context = std::make_shared<Transfer::Context>();
  context->model = model;
  context->settings = settings;
  context->result = r;
  Transfer t;
  t.time = r.time;
  t.straight_time = r.straight_time;
  t.slopes = r.slopes;  // Eigen copies between capacities: the public type has no size cap
  t.via = r.via;
  t.via_slopes = r.via_slopes;
  t.status = to_string(r.status);
  t.message = r.message;
  t.iterations = r.iterations;
  t.evaluations = r.evaluations;
  t.solve_seconds = r.solve_seconds;
  t.path_length = r.path_length;
  t.angular_travel = r.angular_travel;
  t.alpha = r.alpha;
  t.max_torque_ratio = r.max_torque_ratio;
  t.max_velocity_ratio = r.max_velocity_ratio;
  t.grid = settings.grid;
  t.check_factor = settings.check_factor;
  t.qa = qa;
  t.qb = qb;
  t.context = std::move(context);
  return t;
}

Transfer solve_transfer(const Robot& robot, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb,
                        const Obstacles& obstacles, const TransferSettings& settings, const RefineSettings& refine) {
  return reporting_errors([&] {
    const RobotModel& model = robot.impl().model;
    check_configuration(model, qa, "qa");
    check_configuration(model, qb, "qb");
    const CellModel& cell = cell_for(model, obstacles);
    const robotour::TransferSettings engine = engine_settings(settings);
    // The job file's rules for transfer.refine_grid and transfer.refine_knots (io/job_file.hpp).
    check_argument(refine_grid_problem(refine.grid, engine.grid, "grid", argument_text(static_cast<long long>(refine.grid))),
                   "refine_grid");
    check_argument(refine_knots_problem(refine.knots, refine.grid, cell.checks_collision(), "refine_grid",
                                        argument_text(static_cast<long long>(refine.knots))),
                   "refine_knots");
    // The solver checks the remaining ranges (starts, tolerances) and throws invalid_argument.
    std::optional<TransferSolver> solver;
    try {
      solver.emplace(model, cell.planes, engine, cell.collision);
    } catch (const std::invalid_argument& e) {
      throw InputError("argument", "settings", e.what());
    }
    const TransferResult r = solver->solve(qa, qb);
    Transfer out = transfer_of(model, engine, qa, qb, r);
    if (refine.grid != 0) {  // as `robotour transfer --refine-grid --refine-knots` (engine/cli/cmd_transfer.cpp)
      const RefinedTransfer refined =
          TransferRefiner(model, cell.planes, engine, refine.grid, cell.collision, refine.knots).refine(qa, qb, r);
      Transfer t = transfer_of(model, settings_of(refined, engine), qa, qb, refined.result);
      t.interior_knots = refined.interior_knots;
      t.kept = refined.refined;
      out.refined = std::make_shared<const Transfer>(std::move(t));
    }
    return out;
  });
}

void check_rate(double rate_hz) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz))
    throw InputError("argument", "rate", fmt::format("expected a positive sample rate in Hz, got {}", rate_hz));
}

Trajectory trajectory_of(const std::vector<TrajectorySample>& samples, int dof) {
  const auto n = static_cast<Eigen::Index>(samples.size());
  Trajectory out;
  out.t.resize(n);
  out.q.resize(n, dof);
  out.qd.resize(n, dof);
  out.qdd.resize(n, dof);
  out.tau.resize(n, dof);
  out.tip.resize(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const TrajectorySample& s = samples[static_cast<std::size_t>(i)];
    out.t[i] = s.t;
    out.q.row(i) = s.q.transpose();
    out.qd.row(i) = s.qd.transpose();
    out.qdd.row(i) = s.qdd.transpose();
    out.tau.row(i) = s.tau.transpose();
    out.tip.row(i) = s.tip.transpose();
  }
  return out;
}

Trajectory Transfer::sample(double rate_hz) const {
  return reporting_errors([&] {
    if (!context) throw InputError("argument", "transfer", "this transfer was not made by solve_transfer");
    check_rate(rate_hz);
    if (!feasible()) throw InfeasibleError("the transfer is infeasible (" + message + "); it has no trajectory to sample");
    const RobotModel& model = context->model;
    const std::vector<TrajectorySample> samples = sample_transfer(model, qa, qb, context->result, context->settings, rate_hz);
    return trajectory_of(samples, model.dof());
  });
}

}  // namespace robotour::api
