#pragma once
// Path optimisers from NLopt with the path geometry as sampled inequality constraints
// (sampled_constraints.hpp): SLSQP (sequential quadratic programming; the gradient of T*(u) by
// forward differences) and COBYLA (derivative-free linear approximations).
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
