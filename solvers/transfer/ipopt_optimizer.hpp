#pragma once
// The reference path optimiser: Ipopt (interior point, L-BFGS Hessian, the exact gradient of
// T*(u)) with the path geometry as sampled constraint rows (transfer_nlp.hpp). Not a job mode:
// it costs hundreds of ms per pair under MUMPS's process-wide lock (bench/log/transfer_solver.md,
// "pattern: derivative-free path-shape optimiser vs Ipopt"). It stays as an independent second
// method: the tests check the default against it (test_transfer_solver.cpp, DefaultCloseToIpopt) and
// bench_transfer_quality --ipopt adds its optima to the best-known table the gaps are taken to.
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
