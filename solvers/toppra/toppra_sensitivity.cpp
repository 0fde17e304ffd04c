#include "solvers/toppra/toppra_sensitivity.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "solvers/robot/fused_path_dynamics.hpp"
#include "solvers/robot/path_terms_buffer.hpp"
#include "solvers/toppra/torque_rows.hpp"

namespace robotour {

namespace {
using Source = Toppra::BoundSource;
using Kind = Toppra::BoundSource::Kind;
// Forward-difference step of the path dynamics along a basis direction (radians per unit slope;
// the cubic's basis functions are at most 4/27 in q, the B-spline's weights at most 1). RNEA is analytic, and m, c are linear in q'' and at
// most quadratic in q', so the truncation error (~ε·curvature) and the rounding (~1e-16/ε) are
// both ~1e-9 relative. Forward differences take 1 + 2·dof kernel points per node instead of the
// 4·dof of central ones (which were ~1e-10): the gradient costs 1.4× less (bench/log/transfer_solver.md,
// "coarse starts, fine polish, forward-difference dynamics").
constexpr double kDynamicsStep = 1e-7;
using detail::Basis;

// The Hermite basis functions of the end slopes at s, with their first two derivatives.
std::array<Basis, 2> basis_at(double s) {
  const double s2 = s * s;
  return {Basis{s2 * s - 2.0 * s2 + s, 3.0 * s2 - 4.0 * s + 1.0, 6.0 * s - 4.0},  // h10, h10', h10''
          Basis{s2 * s - s2, 3.0 * s2 - 2.0 * s, 6.0 * s - 2.0}};                 // h11, h11', h11''
}

// Whether joint 0 turns about the direction of gravity (or there is none): then the path dynamics
// do not depend on q_0. The tolerance admits the rounding of a URDF's axis, not a tilted base.
constexpr double kParallelTolerance = 1e-12;
bool turns_about_gravity(const RobotModel& model) {
  const Vec3 axis = model.joints[0].rotation * model.joints[0].axis;
  return axis.cross(model.gravity).norm() <= kParallelTolerance * model.gravity.norm();
}

// The weights of the B-spline with k interior knots at s, for each of its 2 + k parameter blocks:
// a one-joint path with that block's parameter 1 and everything else 0 (q(s) is linear in qa, qb
// and u, the same for every joint).
template <int kBlocks>
std::array<Basis, kBlocks> spline_basis_at(double s) {
  std::array<Basis, kBlocks> out;
  const JointVec zero = joint_values({0.0});
  for (int i = 0; i < kBlocks; ++i) {
    Slopes u = Slopes::Zero(kBlocks);
    u[i] = 1.0;
    JointVec q, dq, ddq;
    HermitePath(zero, zero, u).evaluate(s, q, dq, ddq);
    out[static_cast<std::size_t>(i)] = Basis{q[0], dq[0], ddq[0]};
  }
  return out;
}

}  // namespace

template <int kDof, int kBlocks>
void detail::SensitivityPass<kDof, kBlocks>::basis_for(int n) {
  if (basis_intervals_ == n) return;
  basis_intervals_ = n;
  step_.resize(static_cast<std::size_t>(n) + 1);
  ratio_.resize(step_.size());
  const double ds = 1.0 / n;
  for (int k = 0; k <= n; ++k) {
    if constexpr (kBlocks == 2) {
      step_[k] = basis_at(k * ds);
      ratio_[k] = basis_at(static_cast<double>(k) / n);
    } else {
      step_[k] = ratio_[k] = spline_basis_at<kBlocks>(k * ds);
    }
  }
}

// T depends on x_1..x_N−1 only. x_k+1 is the recorded end of K_k+1 or a row of stage k; an end of
// K_k is the velocity bound (no dynamics), a pure row of stage k (and the ends of K_k+1 in its y
// term), or the crossing of two lines of stage k (a line may be an end of K_k+1). Marks only go
// from k to k + 1, so one ascending sweep sees every mark before it is read. The dynamics
// derivatives are needed at the nodes of marked stages only: on a path that cruises at the
// velocity bound the interior nodes need none, and the kernel runs on the rest alone.
template <int kDof, int kBlocks>
void detail::SensitivityPass<kDof, kBlocks>::mark_needed(const Toppra& toppra) {
  const auto steps = toppra.step_sources();
  const auto his = toppra.hi_sources();
  const auto los = toppra.lo_sources();
  const int n = static_cast<int>(steps.size());
  stage_.assign(n, 0);
  need_hi_.assign(n + 1, 0);
  need_lo_.assign(n + 1, 0);
  for (int k = 0; k < n; ++k) {
    if (steps[k] == Toppra::kFromHi) need_hi_[k + 1] = 1;
    else if (steps[k] == Toppra::kFromLo) need_lo_[k + 1] = 1;
    else stage_[k] = 1;
  }
  velocity_.assign(n + 1, 0);
  auto mark = [&](const Source& src, int k) {
    if (src.kind == Kind::velocity) velocity_[k] = 1;
    if (src.kind == Kind::pure_row) {
      stage_[k] = 1;
      need_lo_[k + 1] = need_hi_[k + 1] = 1;
    } else if (src.kind == Kind::crossing) {
      stage_[k] = 1;
      if (src.lower == kRows) need_lo_[k + 1] = 1;
      if (src.upper == kRows) need_hi_[k + 1] = 1;
    }
  };
  for (int k = 0; k < n; ++k) {
    if (need_hi_[k]) mark(his[k], k);
    if (need_lo_[k]) mark(los[k], k);
  }
  node_.assign(n + 1, 0);
  for (int k = 0; k < n; ++k)
    if (stage_[k]) node_[k] = node_[k + 1] = 1;
}

// The parameter derivatives of m, c, g at the needed nodes are forward differences of the fused
// kernel along each basis direction: lane i moves joint j = i mod dof by ε·h(s) in q, ε·h'(s) in q'
// and ε·h''(s) in q'', h the weight of block i / dof (the cubic: h10 for ra, h11 for rb; the
// B-spline: its weights, basis_for). The kernel runs on a copy of the model
// without Coulomb friction: its sign(q') term is constant along u (zero derivative) but would
// jump between the samples where q'_j crosses 0. Without Coulomb friction the model is smooth
// already, and the grid's own m, c, g (the same kernel, lane by lane, on the same samples) are the
// unperturbed values: only the 2·dof moved samples per node are run (1/(1 + 2·dof) less).
//
// When joint 0 turns about the direction of gravity, m, c and g do not depend on q_0 (turning the
// whole arm about a vertical axis changes neither its inertia nor its potential energy), so ra_0
// and rb_0 (and every block's joint-0 lane) act through q'_0 and q''_0 alone, on which m and c
// depend linearly and quadratically: one sample moved by ε in both gives M e_0 (the change of m)
// and M e_0 + 2Γ(q', e_0) (of c), and every joint-0 lane follows from them. That is
// blocks·(dof − 1) + 1 samples per node (2·dof − 1 for the cubic).
template <int kDof, int kBlocks>
void detail::SensitivityPass<kDof, kBlocks>::sample_dynamics(const RobotModel& model, const FusedPathDynamics& smooth,
                                                    const PathGrid& grid) {
  const int n = grid.intervals();
  base_from_grid_ = grid.fused() && !model.coulomb.any();
  yaw_free_ = turns_about_gravity(model);
  // The kernel's samples per node: the node itself when the grid's values cannot be used (on the
  // smooth model), then the lanes in order, without the joint-0 lanes of blocks 1.. when they are
  // folded into lane 0. Folded, lane b·dof + j (j > 0) is then sample b·dof + j − b after the
  // unmoved ones; unfolded, sample b·dof + j.
  const int unmoved = base_from_grid_ ? 0 : 1;  // samples before the first moved one
  const int folded = yaw_free_ ? 1 : 0;
  per_node_ = unmoved + kSlopes - folded * (kBlocks - 1);
  basis_for(n);
  slot_.assign(n + 1, -1);
  int needed = 0;
  for (int k = 0; k <= n; ++k)
    if (node_[k]) slot_[k] = needed++;
  buffer_.resize(kDof, std::max(1, needed * per_node_));
  using T = PathTermsBuffer;
  const double e = kDynamicsStep;
  for (int k = 0; k <= n; ++k) {
    if (slot_[k] < 0) continue;
    const NodeBasis& b = step_[k];
    for (int j = 0; j < kDof; ++j) {
      const double q = grid.q(j)[k], dq = grid.dq(j)[k], ddq = grid.ddq(j)[k];  // the path at node k
      double* rq = buffer_.row(T::kQ, j) + slot_[k] * per_node_;
      double* rdq = buffer_.row(T::kDq, j) + slot_[k] * per_node_;
      double* rddq = buffer_.row(T::kDdq, j) + slot_[k] * per_node_;
      std::fill(rq, rq + per_node_, q);
      std::fill(rdq, rdq + per_node_, dq);
      std::fill(rddq, rddq + per_node_, ddq);
      for (int side = 0; side < kBlocks; ++side) {  // ra_j, rb_j, then the offsets d_i,j
        if (yaw_free_ && j == 0) {  // the folded lane: q'_0 and q''_0 by ε, q_0 as it is
          if (side == 0) {
            rdq[unmoved] += e;
            rddq[unmoved] += e;
          }
          continue;
        }
        const int point = unmoved + side * kDof + j - side * folded;
        rq[point] += e * b[side].h;
        rdq[point] += e * b[side].dh;
        rddq[point] += e * b[side].ddh;
      }
    }
  }
  if (needed > 0) buffer_.evaluate(smooth);
}

// d(m, c, g at node k, joint j)/du as three lane vectors, from the samples (sample_dynamics).
template <int kDof, int kBlocks>
void detail::SensitivityPass<kDof, kBlocks>::node_derivatives(const PathGrid& grid, int k, int j, Lanes& dm, Lanes& dc,
                                                     Lanes& dg) const {
  using T = PathTermsBuffer;
  const int unmoved = base_from_grid_ ? 0 : 1;
  const int folded = yaw_free_ ? 1 : 0;
  const double inv = 1.0 / kDynamicsStep;
  const int base = slot_[k] * per_node_;
  const double* om = buffer_.row(T::kM, j) + base;
  const double* oc = buffer_.row(T::kC, j) + base;
  const double* og = buffer_.row(T::kG, j) + base;
  const double m0 = base_from_grid_ ? grid.m(j)[k] : om[0];  // the unperturbed node
  const double c0 = base_from_grid_ ? grid.c(j)[k] : oc[0];
  const double g0 = base_from_grid_ ? grid.g(j)[k] : og[0];
  for (int i = 0; i < kDof; ++i) {  // ra lanes: samples unmoved + i
    dm[i] = (om[unmoved + i] - m0) * inv;
    dc[i] = (oc[unmoved + i] - c0) * inv;
    dg[i] = (og[unmoved + i] - g0) * inv;
  }
  for (int i = kDof; i < kSlopes; ++i) {  // the later blocks' lanes (joint 0's replaced below when folded)
    const int at = unmoved + i - (i / kDof) * folded;
    dm[i] = (om[at] - m0) * inv;
    dc[i] = (oc[at] - c0) * inv;
    dg[i] = (og[at] - g0) * inv;
  }
  if (!yaw_free_) return;
  const double mass_column = dm[0];       // (M e_0)_j
  const double coriolis = dc[0] - dm[0];  // 2Γ(q', e_0)_j
  const NodeBasis& b = ratio_[k];
  for (int side = 0; side < kBlocks; ++side) {
    dm[side * kDof] = b[side].dh * mass_column;
    dc[side * kDof] = b[side].dh * coriolis + b[side].ddh * mass_column;
    dg[side * kDof] = 0.0;
  }
}

// The rows of stage k as lines in y (line_of), and the adjoint of such a line sent to its row.
template <int kDof, int kBlocks>
void detail::SensitivityPass<kDof, kBlocks>::row_adjoint(int k, int index, double ap, double aq, double ar) {
  const int j = index / Toppra::kRowsPerJoint, which = index % Toppra::kRowsPerJoint;
  const double sign = which % 2 == 0 ? 1.0 : -1.0;  // rows 1 and 3 are the lower bounds: −p, −q
  const double h = half_step_inverse_;
  // torque_rows: rows 0, 1 read node k (p = ±m0 h, q = ±(c0 − m0 h), r = tb ∓ g0), rows 2, 3
  // node k + 1 (p = ±(m1 h + c1), q = ∓m1 h, r = tb ∓ g1).
  const int node = which < 2 ? k : k + 1;
  const std::size_t at = static_cast<std::size_t>(node) * kDof + j;
  adj_m_[at] += sign * (ap - aq) * h;
  adj_c_[at] += sign * (which < 2 ? aq : ap);
  adj_g_[at] -= sign * ar;
}

template <int kDof, int kBlocks>
void detail::SensitivityPass<kDof, kBlocks>::line_adjoint(int k, int index, double a_r, double a_q, double& bound_adjoint) {
  if (index == kRows) {  // the end of K_k+1: (bound, 0)
    bound_adjoint += a_r;
    return;
  }
  const Row& row = stage_rows(k)[index];
  const double lr = row.r / row.p, lq = row.q / row.p;  // R = r/p, Q = q/p
  row_adjoint(k, index, -(lr * a_r + lq * a_q) / row.p, a_q / row.p, a_r / row.p);
}

// The reverse sweep. The value passes replay the recorded branches in doubles (the same
// operations as Toppra's, so T is its greedy time); the adjoints of T then run back through the
// forward steps (k descending) and the ends of the controllable sets (k ascending: an end of K_k
// feeds only K_k−1's ends and the step into k), collecting dT/dm, dT/dc, dT/dg at the nodes and
// dT/dx_vel; the gradient is their product with the slope derivatives of the node terms. This
// replaces 2·dof-wide tangents through every operation of the passes.
template <int kDof, int kBlocks>
bool detail::SensitivityPass<kDof, kBlocks>::gradient(const RobotModel& model, const FusedPathDynamics& smooth,
                                             const PathGrid& grid, const Toppra& toppra, double& time, Slopes& grad) {
  constexpr int kPerJoint = Toppra::kRowsPerJoint;
  if (model.viscous.any()) return false;
  const auto steps = toppra.step_sources();
  const auto his = toppra.hi_sources();
  const auto los = toppra.lo_sources();
  const int n = static_cast<int>(steps.size());
  if (n < 1 || grid.intervals() != n) return false;
  mark_needed(toppra);
  sample_dynamics(model, smooth, grid);  // the path's q, q', q'' at the nodes are the grid's
  const double ds = 1.0 / n;
  half_step_inverse_ = 0.5 * n;

  // The velocity bound x_vel = min_j q̇_b,j² / q'_j² where a needed end uses it (the value
  // kernel's order: the first minimum), and its joint.
  x_vel_.assign(n + 1, 0.0);
  x_vel_joint_.assign(n + 1, -1);
  for (int k = 0; k <= n; ++k) {
    if (!velocity_[k]) continue;
    double best = std::numeric_limits<double>::infinity();
    for (int j = 0; j < kDof; ++j) {
      const double d = grid.dq(j)[k];
      if (d != 0.0) {
        const double xv = model.velocity_limits[j] * model.velocity_limits[j] / (d * d);
        if (xv < best) {
          best = xv;
          x_vel_joint_[k] = j;
        }
      }
    }
    x_vel_[k] = best;
  }

  // Rows of the needed stages, from the grid's m, c, g (torque_rows, the value kernel's formula).
  rows_.resize(static_cast<std::size_t>(n) * kRows);
  auto build_rows = [&](int k) {
    for (int j = 0; j < kDof; ++j)
      torque_rows<double>(grid.m(j)[k], grid.c(j)[k], grid.g(j)[k], grid.m(j)[k + 1], grid.c(j)[k + 1],
                          grid.g(j)[k + 1], model.torque_limits[j], half_step_inverse_, stage_rows(k) + kPerJoint * j);
  };
  auto line_of_row = [&](int k, int index, double bound) -> std::pair<double, double> {  // (R, Q)
    if (index == kRows) return {bound, 0.0};
    const Row& row = stage_rows(k)[index];
    return {row.r / row.p, row.q / row.p};
  };
  // A pure row's y term max(p·ylo, p·yhi): whether it is at the upper end of K_k+1.
  auto y_at_hi = [&](int k, const Row& row) { return row.p * lo_[k + 1] < row.p * hi_[k + 1]; };
  auto bound = [&](const Source& src, int k) -> double {
    switch (src.kind) {
      case Kind::zero: return 0.0;
      case Kind::velocity: return x_vel_[k];
      case Kind::pure_row: {  // q·x ≤ r − max(p·ylo, p·yhi)
        const Row& row = stage_rows(k)[src.lower];
        const double y_term = row.p != 0.0 ? row.p * (y_at_hi(k, row) ? hi_[k + 1] : lo_[k + 1]) : 0.0;
        return (row.r - y_term) / row.q;
      }
      case Kind::crossing: {
        const auto [lr, lq] = line_of_row(k, src.lower, lo_[k + 1]);
        const auto [ur, uq] = line_of_row(k, src.upper, hi_[k + 1]);
        return (ur - lr) / (uq - lq);
      }
    }
    return std::numeric_limits<double>::quiet_NaN();
  };

  // Values: the ends of K_k (k descending; those T does not depend on are not computed), then the
  // forward steps and T = Σ 2Δs / (√x_k + √x_k+1).
  lo_.assign(n + 1, 0.0);
  hi_.assign(n + 1, 0.0);
  for (int k = n - 1; k >= 0; --k) {
    if (stage_[k]) build_rows(k);
    if (need_hi_[k]) hi_[k] = bound(his[k], k);
    if (need_lo_[k]) lo_[k] = bound(los[k], k);
  }
  x_.assign(n + 1, 0.0);
  for (int k = 0; k + 1 < n; ++k) {  // x_N = 0: K_N = {0}, exactly at rest
    const int src = steps[k];
    if (src == Toppra::kFromHi) {
      x_[k + 1] = hi_[k + 1];
    } else if (src == Toppra::kFromLo) {
      x_[k + 1] = lo_[k + 1];
    } else {  // a row of stage k: mark_needed marked the stage, its rows are built
      const auto [r, q] = line_of_row(k, src, 0.0);
      x_[k + 1] = r - q * x_[k];
    }
  }
  root_.assign(n + 1, 0.0);  // √x, whose derivative at the ends (x ≡ 0) is 0
  for (int k = 0; k <= n; ++k) root_[k] = x_[k] > 0.0 ? std::sqrt(x_[k]) : 0.0;
  double total = 0.0;
  for (int k = 0; k < n; ++k) total += 2.0 * ds / (root_[k] + root_[k + 1]);
  time = total;
  if (!std::isfinite(time)) return false;

  // Adjoints of T: √x_k, then x_k.
  adj_x_.assign(n + 1, 0.0);
  for (int k = 0; k < n; ++k) {
    const double sum = root_[k] + root_[k + 1];
    const double d = -2.0 * ds / (sum * sum);
    if (x_[k] > 0.0) adj_x_[k] += d / (2.0 * root_[k]);
    if (x_[k + 1] > 0.0) adj_x_[k + 1] += d / (2.0 * root_[k + 1]);
  }
  adj_x_[0] = adj_x_[n] = 0.0;  // x_0 = x_N = 0 are constants
  adj_lo_.assign(n + 1, 0.0);
  adj_hi_.assign(n + 1, 0.0);
  adj_m_.assign(static_cast<std::size_t>(n + 1) * kDof, 0.0);
  adj_c_.assign(adj_m_.size(), 0.0);
  adj_g_.assign(adj_m_.size(), 0.0);
  adj_x_vel_.assign(n + 1, 0.0);
  // The forward steps, back from the last: x_k+1 = R − Q·x_k of a stage-k row, or an end of K_k+1.
  for (int k = n - 2; k >= 0; --k) {
    const double a = adj_x_[k + 1];
    if (a == 0.0) continue;
    const int src = steps[k];
    if (src == Toppra::kFromHi) {
      adj_hi_[k + 1] += a;
    } else if (src == Toppra::kFromLo) {
      adj_lo_[k + 1] += a;
    } else {
      const Row& row = stage_rows(k)[src];
      adj_x_[k] -= row.q / row.p * a;
      double unused = 0.0;  // a stage row, never the end of K_k+1
      line_adjoint(k, src, a, -x_[k] * a, unused);
    }
  }
  // The ends of K_k, k ascending.
  auto end_adjoint = [&](const Source& src, int k, double b, double a) {  // b: the end's value
    switch (src.kind) {
      case Kind::zero: return;
      case Kind::velocity: adj_x_vel_[k] += a; return;
      case Kind::pure_row: {  // B = (r − Y)/q, Y = p·(an end of K_k+1) or 0
        const Row& row = stage_rows(k)[src.lower];
        const double a_y = -a / row.q;
        double a_p = 0.0;
        if (row.p != 0.0) {
          const bool at_hi = y_at_hi(k, row);
          a_p = a_y * (at_hi ? hi_[k + 1] : lo_[k + 1]);
          (at_hi ? adj_hi_[k + 1] : adj_lo_[k + 1]) += a_y * row.p;
        }
        row_adjoint(k, src.lower, a_p, -b * a / row.q, a / row.q);
        return;
      }
      case Kind::crossing: {  // B = (R_u − R_l) / (Q_u − Q_l)
        const double d = line_of_row(k, src.upper, hi_[k + 1]).second - line_of_row(k, src.lower, lo_[k + 1]).second;
        line_adjoint(k, src.lower, -a / d, b * a / d, adj_lo_[k + 1]);
        line_adjoint(k, src.upper, a / d, -b * a / d, adj_hi_[k + 1]);
        return;
      }
    }
  };
  for (int k = 0; k < n; ++k) {
    if (need_hi_[k] && adj_hi_[k] != 0.0) end_adjoint(his[k], k, hi_[k], adj_hi_[k]);
    if (need_lo_[k] && adj_lo_[k] != 0.0) end_adjoint(los[k], k, lo_[k], adj_lo_[k]);
  }

  // dT/du: the node adjoints times the slope derivatives of m, c, g, and the velocity bounds' q'.
  Lanes g = Lanes::Zero();
  for (int k = 0; k <= n; ++k) {
    if (slot_[k] >= 0) {
      for (int j = 0; j < kDof; ++j) {
        const std::size_t at = static_cast<std::size_t>(k) * kDof + j;
        if (adj_m_[at] == 0.0 && adj_c_[at] == 0.0 && adj_g_[at] == 0.0) continue;
        Lanes dm, dc, dg;
        node_derivatives(grid, k, j, dm, dc, dg);
        g += adj_m_[at] * dm + adj_c_[at] * dc + adj_g_[at] * dg;
      }
    }
    const int j = x_vel_joint_[k];
    if (adj_x_vel_[k] != 0.0 && j >= 0) {  // x_vel = q̇_b² / q'_j², q'_j linear in joint j's lanes
      const double d = grid.dq(j)[k];
      const double dx = -2.0 * x_vel_[k] / d * adj_x_vel_[k];
      const NodeBasis& b = step_[k];
      for (int side = 0; side < kBlocks; ++side) g[side * kDof + j] += dx * b[side].dh;
    }
  }
  grad.resize(kSlopes);
  for (int i = 0; i < kSlopes; ++i) grad[i] = g[i];
  for (double d : grad)
    if (!std::isfinite(d)) return false;
  return true;
}

static_assert(kMinDof == 3 && kMaxDof == 7, "one SensitivityPass per joint count");

namespace {
// One pass per parameter count a path of kDof joints can have: the cubic's 2 blocks up to what
// Slopes holds (HermitePath::max_interior_knots).
template <int kDof, int kBlocks = 2>
std::unique_ptr<detail::SensitivityPassBase> make_pass_for(int blocks) {
  if (blocks == kBlocks) return std::make_unique<detail::SensitivityPass<kDof, kBlocks>>();
  if constexpr (kBlocks * kDof + kDof <= kMaxSlopes) {
    return make_pass_for<kDof, kBlocks + 1>(blocks);
  } else {
    throw std::logic_error("ToppraSensitivity: unsupported interior knots " + std::to_string(blocks - 2));
  }
}
std::unique_ptr<detail::SensitivityPassBase> make_pass(int dof, int blocks) {
  switch (dof) {
    case 3: return make_pass_for<3>(blocks);
    case 4: return make_pass_for<4>(blocks);
    case 5: return make_pass_for<5>(blocks);
    case 6: return make_pass_for<6>(blocks);
    case 7: return make_pass_for<7>(blocks);
    default: throw std::logic_error("ToppraSensitivity: unsupported joint count " + std::to_string(dof));
  }
}
}  // namespace

bool ToppraSensitivity::gradient(const RobotModel& model, const PathGrid& grid, const Toppra& toppra, double& time,
                                 Slopes& grad, const FusedPathDynamics* kept, int interior_knots) {
  if (!kept) {
    const FusedPathDynamics built(model, false);
    return gradient(model, grid, toppra, time, grad, &built, interior_knots);
  }
  const int blocks = 2 + interior_knots;
  if (!pass_ || pass_dof_ != model.dof() || pass_blocks_ != blocks) {
    pass_ = make_pass(model.dof(), blocks);
    pass_dof_ = model.dof();
    pass_blocks_ = blocks;
  }
  return pass_->gradient(model, *kept, grid, toppra, time, grad);
}

}  // namespace robotour
