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
// the basis functions are at most 4/27 in q). RNEA is analytic, and m, c are linear in q'' and at
// most quadratic in q', so the truncation error (~ε·curvature) and the rounding (~1e-16/ε) are
// both ~1e-9 relative. Forward differences take 1 + 2·dof kernel points per node instead of the
// 4·dof of central ones (which were ~1e-10): the gradient costs 1.4× less (bench/RESULTS.md, v4).
constexpr double kDynamicsStep = 1e-7;
struct Basis {
  double h, dh, ddh;
};

// The four rows of `joint` on stage k (torque_rows, the value kernel's formula).
template <class Tangent>
void joint_rows(const RobotModel& model, const auto& p0, const auto& p1, int joint, double h, TorqueRow<Tangent>* rows) {
  torque_rows<Tangent>(p0.m[joint], p0.c[joint], p0.g[joint], p1.m[joint], p1.c[joint], p1.g[joint],
                       model.torque_limits[joint], h, rows);
}

// A row as a line in y: y ≤ r/p − (q/p)·x (p > 0) or y ≥ ... (p < 0); index `rows_per_stage` is
// the bound of K_k+1.
template <class Tangent>
struct Line {
  Tangent r, q;
};
// Whether joint 0 turns about the direction of gravity (or there is none): then the path dynamics
// do not depend on q_0. The tolerance admits the rounding of a URDF's axis, not a tilted base.
constexpr double kParallelTolerance = 1e-12;
bool turns_about_gravity(const RobotModel& model) {
  const Vec3 axis = model.joints[0].rotation * model.joints[0].axis;
  return axis.cross(model.gravity).norm() <= kParallelTolerance * model.gravity.norm();
}

template <class Tangent>
Line<Tangent> line_of(const TorqueRow<Tangent>* rows, int rows_per_stage, int index, const Tangent& bound) {
  if (index == rows_per_stage) return {bound, Tangent(0.0)};
  const TorqueRow<Tangent>& row = rows[index];
  return {row.r / row.p, row.q / row.p};
}
}  // namespace

