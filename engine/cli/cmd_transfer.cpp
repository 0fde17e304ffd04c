// `robotour transfer`: solve one pair and print its figures (human-readable or one JSON object).
// Two forms: JOB.yaml --from P[:BRANCH] --to P[:BRANCH] (the job's robot, obstacles and settings),
// or --robot PRESET | --urdf FILE --joints J1,... with --qa A,B,C,... --qb A,B,C,... (one angle per
// joint; no obstacles, default settings).
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "engine/cli/cli.hpp"
#include "engine/cli/cli_numbers.hpp"
#include "engine/cli/cli_robot.hpp"
#include "engine/cli/commands.hpp"
#include "engine/cli/transfer_from_job.hpp"
#include "io/collocation_json.hpp"
#include "io/input_error.hpp"
#include "io/job_file.hpp"
#include "io/transfer_json.hpp"
#include "solvers/transfer/collocation/collocation_solver.hpp"
#include "solvers/transfer/transfer_fields.hpp"
#include "solvers/transfer/transfer_refiner.hpp"
#include "solvers/transfer/transfer_solver.hpp"

namespace robotour {

namespace {

struct TransferOptions {
  std::string job, from, to;  // job-file form
  CliRobot robot;             // robot form: a preset or a URDF chain
  std::string qa, qb;
  int grid = 0;               // 0: the job's (or the default) grid
  bool straight_only = false;
  std::string optimizer;      // empty: the job's (or the default) optimiser
  bool json = false;
  std::string method = "hermite";  // hermite, or collocation: the free-path reference as well
  int knots = 0;                   // 0: CollocationSettings' intervals
  int refine_grid = 0;             // > grid: the chosen path re-timed on this grid as well (0: the job's)
  std::optional<int> refine_knots;  // the richer path's interior knots (unset: the job's, else 0)
};

// The free-path reference of the pair, warm-started from the Hermite result `r`.
CollocationResult reference_of(const RobotModel& model, const std::vector<PlaneObstacle>& obstacles,
                               TransferSolver& solver, const JointVec& qa, const JointVec& qb, const TransferResult& r,
                               const CollocationSettings& settings) {
  if (r.status == TransferStatus::degenerate || !std::isfinite(r.time))
    throw InfeasibleError("collocation needs a feasible Hermite transfer between two different configurations");
  const HermitePath path(qa, qb, r.slopes);
  const PathGeometry geometry(model, obstacles);
  return solve_collocation(model, geometry,
                           warm_start_from_profile(model, path, solver.verify(qa, qb, r.slopes), settings.intervals),
                           settings);
}

int run_transfer(const TransferOptions& opts) {
  RobotModel model;
  CellModel cell;
  TransferSettings settings;
  JointVec qa, qb;
  int refine_grid = opts.refine_grid;  // a job that refines its tours reports the refined transfer too
  int refine_knots = 0;
  const bool robot_form = robot_given(opts.robot) || !opts.qa.empty() || !opts.qb.empty();
  if (!opts.job.empty()) {
    if (robot_form)
      throw InputError("command line", "transfer",
                       "give either JOB.yaml --from/--to or --robot (or --urdf)/--qa/--qb, not both");
    if (opts.from.empty() || opts.to.empty())
      throw InputError("command line", "--from/--to", "the job-file form needs --from P[:BRANCH] and --to P[:BRANCH]");
    JobTransfer t = resolve_job_transfer(opts.job, opts.from, opts.to);
    model = std::move(t.model);
    cell = std::move(t.cell);
    settings = t.settings;
    qa = t.qa;
    qb = t.qb;
    if (refine_grid == 0) refine_grid = t.refine_grid;
    refine_knots = t.refine_knots;
  } else {
    if (!robot_given(opts.robot) || opts.qa.empty() || opts.qb.empty())
      throw InputError("command line", "transfer",
                       "give either JOB.yaml --from P[:BRANCH] --to P[:BRANCH], or --robot PRESET (or --urdf FILE "
                       "--joints J1,...) --qa A,B,C --qb A,B,C");
    model = cli_robot_model(opts.robot, "transfer");
    qa = parse_configuration(opts.qa, "--qa", model);
    qb = parse_configuration(opts.qb, "--qb", model);
  }
  if (opts.grid != 0) {  // 0: the job's grid; any other by the job file's rule for transfer.grid
    for_each_setting_field([&](const auto& field) {
      if constexpr (std::is_same_v<typename std::decay_t<decltype(field)>::type, int>)
        if (field.member == &TransferSettings::grid) {
          const std::string problem = transfer_setting_problem(field, opts.grid, std::to_string(opts.grid));
          if (!problem.empty()) throw InputError("command line", "--grid", problem);
        }
    });
    settings.grid = opts.grid;
  }
  if (opts.straight_only) settings.optimize_path = false;
  if (!opts.optimizer.empty()) settings.optimizer = path_optimizer_from_string(opts.optimizer);  // CLI11 checked it
  CollocationSettings reference_settings;
  if (opts.knots != 0) {
    if (opts.knots < 2) throw InputError("command line", "--knots", "must be an integer >= 2");
    reference_settings.intervals = opts.knots;
  }
  TransferSolver solver(model, cell.planes, settings, cell.collision);
  const TransferResult r = solver.solve(qa, qb);
  if (refine_grid != 0 && refine_grid <= settings.grid)
    throw InputError("command line", opts.refine_grid != 0 ? "--refine-grid" : "--grid",
                     "the refine grid (" + std::to_string(refine_grid) +
                         (opts.refine_grid != 0 ? "" : ", the job's transfer.refine_grid") +
                         ") must be above the transfer grid (" + std::to_string(settings.grid) + ")");
  if (opts.refine_knots) refine_knots = *opts.refine_knots;
  // The job file's rule for transfer.refine_knots (io/job_file.hpp), as the library's solve_transfer.
  const bool jobs_grid = opts.refine_grid == 0 && refine_grid != 0;
  const std::string knots_problem =
      refine_knots_problem(refine_knots, refine_grid, cell.checks_collision(),
                           jobs_grid ? "the job's transfer.refine_grid" : "--refine-grid", std::to_string(refine_knots));
  if (!knots_problem.empty()) throw InputError("command line", "--refine-knots", knots_problem);
  const bool refine = refine_grid != 0;
  const RefinedTransfer refined =
      refine ? TransferRefiner(model, cell.planes, settings, refine_grid, cell.collision, refine_knots).refine(qa, qb, r)
             : RefinedTransfer{};
  const bool reference = opts.method == "collocation";
  // The free path is checked against the planes only; a robot cell's solids would need the
  // whole-arm check at every knot, which the reference does not have.
  if (reference && cell.checks_collision())
    throw InputError("command line", "--method", "the collocation reference handles obstacle planes, not a robot cell's "
                                                 "solid obstacles or self-collision");
  const CollocationResult c =
      reference ? reference_of(model, cell.planes, solver, qa, qb, r, reference_settings) : CollocationResult{};

  if (opts.json) {
    // The pair, then every TransferResult field and every setting used (the field tables).
    nlohmann::json j = {{"robot", model.name},
                        {"qa", std::vector<double>(qa.data(), qa.data() + qa.size())},
                        {"qb", std::vector<double>(qb.data(), qb.data() + qb.size())}};
    j.update(transfer_result_json(r));
    j.update(transfer_settings_json(settings));
    if (refine) j["refined"] = refined_transfer_json(refined, r.time);
    if (reference) j["collocation"] = collocation_json(c, reference_settings, r.time);
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "robot " << model.name << ", grid " << settings.grid << " (checked at " << settings.grid * settings.check_factor
              << "), optimizer " << to_string(settings.optimizer) << "\n"
              << "status          " << to_string(r.status) << (r.message.empty() ? "" : " — " + r.message) << "\n"
              << "time            " << r.time << " s\n"
              << "straight time   " << r.straight_time << " s\n";
    if (std::isfinite(r.time) && std::isfinite(r.straight_time) && r.straight_time > 0.0)
      std::cout << "gain            " << 100.0 * (1.0 - r.time / r.straight_time) << " %\n";
    const int dof = static_cast<int>(r.slopes.size()) / 2;
    const auto print_values = [](const char* label, const auto& v, int first, int count) {
      std::cout << label;
      for (int j = 0; j < count; ++j) std::cout << (j ? ", " : "") << v[first + j];
      std::cout << "\n";
    };
    print_values(r.has_detour() ? "slopes ra (1st) " : "slopes ra       ", r.slopes, 0, dof);
    print_values(r.has_detour() ? "slopes rb (1st) " : "slopes rb       ", r.slopes, dof, dof);
    if (r.has_detour()) {
      print_values("detour stop     ", r.via, 0, dof);
      print_values("slopes ra (2nd) ", r.via_slopes, 0, dof);
      print_values("slopes rb (2nd) ", r.via_slopes, dof, dof);
    }
    std::cout << "alpha           " << r.alpha << "\n"
              << "max |tau|/tau_b " << r.max_torque_ratio << "\n"
              << "max |qd|/qd_b   " << r.max_velocity_ratio << "\n"
              << "path length     " << r.path_length << " m\n"
              << "angular travel  " << r.angular_travel << " rad\n"
              << "iterations      " << r.iterations << ", TOPP-RA solves " << r.evaluations << ", "
              << r.solve_seconds * 1e3 << " ms\n";
    if (refine)
      std::cout << "refined time    " << refined.result.time << " s (grid " << refined.grid << ", alpha "
                << refined.result.alpha
                << (refined.interior_knots > 0
                        ? ", the B-spline with " + std::to_string(refined.interior_knots) + " interior knots"
                        : std::string())
                << "), " << 100.0 * (1.0 - refined.result.time / r.time) << " % below\n";
    if (reference) {
      const ForwardCheck& k = c.check;
      std::cout << "collocation     " << c.time << " s (" << reference_settings.intervals << " intervals, " << c.status
                << ", " << c.iterations << " iterations, " << c.solve_seconds << " s); Hermite "
                << 100.0 * (r.time / c.time - 1.0) << " % above\n"
                << "forward check   " << (k.passed ? "passed" : "FAILED") << ": end error " << k.end_position_error
                << " rad, " << k.end_velocity_error << " rad/s; max |qd|/qd_b " << k.max_velocity_ratio
                << ", max |tau|/tau_b " << k.max_torque_ratio << ", joint limits +" << k.joint_limit_violation
                << " rad, planes +" << k.plane_violation << " m (" << k.samples << " samples)\n";
    }
  }
  return is_feasible(r.status) ? kExitOk : kExitInfeasible;
}

}  // namespace

void add_transfer_command(CLI::App& app, CommandAction& action) {
  auto opts = std::make_shared<TransferOptions>();
  CLI::App* cmd = app.add_subcommand("transfer", "Solve one minimum-time transfer and print its figures");
  cmd->add_option("JOB", opts->job, "Job file: take robot, obstacles, settings and points from it");
  cmd->add_option("--from", opts->from, "Start point P[:BRANCH] of the job (1-based point number)");
  cmd->add_option("--to", opts->to, "Goal point P[:BRANCH] of the job");
  add_robot_options(*cmd, opts->robot, "elbow3, puma560, puma560_6dof", "J1,...");
  cmd->add_option("--qa", opts->qa, "Start configuration A,B,C,... (rad, one angle per joint)");
  cmd->add_option("--qb", opts->qb, "Goal configuration A,B,C,... (rad, one angle per joint)");
  cmd->add_option("--grid", opts->grid, "TOPP-RA grid intervals N");
  cmd->add_flag("--straight-only", opts->straight_only, "Straight joint line only (no path optimisation)");
  std::vector<std::string> optimizers;
  for (PathOptimizer o : kPathOptimizers) optimizers.emplace_back(to_string(o));
  cmd->add_option("--optimizer", opts->optimizer,
                  "Path-shape optimiser, as transfer.optimizer of a job (default " +
                      std::string(to_string(TransferSettings{}.optimizer)) + ")")
      ->check(CLI::IsMember(optimizers));
  cmd->add_option("--method", opts->method,
                  "hermite (default), or collocation: also the free-path minimum-time reference (multiple shooting "
                  "through Ipopt, warm-started from the Hermite result, checked by forward integration)")
      ->check(CLI::IsMember({"hermite", "collocation"}));
  cmd->add_option("--knots", opts->knots, "Collocation: time intervals K (default 40)");
  cmd->add_option("--refine-grid", opts->refine_grid,
                  "Also re-time the chosen path on this finer grid, verified as every candidate (e.g. 200); "
                  "default: the job's transfer.refine_grid");
  cmd->add_option("--refine-knots", opts->refine_knots,
                  "With a refine grid: also try the richer path, the cubic B-spline with this many interior knots "
                  "(0.." + std::to_string(kMaxInteriorKnots) + "); default: the job's transfer.refine_knots");
  cmd->add_flag("--json", opts->json, "Print one JSON object");
  cmd->callback([opts, &action] { action = [opts] { return run_transfer(*opts); }; });
}

}  // namespace robotour
