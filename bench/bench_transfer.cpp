// Transfer solver benchmarks (record in bench/RESULTS.md, run pinned: taskset -c 1):
//   BM_ToppraFixedPath/N   fixed-path TOPP-RA on elbow3, path evaluation and dynamics included
//                          (…Reference: the RNEA path dynamics and Fourier–Motzkin elimination);
//   BM_PathGrid, BM_ToppraOnly[FourierMotzkin], BM_ToppraPolishPath: the kernels one by one;
//   BM_ToppraGreedy[WithGradient]/N  the optimisers' objective, and with its exact slope gradient;
//   BM_ToppraFixedPathPuma/N/n, BM_ToppraGreedyWithGradientPuma/N/n  the PUMA 560 with n = 3 (wrist
//                          locked) and n = 6 moving joints: the cost of the joint count;
//   BM_VerifiedStraight/N  one verified straight-line transfer (TOPP-RA + check_factor 10 stretch);
// and, before the Google Benchmark runs, the path-optimised transfer statistics of the default
// optimiser and of the Ipopt reference (ipopt_optimizer.hpp): solve time per pair (median, p90,
// max), status counts, TOPP-RA solves, verified gain over the best verified start path and over
// the straight joint line, the per-pair gap of the default to Ipopt, and the discretisation error
// against N = 1000, over the 56 ordered pairs of the docs/problem.md task and 200 random
// plane-to-plane pairs, with and without the work plane as an obstacle. `--stats=0` skips them,
// `--random-pairs=K` changes their number, `--ipopt=0` runs only the default.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "solvers/path/hermite_path.hpp"
#include "solvers/path/path_grid.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/toppra/toppra.hpp"
#include "solvers/toppra/toppra_sensitivity.hpp"
#include "solvers/transfer/ipopt_optimizer.hpp"
#include "solvers/transfer/transfer_solver.hpp"
#include "tests/support/paper8_fixture.hpp"
#include "tests/support/toppra_reference.hpp"

using namespace robotour;

namespace {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5))];
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? NAN : s / v.size();
}

using Pairs = std::vector<std::pair<Vec3, Vec3>>;

struct Outcome {
  std::vector<TransferResult> results;
  std::vector<double> best_start;  // verified time of the best start path (+inf: none feasible)
};

void print_distribution(const char* what, const std::vector<double>& v) {
  if (v.empty()) return;
  std::printf("  %s: mean %.3f  median %.3f  p90 %.3f  min %.3f  max %.3f\n", what, mean(v), percentile(v, 0.5),
              percentile(v, 0.9), percentile(v, 0.0), percentile(v, 1.0));
}

// `reference`: the Ipopt reference instead of the default optimiser.
Outcome report(const char* name, const Pairs& pairs, bool with_plane, bool reference) {
  const RobotModel model = make_elbow3();
  const std::vector<PlaneObstacle> obstacles = with_plane ? std::vector<PlaneObstacle>{test_support::paper8_work_plane()} : std::vector<PlaneObstacle>{};
  const TransferSettings settings;
  const std::unique_ptr<TransferSolver> solved_by =
      reference ? std::make_unique<TransferSolver>(model, obstacles, settings, std::make_unique<IpoptPathOptimizer>())
                : std::make_unique<TransferSolver>(model, obstacles, settings);
  TransferSolver& solver = *solved_by;
  TransferSettings fine_settings = settings;
  fine_settings.grid = 1000;
  fine_settings.check_factor = 2;
  TransferSolver fine(model, obstacles, fine_settings);
  Outcome outcome;
  std::vector<double> ms, gain_straight, gain_start, err;
  int status[5] = {}, straight_feasible = 0;
  long iterations = 0, evaluations = 0;
  for (const auto& [qa, qb] : pairs) {
    const TransferResult r = solver.solve(qa, qb);
    outcome.results.push_back(r);
    double best_start = INFINITY;
    for (const Slopes& u : solver.start_slopes(qa, qb)) best_start = std::min(best_start, solver.evaluate_path(qa, qb, u).time);
    outcome.best_start.push_back(best_start);
    ms.push_back(r.solve_seconds * 1e3);
    ++status[static_cast<int>(r.status)];
    iterations += r.iterations;
    evaluations += r.evaluations;
    if (std::isfinite(r.straight_time)) {
      ++straight_feasible;
      if (std::isfinite(r.time)) gain_straight.push_back(100.0 * (1.0 - r.time / r.straight_time));
    }
    if (std::isfinite(best_start) && std::isfinite(r.time)) gain_start.push_back(100.0 * (1.0 - r.time / best_start));
    if (std::isfinite(r.time)) {
      const TransferResult ref = fine.evaluate_path(qa, qb, r.slopes);
      if (std::isfinite(ref.time)) err.push_back(100.0 * (r.time / ref.time - 1.0));
    }
  }
  std::printf("%s — %s (%zu pairs, plane %s, N = %d, check_factor %d, starts %d):\n", name,
              reference ? "ipopt" : to_string(settings.optimizer), pairs.size(), with_plane ? "on" : "off", settings.grid,
              settings.check_factor, settings.starts);
  std::printf("  solve ms: median %.2f  p90 %.2f  max %.2f  total %.2f s;  iterations/pair %.1f, TOPP-RA solves/pair %.1f\n",
              percentile(ms, 0.5), percentile(ms, 0.9), percentile(ms, 1.0), mean(ms) * ms.size() * 1e-3,
              double(iterations) / pairs.size(), double(evaluations) / pairs.size());
  std::printf("  status: optimal %d, fallback %d, infeasible %d;  straight line feasible on %d pairs\n", status[0],
              status[2], status[3], straight_feasible);
  print_distribution("verified gain over the best start path %", gain_start);
  print_distribution("verified gain over the straight line %", gain_straight);
  print_distribution("time at N = 50 vs the same path at N = 1000 %", err);
  std::fflush(stdout);
  return outcome;
}

