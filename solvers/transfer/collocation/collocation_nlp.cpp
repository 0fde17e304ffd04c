#include "solvers/transfer/collocation/collocation_nlp.hpp"

#include <algorithm>
#include <cmath>

#include "solvers/transfer/transfer_nlp.hpp"

namespace robotour {

namespace {
// Central-difference steps of the defect Jacobian: relative to the variable (at least 1 in its
// scaled unit). The shooting step is smooth (Coulomb friction aside), so the truncation error
// (~step²) and the rounding error (~1e-16 / step) are both near 1e-10 here.
constexpr double kDifferenceStep = 1e-5;
// Ipopt's bound for "no bound": a larger magnitude is ignored.
constexpr double kIpoptInfinity = 1e19;
}  // namespace

CollocationNlp::IntervalOutputs CollocationNlp::outputs(const ArmState& x0, const JointVec& tau, double h) const {
  // Two halves of substeps/2 Runge–Kutta steps each (the same steps as one run of `substeps`).
  const ArmState mid = shooting_step(model_, x0, tau, 0.5 * h, half_substeps_);
  IntervalOutputs out(4 * dof_);
  out.head(2 * dof_) = shooting_step(model_, mid, tau, 0.5 * h, half_substeps_);
  out.tail(2 * dof_) = mid;
  return out;
}

Eigen::MatrixXd CollocationNlp::output_derivatives(const Ipopt::Number* v, int interval) const {
  const int width = 2 * dof_;
  const ArmState x0 = state(v, interval);
  const JointVec tau = torque(v, interval);
  const double h = v[0] * time_scale_ / intervals_;
  Eigen::MatrixXd d(4 * dof_, 1 + 3 * dof_);
  const double dt = kDifferenceStep * std::max(1.0, v[0]);
  d.col(0) = (outputs(x0, tau, (v[0] + dt) * time_scale_ / intervals_) -
              outputs(x0, tau, (v[0] - dt) * time_scale_ / intervals_)) / (2.0 * dt);
  for (int c = 0; c < width; ++c) {
    const double step = kDifferenceStep * std::max(1.0, std::abs(x0[c]));
    ArmState xp = x0, xm = x0;
    xp[c] += step;
    xm[c] -= step;
    d.col(1 + c) = (outputs(xp, tau, h) - outputs(xm, tau, h)) / (2.0 * step);
  }
  for (int c = 0; c < dof_; ++c) {  // in the scaled unit τ/τ_b
    JointVec tp = tau, tm = tau;
    tp[c] += kDifferenceStep * model_.torque_limits[c];
    tm[c] -= kDifferenceStep * model_.torque_limits[c];
    d.col(1 + width + c) = (outputs(x0, tp, h) - outputs(x0, tm, h)) / (2.0 * kDifferenceStep);
  }
  return d;
}

CollocationNlp::CollocationNlp(const RobotModel& model, const PathGeometry& geometry, const ArmTrajectory& warm,
                               const CollocationSettings& settings)
    : model_(model), geometry_(geometry), warm_(warm), settings_(settings), dof_(model.dof()),
      intervals_(warm.intervals()),
      plane_rows_per_knot_(static_cast<int>(geometry.obstacles().size()) * geometry.guarded_count()),
      half_substeps_(std::max(1, settings.substeps / 2)), time_scale_(warm.time > 0.0 ? warm.time : 1.0) {
  solution_ = warm_;
}

ArmState CollocationNlp::state(const Ipopt::Number* v, int knot) const {
  ArmState x(2 * dof_);
  std::copy(v + state_index(knot), v + state_index(knot) + 2 * dof_, x.data());
  return x;
}

JointVec CollocationNlp::torque(const Ipopt::Number* v, int interval) const {
  JointVec tau(dof_);
  for (int j = 0; j < dof_; ++j) tau[j] = v[torque_index(interval) + j] * model_.torque_limits[j];
  return tau;
}

bool CollocationNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                                  IndexStyleEnum& index_style) {
  n = variable_count();
  m = constraint_count();
  // Per defect row: T, the 2·dof state and dof torques of the interval, and −1 on x_i+1; per
  // midpoint row (speed or plane) the same without the −1; per knot plane row the knot's q.
  const int midpoint_planes = intervals_ * plane_rows_per_knot_;
  nnz_jac_g = defect_rows() * (1 + 3 * dof_ + 1) + (midpoint_rows() + midpoint_planes) * (1 + 3 * dof_) +
              plane_rows() * dof_;
  nnz_h_lag = 0;
  index_style = C_STYLE;
  return true;
}

