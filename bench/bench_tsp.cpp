// Sequencer benchmarks.
//  BM_TsplibTimeToOptimum/<instance>: every instance of the bundled TSPLIB set (tests/data/tsplib), 10 seeds on 2
//    threads with default GA settings and target_cost = the proven optimum (stop as soon as it is
//    hit, 30 s cap). Counters: success = fraction of seeds reaching the optimum; mean_s,
//    median_s, max_s = wall time per seed (to the optimum, or to the stop when missed); gap_max =
//    worst relative excess over the optimum.
//  BM_RobotLikeGtsp/<points>/<branches>: a generalised TSP shaped like a robot task (points on a
//    plane, up to 4 configurations each, costs = joint-space travel), default settings, time to
//    the stall stop, reported with the tour cost, for the engine's budget.
//  BM_PricedBoundLarge/<instance>: the priced bound (priced_lower_bound, as a sparse job gets it)
//    on the large TSPLIB instances of bench/data/tsplib_large, each city's 5 nearest listed and
//    every other pair at half its length (floored at 0.4), the exact lengths on request, against
//    the dense matrix's own bound and the proven optimum. Counters: optimum, dense, estimates,
//    priced (the bounds), rounds, pairs (priced), dense_s and priced_s (their seconds).
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "io/tsplib.hpp"
#include "solvers/tour/baseline_tours.hpp"
#include "solvers/tour/ga/ga.hpp"
#include "solvers/tour/tour_lower_bound.hpp"
#include "tests/support/estimated_costs.hpp"
#include "tests/support/tsplib_optima.hpp"

using namespace robotour;

namespace {

const std::string kDir = ROBOTOUR_TSPLIB_DIR;

struct Instance {
  std::string file;
  double optimum;
};

std::map<std::string, Instance> load_optima() {
  std::map<std::string, Instance> out;
  for (const auto& o : test_support::read_tsplib_optima(kDir)) out[o.name] = {o.path, o.optimum};
  return out;
}

void BM_TsplibTimeToOptimum(benchmark::State& state, const std::string& name) {
  const Instance inst = load_optima().at(name);
  const TourProblem problem = read_tsplib(inst.file);
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
  constexpr int kSeeds = 10;
  for (auto _ : state) {
    std::vector<double> seconds;
    int hits = 0;
    double worst_gap = 0.0;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      GaSettings s;
      s.seed = static_cast<std::uint64_t>(seed);
      s.target_cost = inst.optimum;
      s.time_limit = 30.0;
      const GaResult r = solve_tour(problem, s);
      seconds.push_back(r.seconds);
      hits += r.best.cost <= inst.optimum ? 1 : 0;
      worst_gap = std::max(worst_gap, r.best.cost / inst.optimum - 1.0);
    }
    std::sort(seconds.begin(), seconds.end());
    double total = 0.0;
    for (double t : seconds) total += t;
    state.counters["success"] = static_cast<double>(hits) / kSeeds;
    state.counters["mean_s"] = total / kSeeds;
    state.counters["median_s"] = 0.5 * (seconds[kSeeds / 2 - 1] + seconds[kSeeds / 2]);
    state.counters["max_s"] = seconds.back();
    state.counters["gap_max"] = worst_gap;
  }
}

// Points on a 1.2 m × 1.0 m plane; configurations = fake IK branches (each point's joint vector
// plus branch offsets), cost = Σ|Δq| as in the angular-travel baseline.
TourProblem robot_like(int points, int branches, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> y(-0.6, 0.6), z(0.1, 1.1);
  std::vector<Eigen::Vector3d> configs;
  TourProblem p;
  const Eigen::Vector3d offsets[4] = {{0, 0, 0}, {0, 0.9, -1.8}, {3.1, 2.2, 0.3}, {3.1, 3.1, -1.5}};
  for (int i = 0; i < points; ++i) {
    const Eigen::Vector3d q(std::atan2(y(rng), 1.0), z(rng), 0.5 * z(rng));
    for (int b = 0; b < branches; ++b) {
      configs.push_back(q + offsets[b]);
      p.cluster.push_back(i);
    }
  }
  p.cost = angular_travel_matrix(configs);
  return p;
}

void BM_RobotLikeGtsp(benchmark::State& state) {
  const TourProblem p = robot_like(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 7);
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
  for (auto _ : state) {
    const GaResult r = solve_tour(p, GaSettings{});
    state.counters["cost"] = r.best.cost;
    state.counters["generations"] = r.generations;
    state.counters["seconds"] = r.seconds;
  }
}

// The listed partners and the estimates of the priced-bound test on the bundled instances
// (LowerBound.PricedBoundOnTsplibStaysBelowTheOptimumAndReachesTheDenseBound).
constexpr int kListedPartners = 5;
constexpr double kEstimateFraction = 0.5, kFloorFraction = 0.4;

void BM_PricedBoundLarge(benchmark::State& state, const std::string& name) {
  double optimum = 0.0;
  std::string file;
  for (const auto& o : test_support::read_tsplib_optima(ROBOTOUR_TSPLIB_LARGE_DIR))
    if (o.name == name) optimum = o.optimum, file = o.path;
  if (file.empty()) {
    state.SkipWithError("instance not in bench/data/tsplib_large/OPTIMA.tsv");
    return;
  }
  const TsplibInstance inst = read_tsplib_instance(file);
  const TourProblem sparse = test_support::with_estimates(inst.problem, kListedPartners, kEstimateFraction, kFloorFraction);
  const ExactCosts exact = [&inst](const std::vector<std::pair<int, int>>& pairs) {
    std::vector<double> out;
    out.reserve(pairs.size());
    for (const auto& [a, b] : pairs) out.push_back(inst.problem.cost(a, b));
    return out;
  };
  const auto seconds_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  for (auto _ : state) {
    auto t = std::chrono::steady_clock::now();
    const TourBound dense = tour_lower_bound(inst.problem);
    state.counters["dense_s"] = seconds_since(t);
    const TourBound estimates = tour_lower_bound(sparse);
    t = std::chrono::steady_clock::now();
    const PricedBound priced = priced_lower_bound(sparse, exact, GaSettings{}.bound_rounds);
    state.counters["priced_s"] = seconds_since(t);
    state.counters["optimum"] = optimum;
    state.counters["dense"] = dense.value;
    state.counters["estimates"] = estimates.value;
    state.counters["priced"] = priced.bound.value;
    state.counters["rounds"] = priced.rounds;
    state.counters["pairs"] = static_cast<double>(priced.priced);
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_PricedBoundLarge, pcb1173, std::string("pcb1173"))->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_PricedBoundLarge, pcb3038, std::string("pcb3038"))->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_PricedBoundLarge, fnl4461, std::string("fnl4461"))->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_TsplibTimeToOptimum, eil51, std::string("eil51"))->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_TsplibTimeToOptimum, berlin52, std::string("berlin52"))->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_TsplibTimeToOptimum, st70, std::string("st70"))->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_TsplibTimeToOptimum, kroA100, std::string("kroA100"))->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_TsplibTimeToOptimum, ch130, std::string("ch130"))->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_TsplibTimeToOptimum, a280, std::string("a280"))->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_TsplibTimeToOptimum, br17, std::string("br17"))->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_TsplibTimeToOptimum, ftv33, std::string("ftv33"))->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_TsplibTimeToOptimum, ftv64, std::string("ftv64"))->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_TsplibTimeToOptimum, ft70, std::string("ft70"))->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RobotLikeGtsp)->Args({25, 1})->Args({100, 1})->Args({25, 4})->Args({100, 4})->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