// Per pair: how much slower the default's verified time is than Ipopt's (negative: faster).
void report_gap(const char* name, const Outcome& tested, const Outcome& ipopt) {
  std::vector<double> gap;
  int worse_than_start = 0;
  for (std::size_t i = 0; i < tested.results.size(); ++i) {
    const double tp = tested.results[i].time, ti = ipopt.results[i].time;
    if (std::isfinite(tp) && std::isfinite(ti)) gap.push_back(100.0 * (tp / ti - 1.0));
    if (tp > tested.best_start[i] * (1.0 + 1e-12)) ++worse_than_start;
  }
  std::printf("%s — default vs ipopt, %zu pairs both feasible; default worse than its best start on %d:\n", name,
              gap.size(), worse_than_start);
  print_distribution("gap T_default / T_ipopt - 1 %", gap);
  std::fflush(stdout);
}

void run_statistics(int random_pairs, bool with_ipopt) {
  const auto q = test_support::paper8_configurations();
  Pairs task;
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b)
      if (a != b) task.emplace_back(q[a], q[b]);
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> y(-0.6, 0.6), z(0.1, 1.1);
  Pairs random;
  while (static_cast<int>(random.size()) < random_pairs) {
    const Vec3 pa(1.0, y(rng), z(rng)), pb(1.0, y(rng), z(rng));
    if ((pa - pb).norm() < 0.05) continue;
    random.emplace_back(test_support::elbow3_front_up(pa), test_support::elbow3_front_up(pb));
  }
  for (bool plane : {true, false})
    for (const auto& [name, pairs] : {std::pair<const char*, const Pairs*>{"docs/problem.md task, 56 ordered pairs", &task},
                                      {"random plane-to-plane pairs", &random}}) {
      const Outcome tested = report(name, *pairs, plane, false);
      if (!with_ipopt) continue;
      const Outcome ipopt = report(name, *pairs, plane, true);
      report_gap(name, tested, ipopt);
    }
}

// A bent path between two task points (not the straight line: q'' ≠ 0 exercises every term).
struct FixedPath {
  RobotModel model = make_elbow3();
  HermitePath path;
  FixedPath() {
    const auto q = test_support::paper8_configurations();
    path = HermitePath(q[0], q[4], slope_values({0.6, 1.2, -2.1, 0.6, -0.8, 2.0}));
  }
};

// The timed loops shared by the elbow3 and the PUMA benchmarks (range(0) = grid points): TOPP-RA
// with its polish on a fixed path, its time as counter T (-1: the benchmark path lost its time law) ...
void time_toppra_fixed_path(benchmark::State& state, const RobotModel& model, const HermitePath& path) {
  const int n = static_cast<int>(state.range(0));
  PathGrid grid;
  Toppra toppra;
  for (auto _ : state) {
    grid.compute(model, path, n);
    benchmark::DoNotOptimize(toppra.solve(model, grid).time);
  }
  grid.compute(model, path, n);
  const ToppraResult r = toppra.solve(model, grid);
  state.counters["T"] = r.ok() ? r.time : -1.0;
}