bool CollocationNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                                     Ipopt::Number* g_l, Ipopt::Number* g_u) {
  std::fill(x_l, x_l + n, -kIpoptInfinity);
  std::fill(x_u, x_u + n, kIpoptInfinity);
  x_l[0] = 0.0;  // T > 0; a vanishing T would need unbounded torques, so the bound never binds
  for (int k = 0; k <= intervals_; ++k) {
    const int i = state_index(k);
    for (int j = 0; j < dof_; ++j) {
      x_l[i + j] = model_.lower[j];
      x_u[i + j] = model_.upper[j];
      x_l[i + dof_ + j] = -model_.velocity_limits[j];
      x_u[i + dof_ + j] = model_.velocity_limits[j];
    }
  }
  for (int j = 0; j < dof_; ++j) {  // rest at both ends, exactly on the end configurations
    x_l[state_index(0) + j] = x_u[state_index(0) + j] = warm_.q.front()[j];
    x_l[state_index(intervals_) + j] = x_u[state_index(intervals_) + j] = warm_.q.back()[j];
    x_l[state_index(0) + dof_ + j] = x_u[state_index(0) + dof_ + j] = 0.0;
    x_l[state_index(intervals_) + dof_ + j] = x_u[state_index(intervals_) + dof_ + j] = 0.0;
  }
  for (int k = 0; k < intervals_; ++k)
    for (int j = 0; j < dof_; ++j) {
      x_l[torque_index(k) + j] = -1.0;
      x_u[torque_index(k) + j] = 1.0;
    }
  std::fill(g_l, g_l + defect_rows(), 0.0);
  std::fill(g_u, g_u + defect_rows(), 0.0);
  for (int k = 0; k < intervals_; ++k)
    for (int j = 0; j < dof_; ++j) {
      g_l[midpoint_row(k) + j] = -model_.velocity_limits[j];
      g_u[midpoint_row(k) + j] = model_.velocity_limits[j];
    }
  const int planes = defect_rows() + midpoint_rows();  // the knots' plane rows, then the midpoints'
  std::fill(g_l + planes, g_l + m, -kIpoptInfinity);
  std::fill(g_u + planes, g_u + m, 0.0);
  return true;
}

bool CollocationNlp::get_starting_point(Ipopt::Index, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*,
                                        Ipopt::Index, bool, Ipopt::Number*) {
  x[0] = warm_.time / time_scale_;
  for (int k = 0; k <= intervals_; ++k)
    for (int j = 0; j < dof_; ++j) {
      x[state_index(k) + j] = warm_.q[k][j];
      x[state_index(k) + dof_ + j] = warm_.qd[k][j];
    }
  for (int k = 0; k < intervals_; ++k)
    for (int j = 0; j < dof_; ++j)
      x[torque_index(k) + j] = std::clamp(warm_.tau[k][j] / model_.torque_limits[j], -1.0, 1.0);
  return true;
}

bool CollocationNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  obj_value = x[0];
  return true;
}

bool CollocationNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Number* grad_f) {
  std::fill(grad_f, grad_f + n, 0.0);
  grad_f[0] = 1.0;
  return true;
}

bool CollocationNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) {
  const ReleasedIpoptLock unlocked;
  const double h = x[0] * time_scale_ / intervals_;
  for (int k = 0; k < intervals_; ++k) {
    const IntervalOutputs o = outputs(state(x, k), torque(x, k), h);
    const ArmState target = state(x, k + 1);
    for (int r = 0; r < 2 * dof_; ++r) g[k * 2 * dof_ + r] = o[r] - target[r];
    for (int j = 0; j < dof_; ++j) g[midpoint_row(k) + j] = o[3 * dof_ + j];
    const JointVec q_mid = o.segment(2 * dof_, dof_);
    int row = midpoint_plane_row(k);
    for (const PlaneObstacle& obstacle : geometry_.obstacles())
      for (int p = 0; p < geometry_.guarded_count(); ++p)
        g[row++] = geometry_.point_plane_value(obstacle, q_mid, knot_s(k) + 0.5 / intervals_, p);
  }
  int row = defect_rows() + midpoint_rows();
  for (int k = 1; k < intervals_; ++k) {
    const JointVec q = state(x, k).head(dof_);
    for (const PlaneObstacle& o : geometry_.obstacles())
      for (int p = 0; p < geometry_.guarded_count(); ++p) g[row++] = geometry_.point_plane_value(o, q, knot_s(k), p);
  }
  return true;
}

