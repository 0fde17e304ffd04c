#include "solvers/transfer/transfer_nlp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>


namespace robotour {

const char* ipopt_status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "solve succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "solved to acceptable level";
    case Ipopt::Infeasible_Problem_Detected: return "infeasible problem detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "search direction too small";
    case Ipopt::Diverging_Iterates: return "diverging iterates";
    case Ipopt::Maximum_Iterations_Exceeded: return "maximum iterations exceeded";
    case Ipopt::Restoration_Failed: return "restoration failed";
    case Ipopt::Error_In_Step_Computation: return "error in step computation";
    case Ipopt::Invalid_Number_Detected: return "evaluation failed (infeasible start path)";
    default: return "failed";
  }
}

std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

TransferNlp::TransferNlp(SlopeEvaluator& objective, const SampledConstraints& constraints)
    : objective_(objective), constraints_(constraints) {}

void TransferNlp::reset(const Slopes& start, const Slopes& half_width, double time_scale) {
  start_ = start;
  half_width_ = half_width;
  time_scale_ = time_scale > 0.0 && std::isfinite(time_scale) ? time_scale : 1.0;
  cache_valid_ = false;
  best_time_ = kNoTime;
  evaluations_ = 0;
  solver_return_ = Ipopt::UNASSIGNED;
  jac_u_.resize(constraints_.jacobian_nonzeros());
}

Slopes TransferNlp::unscale(const Ipopt::Number* y) const {
  Slopes u(half_width_.size());
  for (int i = 0; i < u.size(); ++i) u[i] = y[i] * half_width_[i];
  return u;
}

double TransferNlp::timed(const Slopes& u) {
  const double t = objective_.time(u);
  ++evaluations_;
  if (std::isfinite(t) && t < best_time_ && objective_.certified(u)) {
    best_time_ = t;
    best_u_ = u;
  }
  return t;
}

double TransferNlp::objective_at(const Ipopt::Number* y) {
  const int dimension = static_cast<int>(half_width_.size());
  if (cache_valid_ && std::equal(y, y + dimension, cached_y_.begin())) return cached_time_;
  cached_y_.resize(dimension);
  std::copy(y, y + dimension, cached_y_.begin());
  cached_time_ = timed(unscale(y));
  cache_valid_ = true;
  return cached_time_;
}

bool TransferNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                               IndexStyleEnum& index_style) {
  n = static_cast<Ipopt::Index>(half_width_.size());
  m = constraints_.count();
  nnz_jac_g = constraints_.jacobian_nonzeros();
  nnz_h_lag = 0;  // limited-memory Hessian
  index_style = C_STYLE;
  return true;
}

bool TransferNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                                  Ipopt::Number* g_l, Ipopt::Number* g_u) {
  for (int i = 0; i < n; ++i) {
    x_l[i] = -1.0;
    x_u[i] = 1.0;
  }
  std::copy(constraints_.lower().begin(), constraints_.lower().begin() + m, g_l);
  std::copy(constraints_.upper().begin(), constraints_.upper().begin() + m, g_u);
  return true;
}

bool TransferNlp::get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*,
                                     Ipopt::Index, bool, Ipopt::Number*) {
  for (int i = 0; i < n; ++i) x[i] = start_[i] / half_width_[i];
  return true;
}

bool TransferNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  const ReleasedIpoptLock unlocked;
  const double t = objective_at(x);
  if (!std::isfinite(t)) return false;  // Ipopt cuts the step back
  obj_value = t / time_scale_;
  return true;
}

bool TransferNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) {
  const ReleasedIpoptLock unlocked;
  // The exact gradient of T*(u) (toppra_sensitivity.hpp), chained through the scaling y = u / w.
  const Slopes u = unscale(x);
  Slopes du = Slopes::Zero(u.size());
  const double t = objective_.time_and_gradient(u, du);
  ++evaluations_;
  if (!std::isfinite(t)) return false;
  for (int i = 0; i < n; ++i) grad_f[i] = du[i] * half_width_[i] / time_scale_;
  return true;
}

bool TransferNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) {
  const ReleasedIpoptLock unlocked;
  constraints_.evaluate(unscale(x), g);
  return true;
}

bool TransferNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index nele_jac,
                             Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  const ReleasedIpoptLock unlocked;
  if (values == nullptr) {
    std::copy(constraints_.jacobian_rows().begin(), constraints_.jacobian_rows().end(), iRow);
    std::copy(constraints_.jacobian_cols().begin(), constraints_.jacobian_cols().end(), jCol);
    return true;
  }
  constraints_.jacobian(unscale(x), jac_u_.data());
  const std::vector<int>& cols = constraints_.jacobian_cols();
  for (int e = 0; e < nele_jac; ++e) values[e] = jac_u_[e] * half_width_[cols[e]];  // d/dy = d/du · w
  return true;
}

void TransferNlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index, const Ipopt::Number*,
                                    const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*,
                                    const Ipopt::Number*, Ipopt::Number, const Ipopt::IpoptData*,
                                    Ipopt::IpoptCalculatedQuantities*) {
  solver_return_ = status;
}

}  // namespace robotour