// ... and the greedy TOPP-RA with its exact slope gradient (ToppraSensitivity): returns the time,
// the gradient in `grad`.
double time_toppra_gradient(benchmark::State& state, const RobotModel& model, const HermitePath& path, Slopes& grad) {
  const int n = static_cast<int>(state.range(0));
  PathGrid grid;
  Toppra toppra;
  ToppraSensitivity sensitivity;
  double time = 0.0;
  for (auto _ : state) {
    grid.compute(model, path, n);
    toppra.solve(model, grid, false);
    benchmark::DoNotOptimize(sensitivity.gradient(model, grid, toppra, time, grad));
  }
  return time;
}

void BM_ToppraFixedPath(benchmark::State& state) {
  const FixedPath f;
  time_toppra_fixed_path(state, f.model, f.path);
}
BENCHMARK(BM_ToppraFixedPath)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMicrosecond);

// The PUMA 560 with its wrist locked (range(1) = 3) and moving (6): the same arm on the same joint
// path for the first three joints (the wrist also moves in the 6-joint case), straight in joint
// space, so the ratio is the cost of the three more joints (the N-joint generalisation's target: ≤ 2.5× at N = 100, bench/RESULTS.md).
struct PumaPath {
  RobotModel model;
  HermitePath path;
  explicit PumaPath(int dof) : model(dof == 6 ? make_puma560_6dof() : make_puma560()) {
    const JointVec qa = joint_values({0.2, 0.6, -1.9, 0.4, 0.5, -0.3}).head(dof);
    const JointVec qb = joint_values({1.1, 0.9, -2.4, -0.6, 1.1, 0.8}).head(dof);
    path = HermitePath(qa, qb, HermitePath::straight_slopes(qa, qb));
  }
};

void BM_ToppraFixedPathPuma(benchmark::State& state) {
  const PumaPath f(static_cast<int>(state.range(1)));
  time_toppra_fixed_path(state, f.model, f.path);
  state.SetLabel(f.model.name);
}
BENCHMARK(BM_ToppraFixedPathPuma)->ArgsProduct({{100}, {3, 6}})->Unit(benchmark::kMicrosecond);

void BM_ToppraGreedyWithGradientPuma(benchmark::State& state) {
  const PumaPath f(static_cast<int>(state.range(1)));
  Slopes grad;
  state.counters["T"] = time_toppra_gradient(state, f.model, f.path, grad);
  state.SetLabel(f.model.name);
}
BENCHMARK(BM_ToppraGreedyWithGradientPuma)->ArgsProduct({{100}, {3, 6}})->Unit(benchmark::kMicrosecond);

// The greedy value (grid + TOPP-RA without the polish, what the path optimisers evaluate) and the
// same with its exact slope gradient (ToppraSensitivity): the gradient's cost ratio within one run.
void BM_ToppraGreedy(benchmark::State& state) {
  const FixedPath f;
  const int n = static_cast<int>(state.range(0));
  PathGrid grid;
  Toppra toppra;
  for (auto _ : state) {
    grid.compute(f.model, f.path, n);
    benchmark::DoNotOptimize(toppra.solve(f.model, grid, false).time);
  }
}
BENCHMARK(BM_ToppraGreedy)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);

void BM_ToppraGreedyWithGradient(benchmark::State& state) {
  const FixedPath f;
  Slopes grad{};
  time_toppra_gradient(state, f.model, f.path, grad);
  state.counters["dT/du0"] = grad[0];
}
BENCHMARK(BM_ToppraGreedyWithGradient)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);

// The same with the reference kernels (RNEA path_dynamics point by point, Fourier–Motzkin
// elimination of every row pair): the before/after ratio within one run.
void BM_ToppraFixedPathReference(benchmark::State& state) {
  const FixedPath f;
  const int n = static_cast<int>(state.range(0));
  PathGrid grid;
  Toppra toppra = ToppraReference::fourier_motzkin();
  for (auto _ : state) {
    grid.compute_reference(f.model, f.path, n);
    benchmark::DoNotOptimize(toppra.solve(f.model, grid).time);
  }
}
BENCHMARK(BM_ToppraFixedPathReference)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMicrosecond);

