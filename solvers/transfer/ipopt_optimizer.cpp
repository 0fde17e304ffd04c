#include "solvers/transfer/ipopt_optimizer.hpp"

#include <coin/IpSolveStatistics.hpp>

#include <cmath>
#include <stdexcept>

#include "solvers/transfer/transfer_nlp.hpp"

namespace robotour {

namespace {
// Interior samples of the sampled geometry rows: dense enough that Ipopt's iterates rarely cross
// the plane between them (the certified check catches the rest).
constexpr int kGeometrySamples = 20;
// Ipopt's acceptable-point test: T*(u) has kinks, so the KKT error often stalls well above tol;
// a point is accepted once the relative change of T has stayed below the tolerance this often.
constexpr int kAcceptableIterations = 3;
constexpr double kAcceptableKktError = 1e10;
}  // namespace

IpoptPathOptimizer::IpoptPathOptimizer() {
  const std::lock_guard<std::mutex> lock(ipopt_mutex());
  app_ = new Ipopt::IpoptApplication();
  Ipopt::OptionsList& o = *app_->Options();
  o.SetStringValue("sb", "yes");  // no banner
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("hessian_approximation", "limited-memory");
  o.SetNumericValue("acceptable_tol", kAcceptableKktError);
  o.SetIntegerValue("acceptable_iter", kAcceptableIterations);
  o.SetStringValue("mu_strategy", "adaptive");
  o.SetStringValue("nlp_scaling_method", "none");  // variables and objective are scaled here
  o.SetStringValue("linear_system_scaling", "none");
  o.SetIntegerValue("mumps_mem_percent", 5);  // tiny KKT systems: MUMPS' default 10× workspace only costs page faults
  if (app_->Initialize("") != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt failed to initialise");
}

IpoptPathOptimizer::~IpoptPathOptimizer() {
  const std::lock_guard<std::mutex> lock(ipopt_mutex());  // Ipopt's destructors touch MUMPS state
  app_ = nullptr;
}

OptimizerRun IpoptPathOptimizer::run(SlopeEvaluator& objective, const Slopes& start, const OptimizerLimits& limits) {
  OptimizerRun out;
  SampledConstraints constraints(objective.model(), objective.geometry(), kGeometrySamples);
  constraints.set_endpoints(objective.qa(), objective.qb());
  const double start_time = objective.time(start);
  Ipopt::SmartPtr<TransferNlp> nlp = new TransferNlp(objective, constraints);
  nlp->reset(start, limits.half_width, std::isfinite(start_time) ? start_time : 1.0);
  Ipopt::ApplicationReturnStatus status;
  {
    const std::lock_guard<std::mutex> lock(ipopt_mutex());
    if (configured_tolerance_ != limits.tolerance || configured_iterations_ != limits.max_iterations) {
      Ipopt::OptionsList& o = *app_->Options();
      o.SetNumericValue("tol", limits.tolerance);
      o.SetNumericValue("acceptable_obj_change_tol", limits.tolerance);
      o.SetIntegerValue("max_iter", limits.max_iterations);
      configured_tolerance_ = limits.tolerance;
      configured_iterations_ = limits.max_iterations;
    }
    status = app_->OptimizeTNLP(nlp);
    if (IsValid(app_->Statistics())) out.iterations = app_->Statistics()->IterationCount();
  }
  out.converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  if (!out.converged) out.failure = std::string("ipopt: ") + ipopt_status_name(status);
  if (nlp->has_best()) {
    out.found = true;
    out.slopes = nlp->best();
    out.value = nlp->best_time();
  }
  return out;
}

}  // namespace robotour
