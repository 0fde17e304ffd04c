// The greedy passes of the TOPP-RA solver (toppra.hpp): each stage's torque rows, the backward
// pass that computes the controllable sets K_k (eliminating y per stage by the envelope walk or
// Fourier–Motzkin) and the greedy forward pass that takes the largest reachable x_k+1, with the
// certificate that tells when that greedy profile is the optimum.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "solvers/toppra/toppra.hpp"
#include "solvers/toppra/toppra_stage.hpp"
#include "solvers/toppra/torque_rows.hpp"

namespace robotour {

namespace {
using toppra_detail::kSetSlack;
// A row whose y-dependence over the whole admissible y range is below this fraction of its own
// size is treated as a constraint on x alone (with the y term bounded conservatively): dividing
// by its near-zero y coefficient would turn rounding noise into huge bounds on y.
constexpr double kPureRow = 1e-12;
// An interval whose mean √x is below this fraction of the peak √x is a stall (zero speed).
constexpr double kStall = 1e-6;
// Forward pass: two bounds on x_k+1 within this relative distance are a tie (rounding of the
// rows), so a monotone row that ties with the binding one still certifies the node.
constexpr double kTieTolerance = 1e-12;
}  // namespace

template <int kDof>
void Toppra::build_rows(const RobotModel& model, const PathGrid& grid, int k, bool with_viscous, Row* rows) const {
  const double h = 0.5 * grid.intervals();  // 1 / (2Δs): a = (y − x)·h
  for (int j = 0; j < kDof; ++j) {
    const double tb = model.torque_limits[j];
    const double *m = grid.m(j) + k, *c = grid.c(j) + k, *g = grid.g(j) + k;  // [0]: node k, [1]: node k + 1
    TorqueRow<double> base[4];
    torque_rows(m[0], c[0], g[0], m[1], c[1], g[1], tb, h, base);
    // Upper rows (τ ≤ tb) and lower rows (−τ ≤ tb), viscous bound added per side.
    double up_p0 = base[0].p, up_q0 = base[0].q, up_r0 = base[0].r;
    double lo_p0 = base[1].p, lo_q0 = base[1].q, lo_r0 = base[1].r;
    double up_p1 = base[2].p, up_q1 = base[2].q, up_r1 = base[2].r;
    double lo_p1 = base[3].p, lo_q1 = base[3].q, lo_r1 = base[3].r;
    if (with_viscous) {
      const double v0 = grid.v(j)[k], v1 = grid.v(j)[k + 1];
      if (v0 > 0.0) {  // friction raises τ: bound v0√x from above on the upper row
        up_q0 += v0 * tan1_[k];
        up_r0 -= v0 * tan0_[k];
      } else if (v0 < 0.0) {  // friction lowers τ: bound v0√x from below on the lower row
        lo_q0 -= v0 * tan1_[k];
        lo_r0 += v0 * tan0_[k];
      }
      if (v1 > 0.0) {
        up_p1 += v1 * tan1_[k + 1];
        up_r1 -= v1 * tan0_[k + 1];
      } else if (v1 < 0.0) {
        lo_p1 -= v1 * tan1_[k + 1];
        lo_r1 += v1 * tan0_[k + 1];
      }
    }
    Row* r = rows + kRowsPerJoint * j;
    r[0] = {up_p0, up_q0, up_r0};
    r[1] = {lo_p0, lo_q0, lo_r0};
    r[2] = {up_p1, up_q1, up_r1};
    r[3] = {lo_p1, lo_q1, lo_r1};
  }
}

ToppraResult Toppra::run_pass(const RobotModel& model, const PathGrid& grid, bool with_viscous, bool exact) {
  switch (model.dof()) {
    case 3: return solve_pass<3>(model, grid, with_viscous, exact);
    case 4: return solve_pass<4>(model, grid, with_viscous, exact);
    case 5: return solve_pass<5>(model, grid, with_viscous, exact);
    case 6: return solve_pass<6>(model, grid, with_viscous, exact);
    case 7: return solve_pass<7>(model, grid, with_viscous, exact);
    default: throw std::logic_error("Toppra: unsupported joint count " + std::to_string(model.dof()));
  }
}
static_assert(kMinDof == 3 && kMaxDof == 7, "one solve_pass per joint count");

template <int kDof>
ToppraResult Toppra::solve_pass(const RobotModel& model, const PathGrid& grid, bool with_viscous, bool exact) {
  constexpr int stage_rows = kRowsPerJoint * kDof;
  const int n = grid.intervals();
  ToppraResult result;
  Row lower[stage_rows + 1], upper[stage_rows + 1];

  // Backward pass: K_N = {0}; K_k = {x ∈ [0, x_vel_k] : ∃ y ∈ K_k+1 satisfying stage k's rows}.
  lo_[n] = 0.0;
  hi_[n] = 0.0;
  lo_src_[n] = hi_src_[n] = BoundSource{};
  for (int k = n - 1; k >= 0; --k) {
    Row* rows = &all_rows_[static_cast<std::size_t>(k) * stage_rows];  // built in place, kept for the polish
    build_rows<kDof>(model, grid, k, with_viscous, rows);
    const double ylo = lo_[k + 1], yhi = hi_[k + 1];
    const bool y_bounded = std::isfinite(yhi);
    StageBounds b(x_vel_[k]);
    int nl = 0, nu = 0;
    Row* up = &up_rows_[static_cast<std::size_t>(k) * (stage_rows + 1)];
    int n_up = 0;
    // Non-pure rows as lines in y: upper y ≤ ur − uq·x (p > 0), lower y ≥ lr − lq·x (p < 0).
    double ur[stage_rows + 1], uq[stage_rows + 1], lr[stage_rows + 1], lq[stage_rows + 1];
    std::int8_t upper_row[stage_rows + 1], lower_row[stage_rows + 1];  // stage row of each line
    for (int i = 0; i < stage_rows; ++i) {
      const Row& row = rows[i];
      const bool pure = row.p == 0.0 ||
                        (y_bounded && std::abs(row.p) * yhi <= kPureRow * (std::abs(row.r) + std::abs(row.q) * yhi));
      if (pure) {
        const double y_term = row.p == 0.0 ? 0.0 : std::max(row.p * ylo, row.p * yhi);
        b.bound_x(row.q, row.r - y_term, std::abs(row.r),
                  BoundSource{BoundSource::Kind::pure_row, static_cast<std::int8_t>(i), -1});
        continue;
      }
      const double inv_p = 1.0 / row.p;
      if (row.p > 0.0) {
        upper[nu] = row;
        upper_row[nu] = static_cast<std::int8_t>(i);
        ur[nu] = row.r * inv_p;
        uq[nu] = row.q * inv_p;
        up_index_[static_cast<std::size_t>(k) * (stage_rows + 1) + n_up] = static_cast<std::int8_t>(i);
        up[n_up++] = {1.0, uq[nu], ur[nu]};  // y ≤ r − q·x for the forward pass: no division on its chain
        ++nu;
      } else {
        lower[nl] = row;
        lower_row[nl] = static_cast<std::int8_t>(i);
        lr[nl] = row.r * inv_p;
        lq[nl] = row.q * inv_p;
        ++nl;
      }
    }
    if (y_bounded) {
      upper[nu] = {1.0, 0.0, yhi};
      upper_row[nu] = static_cast<std::int8_t>(stage_rows);
      ur[nu] = yhi;
      uq[nu++] = 0.0;
    }
    lower[nl] = {-1.0, 0.0, -ylo};
    lower_row[nl] = static_cast<std::int8_t>(stage_rows);
    lr[nl] = ylo;
    lq[nl++] = 0.0;
    // Eliminate y: the projection of the stage polygon onto x, by Newton's method on the convex
    // piecewise-linear gap F(x) = max lower line − min upper line (project_envelope); every pair of
    // a lower and an upper row (Fourier–Motzkin, eliminate_pairs) only where that cannot decide.
    EnvelopeCrossings crossings;
    if (!b.empty && (every_stage_by_pairs_ ||
                     !project_envelope(ur, uq, nu, lr, lq, nl, b.xl, b.xu, b.empty, crossings))) {
      eliminate_pairs(lower, lower_row, nl, upper, upper_row, nu, b);
    } else {
      if (crossings.xu_lower >= 0)
        b.xu_src = {BoundSource::Kind::crossing, lower_row[crossings.xu_lower], upper_row[crossings.xu_upper]};
      if (crossings.xl_lower >= 0)
        b.xl_src = {BoundSource::Kind::crossing, lower_row[crossings.xl_lower], upper_row[crossings.xl_upper]};
    }
    up_count_[k] = n_up;
    if (!b.empty && b.xl > b.xu) {
      if (b.xl - b.xu <= kSetSlack * std::max(std::abs(b.xl), std::abs(b.xu))) {
        b.xl = b.xu;
        b.xl_src = b.xu_src;
      } else {
        b.empty = true;
      }
    }
    if (b.empty) {
      result.status = ToppraStatus::empty_set;
      result.stage = k;
      return result;
    }
    lo_[k] = b.xl;
    hi_[k] = b.xu;
    lo_src_[k] = b.xl_src;
    hi_src_[k] = b.xu_src;
  }
  if (lo_[0] > kSetSlack * hi_[0]) {
    result.status = ToppraStatus::not_startable;
    result.stage = 0;
    return result;
  }

  // Greedy forward pass: the largest reachable x_k+1 inside K_k+1.
  // The greedy profile is the pointwise maximum of all feasible profiles (hence optimal) when every
  // x_k+1 is set by K_k+1 or by a row that does not tighten as x_k grows (q ≤ 0): by induction no
  // feasible profile can exceed it anywhere. A binding row with q > 0 couples x_k and x_k+1 like a
  // bound on their sum; there the greedy choice can be beaten and the profile is polished below.
  x_[0] = 0.0;
  double peak = 0.0;
  bool pointwise_max = true;
  for (int k = 0; k < n; ++k) {
    const double x = x_[k];
    double y = hi_[k + 1];
    int source = kFromHi;
    bool monotone = true;
    const Row* up = &up_rows_[static_cast<std::size_t>(k) * (stage_rows + 1)];
    for (int i = 0; i < up_count_[k]; ++i) {
      const double bound = up[i].r - up[i].q * x;  // rows stored divided by p (> 0)
      if (bound < y) {
        monotone = up[i].q <= 0.0 || bound >= y - kTieTolerance * std::abs(y);
        y = bound;
        source = up_index_[static_cast<std::size_t>(k) * (stage_rows + 1) + i];
      } else if (up[i].q <= 0.0 && bound <= y + kTieTolerance * std::abs(y)) {
        monotone = true;  // a tie with a monotone row certifies the node just as well
      }
    }
    pointwise_max = pointwise_max && monotone;
    if (y < lo_[k + 1]) {  // rounding only: K_k+1 is reachable from any x ∈ K_k
      y = lo_[k + 1];
      source = kFromLo;
    }
    if (!std::isfinite(y)) {
      result.status = ToppraStatus::unbounded;
      result.stage = k;
      return result;
    }
    x_[k + 1] = y;
    step_src_[k] = static_cast<std::int8_t>(source);
    a_[k] = (y - x) * 0.5 * n;
    peak = std::max(peak, y);
  }
  if (exact && !pointwise_max && polish(n)) {
    result.polished = true;
    peak = 0.0;
    for (int k = 0; k < n; ++k) {
      a_[k] = (x_[k + 1] - x_[k]) * 0.5 * n;
      peak = std::max(peak, x_[k + 1]);
    }
  }
  const double two_ds = 2.0 / n;
  const double stall = kStall * std::sqrt(peak);
  double time = 0.0;
  for (int k = 0; k < n; ++k) {
    const double mean_root = std::sqrt(x_[k]) + std::sqrt(x_[k + 1]);
    if (!(mean_root > stall)) {
      result.status = ToppraStatus::stalled;
      result.stage = k;
      return result;
    }
    time += two_ds / mean_root;
  }
  result.status = ToppraStatus::ok;
  result.time = time;
  return result;
}

}  // namespace robotour
