// The primal–dual interior point of the exact polish (Toppra::polish_primal_dual, toppra.hpp):
// Mehrotra predictor–corrector on the tridiagonal normal equations, warm-started on the central
// path by the barrier method's centring.
#include <algorithm>
#include <cmath>

#include "solvers/toppra/toppra.hpp"
#include "solvers/toppra/toppra_polish.hpp"

namespace robotour {

using namespace toppra_detail;

namespace {
// Primal–dual iterations before giving up and falling back to the barrier method. Mehrotra's
// method needs 6–8 from the warm start (the uncertified path of docs/transfer.md, N = 50–200); 60 is a generous cap.
constexpr int kPrimalDualIterations = 60;
// Newton decrement at which the warm start counts as centred enough to read multipliers off it
// (below 1/4 Newton's method on a self-concordant barrier converges quadratically).
constexpr double kWarmCentred = 0.25;
}  // namespace

// Primal–dual interior point (Mehrotra predictor–corrector) for min T(x) s.t. every stage row,
// x_k ≥ 0 and x_k ≤ x_vel,k. Constraints a_i·x ≤ b_i with slack s_i > 0 and multiplier λ_i > 0;
// Newton on ∇T + Aᵀλ = 0, λ_i s_i = σμ reduces to the tridiagonal system
//   (∇²T + Aᵀ S⁻¹Λ A) dx = −∇T − Aᵀ (t / s)   with the complementarity target t (0 predicting),
// then ds = −A dx and dλ = t/s − λ + (λ/s)(A dx); the primal step is backtracked on the barrier
// merit function at the target gap. Started from the shrunk greedy profile, centred for the
// barrier problem at the start's gap, with the multipliers λ = 1/(t s) of that central point:
// 6–8 iterations reach a 1e-11 gap. Returns false if it does not converge.
bool Toppra::polish_primal_dual(int n, double greedy_time) {
  const int stage_rows = rows_per_stage_;  // a local: the row loops store through aliasing pointers
  const int m = n - 1;
  double* x = x_.data();
  const int n_rows = n * stage_rows;
  // Per stage row c = k·stage_rows + i (touching nodes k and k+1) and per node k the bounds
  // x_k ≥ 0 (lo) and x_k ≤ x_vel,k (hi, absent where x_vel is infinite). Vectors over nodes are
  // indexed by node 0..N with the fixed ends' entries unused, so no row needs a branch.
  if (pd_rows_.size() < static_cast<std::size_t>(n_rows)) pd_rows_.resize(n_rows);
  if (pd_nodes_.size() < static_cast<std::size_t>(n + 1)) {
    pd_nodes_.resize(n + 1);
    node_rhs_.resize(n + 1);
    node_diag_.resize(n + 1);
    node_off_.resize(n + 1);
    node_step_.resize(n + 1);
  }
  const Row* rows = all_rows_.data();
  PdRow* pr = pd_rows_.data();
  PdNode* pn = pd_nodes_.data();
  int active = n_rows;
  for (int k = 1; k < n; ++k) {
    pn[k].has_hi = std::isfinite(x_vel_[k]);
    active += 1 + pn[k].has_hi;
  }
  // Warm start on the central path: centre the barrier problem at the start's gap, where
  // λ_i = 1/(t s_i) satisfy ∇T + Aᵀλ = 0 (multipliers guessed off it make the first steps overshoot).
  const double t0 = active / (kStartGap * greedy_time);
  centre(n, t0, kWarmCentred);
  auto update_slacks = [&](const double* v) {
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < stage_rows; ++i) {
        const Row& r = rows[k * stage_rows + i];
        pr[k * stage_rows + i].s = r.r - r.p * v[k + 1] - r.q * v[k];
      }
    for (int k = 1; k < n; ++k) {
      pn[k].s_lo = v[k];
      pn[k].s_hi = pn[k].has_hi ? x_vel_[k] - v[k] : 1.0;
    }
  };
  update_slacks(x);
  for (int c = 0; c < n_rows; ++c) pr[c].lambda = 1.0 / (t0 * pr[c].s);
  for (int k = 1; k < n; ++k) {
    pn[k].l_lo = 1.0 / (t0 * pn[k].s_lo);
    pn[k].l_hi = pn[k].has_hi ? 1.0 / (t0 * pn[k].s_hi) : 0.0;
  }
  double* grad = grad_.data();
  double* diag = diag_.data();
  double* off = off_.data();
  double* rhs = node_rhs_.data();
  double* step = node_step_.data();  // dx by node; ends stay 0
  step[0] = step[n] = 0.0;
  for (int iteration = 0; iteration < kPrimalDualIterations; ++iteration) {
    // ∇T and ∇²T (index i ↔ node i + 1), the residual ∇T + Aᵀλ by node, and the gap sᵀλ.
    std::fill(grad, grad + m, 0.0);
    std::fill(diag, diag + m, 0.0);
    std::fill(off, off + m, 0.0);
    add_time_derivatives(n, x, 1.0, grad, diag, off);
    std::fill(rhs, rhs + n + 1, 0.0);            // here: Aᵀλ
    std::fill(node_diag_.begin(), node_diag_.begin() + n + 1, 0.0);  // Aᵀ S⁻¹Λ A, diagonal
    std::fill(node_off_.begin(), node_off_.begin() + n + 1, 0.0);    // ... and (k, k+1) entries
    double gap = 0.0;
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < stage_rows; ++i) {
        const Row& r = rows[k * stage_rows + i];
        PdRow& d = pr[k * stage_rows + i];
        d.inv_s = 1.0 / d.s;
        const double w = d.lambda * d.inv_s;
        rhs[k] += d.lambda * r.q;
        rhs[k + 1] += d.lambda * r.p;
        node_diag_[k] += w * r.q * r.q;
        node_diag_[k + 1] += w * r.p * r.p;
        node_off_[k] += w * r.q * r.p;
        gap += d.s * d.lambda;
      }
    double stationarity = 0.0;
    for (int k = 1; k < n; ++k) {
      PdNode& d = pn[k];
      d.inv_lo = 1.0 / d.s_lo;
      d.inv_hi = d.has_hi ? 1.0 / d.s_hi : 0.0;
      rhs[k] += d.l_hi - d.l_lo;
      node_diag_[k] += d.l_lo * d.inv_lo + d.l_hi * d.inv_hi;
      gap += d.s_lo * d.l_lo + (d.has_hi ? d.s_hi * d.l_hi : 0.0);
      stationarity += std::abs(grad[k - 1] + rhs[k]) * x[k];
    }
    if (gap < kGapTolerance * greedy_time && stationarity < kGapTolerance * greedy_time) return true;
    // Normal matrix ∇²T + Aᵀ S⁻¹Λ A on the interior nodes, factored once for both solves.
    for (int i = 0; i < m; ++i) {
      pivots_[i] = diag[i] + node_diag_[i + 1];
      off[i] += node_off_[i + 1];  // entry (i, i+1) ↔ nodes i+1, i+2 (the last one unused)
    }
    const double mu = gap / active;
    // Direction for the complementarity targets (per row and bound): fills step, ds, dλ.
    auto direction = [&](bool corrector, double centring) {
      std::fill(rhs, rhs + n + 1, 0.0);
      if (corrector)  // rhs −= Σ a_c · target_c / s_c
        for (int k = 0; k < n; ++k)
          for (int i = 0; i < stage_rows; ++i) {
            const Row& r = rows[k * stage_rows + i];
            PdRow& d = pr[k * stage_rows + i];
            d.target = centring - d.ds * d.dl;
            const double coef = d.target * d.inv_s;
            rhs[k] -= coef * r.q;
            rhs[k + 1] -= coef * r.p;
          }
      else
        for (int c = 0; c < n_rows; ++c) pr[c].target = 0.0;
      for (int k = 1; k < n; ++k) {
        PdNode& d = pn[k];
        d.t_lo = corrector ? centring - d.ds_lo * d.dl_lo : 0.0;
        d.t_hi = corrector && d.has_hi ? centring - d.ds_hi * d.dl_hi : 0.0;
        rhs[k] += d.t_lo * d.inv_lo - d.t_hi * d.inv_hi;
      }
      for (int i = 0; i < m; ++i) {
        step[i + 1] = rhs[i + 1] - grad[i];
        diag[i] = pivots_[i];
      }
      solve_tridiagonal(m, diag, off, step + 1);
      for (int k = 0; k < n; ++k)
        for (int i = 0; i < stage_rows; ++i) {
          const Row& r = rows[k * stage_rows + i];
          PdRow& d = pr[k * stage_rows + i];
          const double adx = r.p * step[k + 1] + r.q * step[k];
          d.ds = -adx;
          d.dl = (d.target + d.lambda * adx) * d.inv_s - d.lambda;
        }
      for (int k = 1; k < n; ++k) {
        PdNode& d = pn[k];
        d.ds_lo = step[k];  // a = −e_k: A dx = −dx_k, ds = dx_k
        d.dl_lo = (d.t_lo - d.l_lo * step[k]) * d.inv_lo - d.l_lo;
        d.ds_hi = d.has_hi ? -step[k] : 0.0;
        d.dl_hi = d.has_hi ? (d.t_hi + d.l_hi * step[k]) * d.inv_hi - d.l_hi : 0.0;
      }
    };
    auto max_steps = [&](double& alpha_p, double& alpha_d) {
      alpha_p = alpha_d = 1.0;
      for (int c = 0; c < n_rows; ++c) {
        if (pr[c].ds < 0.0) alpha_p = std::min(alpha_p, -pr[c].s / pr[c].ds);
        if (pr[c].dl < 0.0) alpha_d = std::min(alpha_d, -pr[c].lambda / pr[c].dl);
      }
      for (int k = 1; k < n; ++k) {
        const PdNode& d = pn[k];
        if (d.ds_lo < 0.0) alpha_p = std::min(alpha_p, -d.s_lo / d.ds_lo);
        if (d.dl_lo < 0.0) alpha_d = std::min(alpha_d, -d.l_lo / d.dl_lo);
        if (d.ds_hi < 0.0) alpha_p = std::min(alpha_p, -d.s_hi / d.ds_hi);
        if (d.dl_hi < 0.0) alpha_d = std::min(alpha_d, -d.l_hi / d.dl_hi);
      }
    };
    // Predictor (affine scaling, target 0), then Mehrotra's centring σ = (μ_aff / μ)³.
    direction(false, 0.0);
    double alpha_p, alpha_d;
    max_steps(alpha_p, alpha_d);
    double gap_affine = 0.0;
    for (int c = 0; c < n_rows; ++c) gap_affine += (pr[c].s + alpha_p * pr[c].ds) * (pr[c].lambda + alpha_d * pr[c].dl);
    for (int k = 1; k < n; ++k) {
      const PdNode& d = pn[k];
      gap_affine += (d.s_lo + alpha_p * d.ds_lo) * (d.l_lo + alpha_d * d.dl_lo);
      if (d.has_hi) gap_affine += (d.s_hi + alpha_p * d.ds_hi) * (d.l_hi + alpha_d * d.dl_hi);
    }
    const double sigma = std::pow(gap_affine / gap, 3);
    // Corrector: target σμ − Δs_aff Δλ_aff.
    direction(true, sigma * mu);
    max_steps(alpha_p, alpha_d);
    alpha_p = std::min(1.0, kToBoundary * alpha_p);
    alpha_d = std::min(1.0, kToBoundary * alpha_d);
    // Line search on the barrier merit function t·T − Σ log s at the target t = 1/(σμ): from a
    // start off the central path a full Newton step on the KKT system can overshoot far.
    const double t = 1.0 / (sigma * mu);
    double slope = 0.0;  // d/dα of the merit function at α = 0
    for (int i = 0; i < m; ++i) slope += t * grad[i] * step[i + 1];
    for (int c = 0; c < n_rows; ++c) slope -= pr[c].ds * pr[c].inv_s;
    for (int k = 1; k < n; ++k) slope -= pn[k].ds_lo * pn[k].inv_lo + pn[k].ds_hi * pn[k].inv_hi;
    if (!(slope < 0.0)) return false;  // not a descent direction: leave it to the barrier method
    const double merit0 = barrier_value(n, x, t);
    bool moved = false;
    for (int ls = 0; ls < kLineSearchSteps; ++ls, alpha_p *= 0.5) {
      trial_[0] = 0.0;
      trial_[n] = 0.0;
      for (int i = 1; i < n; ++i) trial_[i] = x[i] + alpha_p * step[i];
      const double merit = barrier_value(n, trial_.data(), t);
      if (merit <= merit0 + kArmijo * alpha_p * slope ||
          (-alpha_p * slope < kBarrierResolution * std::abs(merit0) && merit <= merit0)) {
        moved = true;
        break;
      }
    }
    if (!moved) return false;
    std::copy(trial_.begin() + 1, trial_.begin() + n, x + 1);
    update_slacks(x);  // recomputed from x: no drift between x and the slacks
    bool positive = true;
    for (int c = 0; c < n_rows; ++c) {
      pr[c].lambda += alpha_d * pr[c].dl;
      positive = positive && pr[c].s > 0.0 && pr[c].lambda > 0.0;
    }
    for (int k = 1; k < n; ++k) {
      PdNode& d = pn[k];
      d.l_lo += alpha_d * d.dl_lo;
      d.l_hi += alpha_d * d.dl_hi;
      positive = positive && d.s_lo > 0.0 && d.l_lo > 0.0 && (!d.has_hi || (d.s_hi > 0.0 && d.l_hi > 0.0));
    }
    if (!positive) return false;  // rounding at a bound: give up
  }
  return false;
}

}  // namespace robotour
