// The library API's calls as a C++ program makes them: the reference the Python binding's
// overhead is measured against (bench/run_python_overhead.py, bench/RESULTS.md).
#include <benchmark/benchmark.h>

#include <robotour/robotour.hpp>

namespace {

namespace api = robotour::api;

// The pair of bench/run_python_overhead.py, solved on the default grid (N = 50).
void BM_SolveTransfer(benchmark::State& state) {
  const api::Robot robot("elbow3");
  Eigen::VectorXd qa(3), qb(3);
  qa << 0.3, 0.6, -1.0;
  qb << -0.5, 1.1, -0.4;
  api::TransferSettings settings;
  settings.optimize_path = state.range(0) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(api::solve_transfer(robot, qa, qb, api::Obstacles(), settings).time);
}
BENCHMARK(BM_SolveTransfer)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