bool CollocationNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                                Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  const ReleasedIpoptLock unlocked;
  const int width = 2 * dof_;
  int e = 0;
  if (values == nullptr) {
    for (int k = 0; k < intervals_; ++k)
      for (int r = 0; r < width; ++r) {
        const int row = k * width + r;
        iRow[e] = row, jCol[e++] = 0;
        for (int c = 0; c < width; ++c) iRow[e] = row, jCol[e++] = state_index(k) + c;
        for (int c = 0; c < dof_; ++c) iRow[e] = row, jCol[e++] = torque_index(k) + c;
        iRow[e] = row, jCol[e++] = state_index(k + 1) + r;
      }
    for (int k = 0; k < intervals_; ++k)
      for (int j = 0; j < dof_; ++j) {
        const int row = midpoint_row(k) + j;
        iRow[e] = row, jCol[e++] = 0;
        for (int c = 0; c < width; ++c) iRow[e] = row, jCol[e++] = state_index(k) + c;
        for (int c = 0; c < dof_; ++c) iRow[e] = row, jCol[e++] = torque_index(k) + c;
      }
    int row = defect_rows() + midpoint_rows();
    for (int k = 1; k < intervals_; ++k)
      for (int p = 0; p < plane_rows_per_knot_; ++p, ++row)
        for (int c = 0; c < dof_; ++c) iRow[e] = row, jCol[e++] = state_index(k) + c;
    for (int k = 0; k < intervals_; ++k)
      for (int p = 0; p < plane_rows_per_knot_; ++p, ++row) {
        iRow[e] = row, jCol[e++] = 0;
        for (int c = 0; c < width; ++c) iRow[e] = row, jCol[e++] = state_index(k) + c;
        for (int c = 0; c < dof_; ++c) iRow[e] = row, jCol[e++] = torque_index(k) + c;
      }
    return true;
  }
  const double h = x[0] * time_scale_ / intervals_;
  std::vector<Eigen::MatrixXd> d(static_cast<std::size_t>(intervals_));
  std::vector<JointVec> q_mid(static_cast<std::size_t>(intervals_));
  for (int k = 0; k < intervals_; ++k) {
    const std::size_t ks = static_cast<std::size_t>(k);
    d[ks] = output_derivatives(x, k);
    for (int r = 0; r < width; ++r) {
      for (int c = 0; c < d[ks].cols(); ++c) values[e++] = d[ks](r, c);
      values[e++] = -1.0;
    }
    if (plane_rows_per_knot_ > 0) q_mid[ks] = outputs(state(x, k), torque(x, k), h).segment(width, dof_);
  }
  for (int k = 0; k < intervals_; ++k)
    for (int j = 0; j < dof_; ++j)
      for (int c = 0; c < d[static_cast<std::size_t>(k)].cols(); ++c) values[e++] = d[static_cast<std::size_t>(k)](3 * dof_ + j, c);
  for (int k = 1; k < intervals_; ++k) {
    const JointVec q = state(x, k).head(dof_);
    for (const PlaneObstacle& o : geometry_.obstacles())
      for (int p = 0; p < geometry_.guarded_count(); ++p) {
        const JointVec grad = geometry_.point_plane_gradient(o, q, p);
        for (int c = 0; c < dof_; ++c) values[e++] = grad[c];
      }
  }
  for (int k = 0; k < intervals_; ++k) {
    const std::size_t ks = static_cast<std::size_t>(k);
    for (const PlaneObstacle& o : geometry_.obstacles())
      for (int p = 0; p < geometry_.guarded_count(); ++p) {
        // d value / d inputs = ∇_q value(q_mid) · d q_mid / d inputs.
        const JointVec grad = geometry_.point_plane_gradient(o, q_mid[ks], p);
        const Eigen::RowVectorXd row = grad.transpose() * d[ks].middleRows(width, dof_);
        for (int c = 0; c < row.size(); ++c) values[e++] = row[c];
      }
  }
  return true;
}

void CollocationNlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index, const Ipopt::Number* x,
                                       const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*,
                                       const Ipopt::Number*, Ipopt::Number, const Ipopt::IpoptData*,
                                       Ipopt::IpoptCalculatedQuantities*) {
  solver_return_ = status;
  solution_.time = x[0] * time_scale_;
  for (int k = 0; k <= intervals_; ++k) {
    const ArmState s = state(x, k);
    solution_.q[k] = s.head(dof_);
    solution_.qd[k] = s.tail(dof_);
  }
  for (int k = 0; k < intervals_; ++k) solution_.tau[k] = torque(x, k);
}

}  // namespace robotour
