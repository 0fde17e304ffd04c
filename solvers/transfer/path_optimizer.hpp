#pragma once
// The small interface every path-shape optimiser implements (NLopt's SLSQP, the Ipopt reference): one
// local run from one start over the 2·dof Hermite end slopes, minimising the SlopeEvaluator's
// barrier objective inside the box |u_i| ≤ half_width_i. The TransferSolver owns the starts, the
// verification and the choice of the best; an optimiser only turns a start into a candidate.
#include <limits>
#include <memory>
#include <string>

#include "solvers/path/hermite_path.hpp"
#include "solvers/transfer/slope_evaluator.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

struct OptimizerLimits {
  Slopes half_width{};     // the box, and the scale of each variable
  int max_iterations = 100;
  double tolerance = 1e-6;  // relative, on T
  // Screening: once a short first phase ends above this value the start is abandoned (it is in a
  // basin clearly worse than one already found). +inf: never abandon.
  double cutoff = std::numeric_limits<double>::infinity();
};

struct OptimizerRun {
  // A point with a finite objective was reached and passed SlopeEvaluator::certified (the
  // verification's own geometry check, which the verification therefore does not repeat).
  bool found = false;
  Slopes slopes{};          // the best such point
  double value = std::numeric_limits<double>::infinity();  // its objective (coarse greedy T)
  bool converged = false;   // the optimiser's own stopping test held
  bool abandoned = false;   // stopped by the screening cutoff
  int iterations = 0;
  std::string failure;      // why not converged
  // The fastest point visited passed the certified check (so no constraint the optimiser did not
  // carry was in its way).
  bool fastest_certified = false;
};

class PathShapeOptimizer {
 public:
  virtual ~PathShapeOptimizer() = default;
  virtual OptimizerRun run(SlopeEvaluator& objective, const Slopes& start, const OptimizerLimits& limits) = 0;
};

std::unique_ptr<PathShapeOptimizer> make_path_optimizer(PathOptimizer kind);

}  // namespace robotour
