#pragma once
// The path-shape optimisation of one transfer as an Ipopt problem (docs/path_optimisers.md): minimise the
// TOPP-RA time T*(u) over the 2·dof Hermite end slopes u, inside a box, subject to path-geometry
// constraints sampled along s (joint limits, obstacle planes). T*(u) is an exact inner solve with
// kinks where the active set changes; its gradient is exact along the active branches
// (toppra_sensitivity.hpp) and the Hessian is Ipopt's limited-memory approximation. Variables are scaled by the box half-widths
// and the objective by a reference time so that Ipopt sees O(1) numbers.
#include <coin/IpReturnCodes.hpp>
#include <coin/IpTNLP.hpp>
#include <mutex>
#include <string>
#include <vector>

#include "solvers/path/hermite_path.hpp"
#include "solvers/transfer/sampled_constraints.hpp"
#include "solvers/transfer/slope_evaluator.hpp"

namespace robotour {

// MUMPS, Ipopt's only linear solver on Debian, is not thread-safe. Every call into Ipopt
// (creating an application, setting options, OptimizeTNLP) holds this process-wide mutex, and the
// TNLP callbacks release it while they run, so the expensive part (TOPP-RA solves inside the
// callbacks) runs in parallel across solver objects while Ipopt's own code is serialised.
std::mutex& ipopt_mutex();

// Inside a TNLP callback the calling thread holds ipopt_mutex() (taken around OptimizeTNLP); a
// callback declares one of these to give it up while its own code runs.
struct ReleasedIpoptLock {
  ReleasedIpoptLock() { ipopt_mutex().unlock(); }
  ~ReleasedIpoptLock() { ipopt_mutex().lock(); }
  ReleasedIpoptLock(const ReleasedIpoptLock&) = delete;
  ReleasedIpoptLock& operator=(const ReleasedIpoptLock&) = delete;
};

// Ipopt's return status in words, for messages (an invalid number means a start path without a
// time law here; other callers say what it means for them).
const char* ipopt_status_name(Ipopt::ApplicationReturnStatus s);

// One Ipopt run: reset() before each start; the object is reused for every start and pair.
class TransferNlp : public Ipopt::TNLP {
 public:
  TransferNlp(SlopeEvaluator& objective, const SampledConstraints& constraints);

  // Starts from u = `start` (inside the box |u_i| ≤ half_width_i); objective = T / time_scale.
  // Candidates for best() must pass the verification's certified geometry check, so a best point
  // is never lost between constraint samples.
  void reset(const Slopes& start, const Slopes& half_width, double time_scale);

  // Best point evaluated during the run whose geometry holds on the check grid.
  bool has_best() const { return best_time_ < kNoTime; }
  const Slopes& best() const { return best_u_; }
  double best_time() const { return best_time_; }
  int evaluations() const { return evaluations_; }
  Ipopt::SolverReturn solver_return() const { return solver_return_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda, Ipopt::Number obj_value,
                         const Ipopt::IpoptData* ip_data, Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  static constexpr double kNoTime = 1e300;

  Slopes unscale(const Ipopt::Number* y) const;
  double timed(const Slopes& u);  // T*(u), counted, best point tracked
  double objective_at(const Ipopt::Number* y);  // cached per point

  SlopeEvaluator& objective_;
  const SampledConstraints& constraints_;
  Slopes start_{}, half_width_{};
  double time_scale_ = 1.0;
  Slopes cached_y_{};
  double cached_time_ = 0.0;
  bool cache_valid_ = false;
  Slopes best_u_{};
  double best_time_ = kNoTime;
  int evaluations_ = 0;
  Ipopt::SolverReturn solver_return_ = Ipopt::UNASSIGNED;
  mutable std::vector<double> jac_u_;  // Jacobian values w.r.t. u, before scaling
};

}  // namespace robotour