// T depends on x_1..x_N−1 only. x_k+1 is the recorded end of K_k+1 or a row of stage k; an end of
// K_k is the velocity bound (no dynamics), a pure row of stage k (and the ends of K_k+1 in its y
// term), or the crossing of two lines of stage k (a line may be an end of K_k+1). Marks only go
// from k to k + 1, so one ascending sweep sees every mark before it is read. The dynamics
// derivatives are needed at the nodes of marked stages only: on a path that cruises at the
// velocity bound the interior nodes need none, and the kernel runs on the rest alone.
template <int kDof>
void detail::SensitivityPass<kDof>::mark_needed(const Toppra& toppra) {
  constexpr int kRows = Toppra::kRowsPerJoint * kDof;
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

// Values from `grid` (what Toppra solved on) and slope derivatives by forward differences of the
// fused kernel along each basis direction: lane i moves joint j = i mod dof by ε·h(s) in q, ε·h'(s)
// in q' and ε·h''(s) in q'', h = h10 for ra (i < dof) and h11 for rb. The kernel runs on a copy of
// the model without Coulomb friction: its sign(q') term is constant along u (zero derivative) but
// would jump between the samples where q'_j crosses 0. Without Coulomb friction the model is
// smooth already, and the grid's own m, c, g (the same kernel, lane by lane, on the same samples)
// are the unperturbed values: only the 2·dof moved samples per node are run (1/(1 + 2·dof) less).
//
// When joint 0 turns about the direction of gravity, m, c and g do not depend on q_0 (turning the
// whole arm about a vertical axis changes neither its inertia nor its potential energy), so ra_0
// and rb_0 act through q'_0 and q''_0 alone, on which m and c depend linearly and quadratically:
// one sample moved by ε in both gives M e_0 (the change of m) and M e_0 + 2Γ(q', e_0) (of c), and
// both lanes follow from them. That is 2·dof − 1 samples per node.
template <int kDof>
void detail::SensitivityPass<kDof>::differentiate_dynamics(const RobotModel& model, const FusedPathDynamics& smooth,
                                                           const PathGrid& grid) {
  const int n = grid.intervals();
  const bool base_from_grid = grid.fused() && !model.coulomb.any();
  const bool yaw_free = turns_about_gravity(model);
  // The kernel's samples per node: the node itself when the grid's values cannot be used (on the
  // smooth model), then slope lanes 0..2·dof−1 in order, without lane dof (rb_0) when it is folded
  // into lane 0. Lane i > dof is then sample i − 1 after the unmoved one.
  const int unmoved = base_from_grid ? 0 : 1;  // samples before the first moved one
  const int folded = yaw_free ? 1 : 0;
  const int per_node = unmoved + kSlopes - folded;
  slot_.assign(n + 1, -1);
  int needed = 0;
  for (int k = 0; k <= n; ++k)
    if (node_[k]) slot_[k] = needed++;
  buffer_.resize(kDof, std::max(1, needed * per_node));
  using T = PathTermsBuffer;
  const double ds = 1.0 / n;
  const double e = kDynamicsStep;
  auto basis_at = [](double s) {
    const double s2 = s * s;
    return std::array<Basis, 2>{Basis{s2 * s - 2.0 * s2 + s, 3.0 * s2 - 4.0 * s + 1.0, 6.0 * s - 4.0},  // h10, h10', h10''
                                Basis{s2 * s - s2, 3.0 * s2 - 2.0 * s, 6.0 * s - 2.0}};                 // h11, h11', h11''
  };
  for (int k = 0; k <= n; ++k) {
    const std::array<Basis, 2> b = basis_at(k * ds);
    for (int j = 0; j < kDof; ++j) {
      if (velocity_[k]) {  // q' with its exact derivative, for the velocity bound
        Eigen::Matrix<double, kSlopes, 1> d = Eigen::Matrix<double, kSlopes, 1>::Zero();
        d[j] = b[0].dh;
        d[kDof + j] = b[1].dh;
        nodes_[k].dq[j] = Tangent(grid.dq(j)[k], d);
      }
      if (slot_[k] < 0) continue;
      const double q = grid.q(j)[k], dq = grid.dq(j)[k], ddq = grid.ddq(j)[k];  // the path at node k
      double* rq = buffer_.row(T::kQ, j) + slot_[k] * per_node;
      double* rdq = buffer_.row(T::kDq, j) + slot_[k] * per_node;
      double* rddq = buffer_.row(T::kDdq, j) + slot_[k] * per_node;
      std::fill(rq, rq + per_node, q);
      std::fill(rdq, rdq + per_node, dq);
      std::fill(rddq, rddq + per_node, ddq);
      for (int side = 0; side < 2; ++side) {  // ra_j, then rb_j
        if (yaw_free && j == 0) {  // the folded lane: q'_0 and q''_0 by ε, q_0 as it is
          if (side == 0) {
            rdq[unmoved] += e;
            rddq[unmoved] += e;
          }
          continue;
        }
        const int point = unmoved + side * kDof + j - (side == 1 ? folded : 0);
        rq[point] += e * b[side].h;
        rdq[point] += e * b[side].dh;
        rddq[point] += e * b[side].ddh;
      }
    }
  }
  if (needed > 0) buffer_.evaluate(smooth);
  const double inv = 1.0 / kDynamicsStep;
  // A node that no marked stage reads keeps whatever m, c, g it held, and one whose velocity
  // bound no marked end uses its x_vel: the passes never read them (mark_needed).
  for (int k = 0; k <= n; ++k) {
    NodeTerms& t = nodes_[k];
    for (int j = 0; j < kDof && slot_[k] >= 0; ++j) {
      Eigen::Matrix<double, kSlopes, 1> dm, dc, dg;
      const int base = slot_[k] * per_node;
      const double* om = buffer_.row(T::kM, j) + base;
      const double* oc = buffer_.row(T::kC, j) + base;
      const double* og = buffer_.row(T::kG, j) + base;
      const double m0 = base_from_grid ? grid.m(j)[k] : om[0];  // the unperturbed node
      const double c0 = base_from_grid ? grid.c(j)[k] : oc[0];
      const double g0 = base_from_grid ? grid.g(j)[k] : og[0];
      for (int i = 0; i < kDof; ++i) {  // ra lanes: samples unmoved + i
        dm[i] = (om[unmoved + i] - m0) * inv;
        dc[i] = (oc[unmoved + i] - c0) * inv;
        dg[i] = (og[unmoved + i] - g0) * inv;
      }
      for (int i = kDof; i < kSlopes; ++i) {  // rb lanes (rb_0 replaced below when folded)
        dm[i] = (om[unmoved + i - folded] - m0) * inv;
        dc[i] = (oc[unmoved + i - folded] - c0) * inv;
        dg[i] = (og[unmoved + i - folded] - g0) * inv;
      }
      if (yaw_free) {
        const double mass_column = dm[0];          // (M e_0)_j
        const double coriolis = dc[0] - dm[0];     // 2Γ(q', e_0)_j
        const std::array<Basis, 2> b = basis_at(k * ds);
        for (int side = 0; side < 2; ++side) {
          dm[side * kDof] = b[side].dh * mass_column;
          dc[side * kDof] = b[side].dh * coriolis + b[side].ddh * mass_column;
          dg[side * kDof] = 0.0;
        }
      }
      t.m[j] = Tangent(grid.m(j)[k], dm);
      t.c[j] = Tangent(grid.c(j)[k], dc);
      t.g[j] = Tangent(grid.g(j)[k], dg);
    }
    if (!velocity_[k]) continue;
    // The binding joint of x_vel = min_j q̇_b,j² / q'_j² (the value kernel's order: first minimum).
    double best = std::numeric_limits<double>::infinity();
    int joint = -1;
    for (int j = 0; j < kDof; ++j) {
      const double d = grid.dq(j)[k];
      if (d != 0.0) {
        const double xv = model.velocity_limits[j] * model.velocity_limits[j] / (d * d);
        if (xv < best) {
          best = xv;
          joint = j;
        }
      }
    }
    const double vb2 = joint < 0 ? 0.0 : model.velocity_limits[joint] * model.velocity_limits[joint];
    t.x_vel = joint < 0 ? Tangent(best) : Tangent(vb2) / (t.dq[joint] * t.dq[joint]);
  }
}

template <int kDof>
bool detail::SensitivityPass<kDof>::gradient(const RobotModel& model, const FusedPathDynamics& smooth,
                                             const PathGrid& grid, const Toppra& toppra, double& time, Slopes& grad) {
  constexpr int kRows = Toppra::kRowsPerJoint * kDof;
  if (model.viscous.any()) return false;
  const auto steps = toppra.step_sources();
  const auto his = toppra.hi_sources();
  const auto los = toppra.lo_sources();
  const int n = static_cast<int>(steps.size());
  if (n < 1 || grid.intervals() != n) return false;
  nodes_.resize(n + 1);
  lo_.resize(n + 1);
  hi_.resize(n + 1);
  x_.resize(n + 1);

  mark_needed(toppra);
  differentiate_dynamics(model, smooth, grid);  // the path's q, q', q'' at the nodes are the grid's
  const double ds = 1.0 / n;

  // Backward pass along the recorded branches.
  const double h = 0.5 * n;
  TorqueRow<Tangent> rows[kRows];
  constexpr int kPerJoint = Toppra::kRowsPerJoint;
  auto bound = [&](const Source& src, int k) -> Tangent {
    switch (src.kind) {
      case Kind::zero: return Tangent(0.0);
      case Kind::velocity: return nodes_[k].x_vel;
      case Kind::pure_row: {  // q·x ≤ r − max(p·ylo, p·yhi)
        const TorqueRow<Tangent>& row = rows[src.lower];
        Tangent y_term(0.0);
        if (row.p.value() != 0.0) {
          const Tangent at_lo = row.p * lo_[k + 1], at_hi = row.p * hi_[k + 1];
          y_term = at_lo.value() < at_hi.value() ? at_hi : at_lo;
        }
        return (row.r - y_term) / row.q;
      }
      case Kind::crossing: {
        const Line<Tangent> l = line_of(rows, kRows, src.lower, lo_[k + 1]);
        const Line<Tangent> u = line_of(rows, kRows, src.upper, hi_[k + 1]);
        return (u.r - l.r) / (u.q - l.q);
      }
    }
    return Tangent(std::numeric_limits<double>::quiet_NaN());
  };
  lo_[n] = hi_[n] = Tangent(0.0, Eigen::Matrix<double, kSlopes, 1>::Zero());
  for (int k = n - 1; k >= 0; --k) {  // the ends T does not depend on are not computed (mark_needed)
    if (stage_[k])
      for (int j = 0; j < kDof; ++j) joint_rows(model, nodes_[k], nodes_[k + 1], j, h, rows + kPerJoint * j);
    hi_[k] = need_hi_[k] ? bound(his[k], k) : Tangent(0.0, Eigen::Matrix<double, kSlopes, 1>::Zero());
    lo_[k] = need_lo_[k] ? bound(los[k], k) : Tangent(0.0, Eigen::Matrix<double, kSlopes, 1>::Zero());
  }

  // Forward pass along the recorded steps, and T = Σ 2Δs / (√x_k + √x_k+1) with its derivative.
  x_[0] = Tangent(0.0, Eigen::Matrix<double, kSlopes, 1>::Zero());
  for (int k = 0; k < n; ++k) {
    const int src = steps[k];
    if (src == Toppra::kFromHi) {
      x_[k + 1] = hi_[k + 1];
    } else if (src == Toppra::kFromLo) {
      x_[k + 1] = lo_[k + 1];
    } else {
      const int joint = src / kPerJoint;
      joint_rows(model, nodes_[k], nodes_[k + 1], joint, h, rows + kPerJoint * joint);
      const Line<Tangent> line = line_of(rows, kRows, src, Tangent(0.0));
      x_[k + 1] = line.r - line.q * x_[k];
    }
  }
  x_[n] = Tangent(0.0, Eigen::Matrix<double, kSlopes, 1>::Zero());  // K_N = {0}: exactly at rest
  auto root = [](const Tangent& x) {  // √x, whose derivative at the ends (x ≡ 0) is 0
    if (!(x.value() > 0.0)) return Tangent(0.0, Eigen::Matrix<double, kSlopes, 1>::Zero());
    const double r = std::sqrt(x.value());
    return Tangent(r, x.derivatives() / (2.0 * r));
  };
  Tangent total(0.0, Eigen::Matrix<double, kSlopes, 1>::Zero());
  Tangent previous = root(x_[0]);
  for (int k = 0; k < n; ++k) {
    const Tangent next = root(x_[k + 1]);
    total += Tangent(2.0 * ds) / (previous + next);
    previous = next;
  }
  time = total.value();
  grad.resize(kSlopes);
  for (int i = 0; i < kSlopes; ++i) grad[i] = total.derivatives()[i];
  if (!std::isfinite(time)) return false;
  for (double d : grad)
    if (!std::isfinite(d)) return false;
  return true;
}

template class detail::SensitivityPass<3>;
template class detail::SensitivityPass<4>;
template class detail::SensitivityPass<5>;
template class detail::SensitivityPass<6>;
template class detail::SensitivityPass<7>;
static_assert(kMinDof == 3 && kMaxDof == 7, "one SensitivityPass per joint count");

namespace {
template <int kDof>
bool run_pass(auto& pass, const RobotModel& model, const FusedPathDynamics& smooth, const PathGrid& grid,
              const Toppra& toppra, double& time, Slopes& grad) {
  if (!std::holds_alternative<detail::SensitivityPass<kDof>>(pass)) pass.template emplace<detail::SensitivityPass<kDof>>();
  return std::get<detail::SensitivityPass<kDof>>(pass).gradient(model, smooth, grid, toppra, time, grad);
}
}  // namespace

bool ToppraSensitivity::gradient(const RobotModel& model, const PathGrid& grid, const Toppra& toppra, double& time,
                                 Slopes& grad, const FusedPathDynamics* kept) {
  if (!kept) {
    const FusedPathDynamics built(model, false);
    return gradient(model, grid, toppra, time, grad, &built);
  }
  const FusedPathDynamics& smooth = *kept;
  switch (model.dof()) {
    case 3: return run_pass<3>(pass_, model, smooth, grid, toppra, time, grad);
    case 4: return run_pass<4>(pass_, model, smooth, grid, toppra, time, grad);
    case 5: return run_pass<5>(pass_, model, smooth, grid, toppra, time, grad);
    case 6: return run_pass<6>(pass_, model, smooth, grid, toppra, time, grad);
    case 7: return run_pass<7>(pass_, model, smooth, grid, toppra, time, grad);
    default: throw std::logic_error("ToppraSensitivity: unsupported joint count " + std::to_string(model.dof()));
  }
}

}  // namespace robotour
