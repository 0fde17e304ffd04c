#pragma once
// The reference path optimiser: Ipopt (interior point, L-BFGS Hessian, finite-difference
// gradient of T*(u)) with the path geometry as sampled constraint rows (transfer_nlp.hpp). About
// 50× slower than the pattern search for nearly the same optimum (bench/log/transfer_solver.md,
// "pattern: derivative-free path-shape optimiser vs Ipopt"); kept as an independent second method.
#include <coin/IpIpoptApplication.hpp>

#include "solvers/transfer/path_optimizer.hpp"

namespace robotour {

class IpoptPathOptimizer final : public PathShapeOptimizer {
 public:
  IpoptPathOptimizer();
  ~IpoptPathOptimizer() override;
  OptimizerRun run(SlopeEvaluator& objective, const Slopes& start, const OptimizerLimits& limits) override;

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  double configured_tolerance_ = 0.0;
  int configured_iterations_ = 0;
};

}  // namespace robotour