void BM_PathGrid(benchmark::State& state) {  // the path dynamics alone: fused (0) or reference (1)
  const FixedPath f;
  PathGrid grid;
  const bool reference = state.range(1) != 0;
  for (auto _ : state) {
    if (reference) grid.compute_reference(f.model, f.path, static_cast<int>(state.range(0)));
    else grid.compute(f.model, f.path, static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(grid[0].c[0]);
  }
  state.SetLabel(reference ? "reference RNEA" : "fused");
}
BENCHMARK(BM_PathGrid)->Args({100, 0})->Args({100, 1})->Unit(benchmark::kMicrosecond);

// The uncertified path (docs/transfer.md), whose greedy profile is not certified (a row couples x_k and x_k+1): greedy
// (mode 0, exact = false) against the exact polish (exact = true) by the primal–dual method
// (mode 1, the solver's) and by the barrier method alone (mode 2, tests/support/toppra_reference.hpp), grid
// precomputed.
void BM_ToppraPolishPath(benchmark::State& state) {
  const RobotModel model = make_elbow3();
  const HermitePath path(Vec3(0.1, -0.4, 0.9), Vec3(0.9, 0.3, -0.2), slope_values({1.99, 1.73, -1.49, 2.0, -1.06, -0.41}));
  PathGrid grid;
  grid.compute(model, path, static_cast<int>(state.range(0)));
  const bool exact = state.range(1) != 0;
  Toppra toppra = state.range(1) == 2 ? ToppraReference::barrier_polish() : Toppra();
  for (auto _ : state) benchmark::DoNotOptimize(toppra.solve(model, grid, exact).time);
  const ToppraResult r = toppra.solve(model, grid, exact);
  state.counters["T"] = r.ok() ? r.time : -1.0;
  state.counters["polished"] = r.polished ? 1.0 : 0.0;
  state.SetLabel(!exact ? "greedy" : state.range(1) == 1 ? "exact primal-dual" : "exact barrier alone (reference)");
}
BENCHMARK(BM_ToppraPolishPath)
    ->ArgsProduct({{50, 100, 200}, {0, 1, 2}})
    ->Unit(benchmark::kMicrosecond);

void BM_ToppraOnly(benchmark::State& state) {  // the reachability passes alone, grid precomputed
  const FixedPath f;
  PathGrid grid;
  grid.compute(f.model, f.path, static_cast<int>(state.range(0)));
  Toppra toppra;
  for (auto _ : state) benchmark::DoNotOptimize(toppra.solve(f.model, grid).time);
}
BENCHMARK(BM_ToppraOnly)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMicrosecond);

// The passes with the reference Fourier–Motzkin elimination of every row pair per stage.
void BM_ToppraOnlyFourierMotzkin(benchmark::State& state) {
  const FixedPath f;
  PathGrid grid;
  grid.compute(f.model, f.path, static_cast<int>(state.range(0)));
  Toppra toppra = ToppraReference::fourier_motzkin();
  for (auto _ : state) benchmark::DoNotOptimize(toppra.solve(f.model, grid).time);
}
BENCHMARK(BM_ToppraOnlyFourierMotzkin)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMicrosecond);

void BM_VerifiedStraight(benchmark::State& state) {
  TransferSettings settings;
  settings.grid = static_cast<int>(state.range(0));
  settings.optimize_path = false;
  TransferSolver solver(make_elbow3(), {}, settings);
  const auto q = test_support::paper8_configurations();
  for (auto _ : state) benchmark::DoNotOptimize(solver.solve(q[0], q[4]).time);
}
BENCHMARK(BM_VerifiedStraight)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  bool stats = true, with_ipopt = true;
  int random_pairs = 200;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--stats=", 8) == 0) stats = std::atoi(argv[i] + 8) != 0;
    else if (std::strncmp(argv[i], "--random-pairs=", 15) == 0) random_pairs = std::atoi(argv[i] + 15);
    else if (std::strncmp(argv[i], "--ipopt=", 8) == 0) with_ipopt = std::atoi(argv[i] + 8) != 0;
    else rest.push_back(argv[i]);
  }
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  if (stats) run_statistics(random_pairs, with_ipopt);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
