#pragma once
// The free-path minimum-time transfer as an Ipopt problem by multiple shooting
// (docs/collocation.md):
//
//   minimise T over T, the knot states x_i = (q_i, q̇_i), i = 0..K, and the interval torques τ_i,
//   subject to  shooting_step(x_i, τ_i, T/K) − x_i+1 = 0          (the dynamics, i = 0..K−1)
//               x_0 = (qa, 0), x_K = (qb, 0)                        (rest at both ends)
//               |τ_i| ≤ τ_b, |q̇_i| ≤ q̇_b, lower ≤ q_i ≤ upper      (bounds at the knots)
//               |q̇| ≤ q̇_b and the planes at each interval's midpoint too (between the knots a
//               joint speed can peak and the tip can bulge towards a plane)
//               every plane keeps every guarded point out at the interior knots, with the
//               clearance of the Hermite path at s = i/K (path_geometry.hpp).
//
// Variables are scaled: T by the warm start's time, τ by the torque bounds. The defect Jacobian
// comes from central differences of the shooting step (its 3·dof + 1 inputs per interval); the
// Hessian is Ipopt's limited-memory approximation.
#include <coin/IpTNLP.hpp>
#include <vector>

#include "solvers/robot/robot_model.hpp"
#include "solvers/transfer/collocation/collocation_types.hpp"
#include "solvers/transfer/collocation/shooting_step.hpp"
#include "solvers/transfer/path_geometry.hpp"

namespace robotour {

class CollocationNlp : public Ipopt::TNLP {
 public:
  // `warm` has settings.intervals intervals and runs from qa to qb.
  CollocationNlp(const RobotModel& model, const PathGeometry& geometry, const ArmTrajectory& warm,
                 const CollocationSettings& settings);

  // The last point Ipopt reported (finalize_solution), unscaled.
  const ArmTrajectory& solution() const { return solution_; }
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
  // Variable layout: [T/T0, x_0 .. x_K (2·dof each), τ_0/τ_b .. τ_K−1/τ_b (dof each)].
  int state_index(int knot) const { return 1 + knot * 2 * dof_; }
  int torque_index(int interval) const { return 1 + (intervals_ + 1) * 2 * dof_ + interval * dof_; }
  int variable_count() const { return torque_index(intervals_); }
  int defect_rows() const { return intervals_ * 2 * dof_; }
  int midpoint_rows() const { return intervals_ * dof_; }
  int midpoint_row(int interval) const { return defect_rows() + interval * dof_; }
  int plane_rows() const { return (intervals_ - 1) * plane_rows_per_knot_; }
  int midpoint_plane_row(int interval) const {
    return defect_rows() + midpoint_rows() + plane_rows() + interval * plane_rows_per_knot_;
  }
  int constraint_count() const { return midpoint_plane_row(intervals_); }
  // One interval's shooting outputs: the end state (2·dof), then the state at its midpoint
  // (q, then q̇), where the velocity bounds and the planes are imposed too.
  using IntervalOutputs = Eigen::VectorXd;
  IntervalOutputs outputs(const ArmState& x0, const JointVec& tau, double h) const;
  // Their central differences with respect to the interval's inputs (T, x_i, τ_i): 4·dof × (1 + 3·dof).
  Eigen::MatrixXd output_derivatives(const Ipopt::Number* v, int interval) const;
  ArmState state(const Ipopt::Number* v, int knot) const;
  JointVec torque(const Ipopt::Number* v, int interval) const;
  double knot_s(int knot) const { return static_cast<double>(knot) / intervals_; }

  const RobotModel& model_;
  const PathGeometry& geometry_;
  ArmTrajectory warm_;
  CollocationSettings settings_;
  int dof_, intervals_, plane_rows_per_knot_, half_substeps_;
  double time_scale_;
  ArmTrajectory solution_;
  Ipopt::SolverReturn solver_return_ = Ipopt::UNASSIGNED;
};

}  // namespace robotour
