#include "solvers/transfer/collocation/collocation_solver.hpp"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "solvers/transfer/collocation/collocation_nlp.hpp"
#include "solvers/transfer/collocation/forward_check.hpp"
#include "solvers/transfer/trajectory_sampler.hpp"
#include "solvers/transfer/transfer_nlp.hpp"

namespace robotour {

namespace {
// Sub-samples per interval for the warm start's mean torque.
constexpr int kWarmStartSamples = 8;
// Ipopt's acceptable point: the limited-memory Hessian approaches the optimum slowly once the
// active set is found; a point whose objective has stopped changing this much for
// kAcceptableIterations iterations, with the defects within kAcceptableDefect, is the answer.
constexpr int kAcceptableIterations = 15;
constexpr double kAcceptableObjectiveChange = 1e-8;
constexpr double kAcceptableDefect = 1e-9;
constexpr double kAcceptableError = 1e-3;

const char* return_name(Ipopt::ApplicationReturnStatus s) {
  return s == Ipopt::Invalid_Number_Detected ? "invalid number detected" : ipopt_status_name(s);
}
}  // namespace

ArmTrajectory warm_start_from_profile(const RobotModel& model, const HermitePath& path, const VerifiedProfile& profile,
                                      int intervals) {
  if (!profile.feasible) throw std::invalid_argument("collocation warm start: the Hermite profile is infeasible");
  if (intervals < 2) throw std::invalid_argument("collocation needs at least 2 intervals");
  const int per = kWarmStartSamples;
  const std::vector<TrajectorySample> samples =
      sample_profile(model, path, profile, static_cast<double>(intervals * per) / profile.time);
  // Sample i lies at i·T/(K·per) up to rounding; the last one is the end instant itself.
  const int last = static_cast<int>(samples.size()) - 1;
  auto at = [&](int i) -> const TrajectorySample& { return samples[std::min(i, last)]; };
  const int n = model.dof();
  ArmTrajectory w;
  w.time = profile.time;
  for (int k = 0; k <= intervals; ++k) {
    const TrajectorySample& s = k == intervals ? samples.back() : at(k * per);
    w.q.push_back(s.q);
    w.qd.push_back(s.qd);
  }
  for (int k = 0; k < intervals; ++k) {
    JointVec mean = JointVec::Zero(n);
    for (int i = 0; i <= per; ++i) {
      const TrajectorySample& s = (k + 1 == intervals && i == per) ? samples.back() : at(k * per + i);
      mean += (i == 0 || i == per ? 0.5 : 1.0) / per * s.tau;
    }
    w.tau.push_back(mean.cwiseMax(-model.torque_limits).cwiseMin(model.torque_limits));
  }
  return w;
}

CollocationResult solve_collocation(const RobotModel& model, const PathGeometry& geometry, const ArmTrajectory& warm,
                                    const CollocationSettings& settings) {
  if (settings.intervals < 2 || settings.substeps < 2 || settings.substeps % 2 != 0 || settings.max_iterations < 1 || settings.check_samples < 0 ||
      !(settings.tolerance > 0.0))
    throw std::invalid_argument("collocation settings out of range");
  if (warm.intervals() != settings.intervals || static_cast<int>(warm.q.size()) != settings.intervals + 1 ||
      static_cast<int>(warm.qd.size()) != settings.intervals + 1)
    throw std::invalid_argument("collocation warm start has the wrong number of knots");
  const auto started = std::chrono::steady_clock::now();
  CollocationResult out;
  out.warm_start_time = warm.time;
  Ipopt::SmartPtr<CollocationNlp> nlp = new CollocationNlp(model, geometry, warm, settings);
  Ipopt::ApplicationReturnStatus status;
  {
    const std::lock_guard<std::mutex> lock(ipopt_mutex());
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication();
    Ipopt::OptionsList& o = *app->Options();
    o.SetStringValue("sb", "yes");
    o.SetIntegerValue("print_level", 0);
    o.SetStringValue("hessian_approximation", "limited-memory");
    o.SetStringValue("mu_strategy", "adaptive");
    o.SetNumericValue("tol", settings.tolerance);
    o.SetNumericValue("constr_viol_tol", settings.tolerance);
    o.SetNumericValue("acceptable_tol", kAcceptableError);
    o.SetNumericValue("acceptable_constr_viol_tol", kAcceptableDefect);
    o.SetNumericValue("acceptable_obj_change_tol", kAcceptableObjectiveChange);
    o.SetIntegerValue("acceptable_iter", kAcceptableIterations);
    o.SetIntegerValue("max_iter", settings.max_iterations);
    if (app->Initialize("") != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt failed to initialise");
    status = app->OptimizeTNLP(nlp);
    if (IsValid(app->Statistics())) out.iterations = app->Statistics()->IterationCount();
    app = nullptr;  // its destructor touches MUMPS state: still under the lock
  }
  out.converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  out.status = return_name(status);
  out.trajectory = nlp->solution();
  out.time = out.trajectory.time;
  out.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  out.check = check_forward(model, geometry, warm.q.front(), warm.q.back(), out.trajectory, settings.check_samples);
  return out;
}

}  // namespace robotour
