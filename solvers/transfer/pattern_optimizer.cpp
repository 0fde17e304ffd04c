#include "solvers/transfer/pattern_optimizer.hpp"

#include <algorithm>
#include <cmath>

namespace robotour {

namespace {
// One iteration of max_iterations buys a full poll's worth of evaluations (±6 directions).
constexpr int kEvaluationsPerSlope = 2;  // a poll tries ± along each coordinate
// The screening phase: evaluations after which a start whose value is above the cutoff is
// abandoned. By then the search has left the start's neighbourhood and shows its basin.
constexpr int kScreeningEvaluations = 40;
// The repair phase stops once the path is this far (m or rad) inside every constraint at its
// 100 samples, so that the certified check between the samples passes too.
constexpr double kRepairMargin = 1e-4;

// Maps the scaled search point y ∈ [−1, 1]^(2·dof) to slopes u = y ∘ w.
Slopes unscale(const SearchPoint& y, const Slopes& w) { return y.cwiseProduct(w); }

struct TimeObjective final : SearchObjective {
  SlopeEvaluator& f;
  const Slopes& w;
  TimeObjective(SlopeEvaluator& f, const Slopes& w) : f(f), w(w) {}
  double value(const SearchPoint& y, double incumbent) override { return f.value(unscale(y, w), incumbent); }
};

struct RepairObjective final : SearchObjective {
  SlopeEvaluator& f;
  const Slopes& w;
  RepairObjective(SlopeEvaluator& f, const Slopes& w) : f(f), w(w) {}
  double value(const SearchPoint& y, double) override { return std::max(f.violation(unscale(y, w), -kRepairMargin), -kRepairMargin); }
};

// Where T*(u) is smooth (quadratic near the optimum) a relative change of T of the tolerance
// corresponds to a step of about its square root; T*(u) is kinked and its valleys are narrow, so
// the search continues to kMinStepPerRootTolerance·√tol (with 1.0 it stopped 0.3 % above the
// best known on paper8, bench/log/transfer_solver.md "path-optimiser quality against the best known").
constexpr double kMinStepPerRootTolerance = 0.03;
// A successful poll doubles the step: with a constant step the search shrank it to the minimum
// before reaching the end of a long curved valley.
constexpr double kExpansion = 2.0;

PatternSearchSettings search_settings(double tolerance) {
  PatternSearchSettings ps;
  ps.min_step = std::clamp(kMinStepPerRootTolerance * std::sqrt(tolerance), 1e-7, 0.05);
  ps.expansion = kExpansion;
  ps.failed_polls_per_halving = 1;
  return ps;
}
}  // namespace

OptimizerRun PatternPathOptimizer::run(SlopeEvaluator& objective, const Slopes& start, const OptimizerLimits& limits) {
  OptimizerRun out;
  const PatternSearchSettings ps = search_settings(limits.tolerance);
  const int budget = limits.max_iterations * kEvaluationsPerSlope * static_cast<int>(start.size());
  const SearchPoint y0 = start.cwiseQuotient(limits.half_width).cwiseMax(-1.0).cwiseMin(1.0);

  TimeObjective time_objective(objective, limits.half_width);
  PatternSearch search(time_objective, ps);
  if (!search.start(y0)) {
    RepairObjective repair_objective(objective, limits.half_width);
    PatternSearch repair(repair_objective, ps);
    repair.start(y0);
    repair.run(budget);
    out.iterations += repair.iterations();
    if (repair.value() > -kRepairMargin || !search.start(repair.point())) {
      out.failure = "pattern search: the start path could not be moved into the free space";
      return out;
    }
  }
  search.run(std::min(kScreeningEvaluations, budget));
  if (search.value() > limits.cutoff && !search.converged()) {
    out.abandoned = true;
  } else {
    search.run(budget - search.evaluations());
  }
  out.iterations += search.iterations();
  out.found = true;
  out.slopes = unscale(search.point(), limits.half_width);
  out.value = search.value();
  out.converged = search.converged();
  if (!out.converged && !out.abandoned) out.failure = "pattern search: evaluation budget exhausted";
  return out;
}

}  // namespace robotour
