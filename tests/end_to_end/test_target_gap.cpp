// The gap stopping rule (GaSettings::target_gap, sequence.target_gap, `robotour tsp --target-gap`):
// it stops the GA at the first epoch boundary where the best tour is within the fraction of the
// lower bound, at the same generation and with the same tour for any thread count, and it leaves
// runs without a target unchanged.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <nlohmann/json.hpp>
#include <string>

#include "io/tsplib.hpp"
#include "solvers/tour/ga/ga.hpp"
#include "solvers/tour/tour_gap.hpp"
#include "solvers/tour/tour_lower_bound.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/tsplib_optima.hpp"

using namespace robotour;

namespace {

const std::string kA280 = ROBOTOUR_TSPLIB_DIR "/a280.tsp";
const std::string kKroA100 = ROBOTOUR_TSPLIB_DIR "/kroA100.tsp";

// a280's Held–Karp bound is 0.507 % below its optimum (2579): a target of 0.52 % needs the optimum.
constexpr double kTarget = 0.0052;

GaSettings long_run(double lower_bound, double target_gap) {
  GaSettings s;
  s.islands = 3;
  s.population = 16;
  s.migration_interval = 5;
  s.generations = 100000;
  s.stall_generations = 100000;
  s.time_limit = 600;  // a cap only: the run must stop by its gap long before
  s.seed = 7;
  s.lower_bound = lower_bound;
  s.target_gap = target_gap;
  return s;
}

GaResult solve_with_threads(const TourProblem& p, const GaSettings& s, int threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  return solve_tour(p, s);
}

}  // namespace

TEST(TargetGap, StopsWithinTheGapAtTheSameGenerationForAnyThreadCount) {
  const TsplibInstance inst = read_tsplib_instance(kA280);
  const TourBound bound = tour_lower_bound(inst.problem);
  const GaSettings s = long_run(bound.value, kTarget);
  const GaResult one = solve_with_threads(inst.problem, s, 1);
  const GaResult two = solve_with_threads(inst.problem, s, 2);
  EXPECT_EQ(one.stop_reason, "target_gap");
  EXPECT_LE(one.best.cost, bound.value * (1 + kTarget));
  EXPECT_LE(relative_gap(one.best.cost, bound.value), kTarget);
  EXPECT_GT(one.generations, 0);
  EXPECT_EQ(one.generations % s.migration_interval, 0);  // decided at an epoch boundary
  EXPECT_EQ(two.stop_reason, one.stop_reason);
  EXPECT_EQ(two.generations, one.generations);
  EXPECT_EQ(two.best.order, one.best.order);
  EXPECT_EQ(two.best.cost, one.best.cost);
  EXPECT_EQ(two.convergence, one.convergence);
}

TEST(TargetGap, OffOrWithoutAPositiveBoundChangesNothing) {
  const TsplibInstance inst = read_tsplib_instance(kKroA100);
  GaSettings plain = long_run(-std::numeric_limits<double>::infinity(), 0.0);
  plain.generations = 60;
  GaSettings bounded_off = plain;  // a bound but no target
  bounded_off.lower_bound = tour_lower_bound(inst.problem).value;
  GaSettings no_bound = plain;     // a target but no bound
  no_bound.target_gap = 0.5;
  const GaResult a = solve_tour(inst.problem, plain), b = solve_tour(inst.problem, bounded_off),
                 c = solve_tour(inst.problem, no_bound);
  EXPECT_EQ(a.stop_reason, "generations");
  for (const GaResult* r : {&b, &c}) {
    EXPECT_EQ(r->stop_reason, a.stop_reason);
    EXPECT_EQ(r->best.order, a.best.order);
    EXPECT_EQ(r->convergence, a.convergence);
  }
  GaSettings negative = plain;
  negative.target_gap = -0.1;
  EXPECT_THROW(solve_tour(inst.problem, negative), std::invalid_argument);
}

TEST(TargetGap, TspCommandReportsTheGapAndStopsOnIt) {
  const auto run = test_support::run_robotour("tsp " + kA280 + " --json --target-gap 0.0052 --time-limit 600 "
                                              "--generations 100000 --stall-generations 100000 --threads 2");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto j = nlohmann::json::parse(run.output);
  EXPECT_EQ(j["stop_reason"], "target_gap");
  EXPECT_EQ(j["bound_method"], "1-tree");
  EXPECT_EQ(j["tour_cost"], j["length"]);
  const double bound = j["lower_bound"].get<double>();
  EXPECT_LE(bound, 2579.0);  // the proven optimum
  EXPECT_LE(j["gap"].get<double>(), kTarget);
  EXPECT_NEAR(j["gap"].get<double>(), (j["length"].get<double>() - bound) / bound, 1e-12);
  // The text form gives the same bound and gap lines; a target outside [0, 1] is refused (exit 2).
  const auto text = test_support::run_robotour("tsp " + kKroA100 + " --time-limit 2");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("bound:       20936.4 (1-tree"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("gap:         "), std::string::npos) << text.output;
  const auto bad = test_support::run_robotour("tsp " + kKroA100 + " --target-gap 2");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("--target-gap"), std::string::npos) << bad.output;
}
