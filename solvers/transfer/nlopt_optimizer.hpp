#pragma once
// Path optimisers from NLopt with the path geometry as sampled inequality constraints
// (sampled_constraints.hpp): the gradient-based SLSQP (sequential quadratic programming), MMA and
// CCSAQ (conservative convex separable approximations: every outer iterate is feasible for the
// sampled rows), all with the exact gradient of T*(u) (toppra_sensitivity.hpp), and the
// derivative-free COBYLA (linear approximations).
#include <nlopt.hpp>

#include "solvers/transfer/path_optimizer.hpp"

namespace robotour {

class NloptPathOptimizer final : public PathShapeOptimizer {
 public:
  explicit NloptPathOptimizer(nlopt::algorithm algorithm) : algorithm_(algorithm) {}
  OptimizerRun run(SlopeEvaluator& objective, const Slopes& start, const OptimizerLimits& limits) override;

 private:
  nlopt::algorithm algorithm_;
};

}  // namespace robotour
