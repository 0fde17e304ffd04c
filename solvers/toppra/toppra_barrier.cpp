// The primal log-barrier method of the exact polish (Toppra::polish_barrier, toppra.hpp): Newton
// centring on t·T − Σ log(slack) for a growing t. The fallback of the primal–dual method, whose
// warm start is one of these centrings.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "solvers/toppra/toppra.hpp"
#include "solvers/toppra/toppra_polish.hpp"

namespace robotour {

using namespace toppra_detail;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Outer (centring) iterations, Newton steps per centring, the factor by which the barrier weight t
// grows per outer iteration, and the Newton decrement below which a point is centred.
constexpr int kBarrierOuter = 40;
constexpr int kBarrierNewton = 30;
constexpr double kBarrierGrowth = 20.0;
constexpr double kCentred = 1e-8;
}  // namespace

// t·T(v) − Σ log(slack) at profile v; +inf outside the strictly feasible set. Σ log(slack) is
// taken as the log of a running product: one log call instead of one per row.
double Toppra::barrier_value(int n, const double* v, double t) const {
  const int stage_rows = rows_per_stage_;  // a local: the row loops store through aliasing pointers
  const double ds = 1.0 / n;
  // Renormalised every kSpan factors by moving the binary exponent out of the product (bits, not
  // a libm call); kSpan factors of any slack above 1e-75 cannot leave the normal range.
  constexpr int kSpan = 4;
  double time = 0.0, product = 1.0;
  long exponent = 0;
  int pending = 0;
  auto take = [&](double slack) {
    product *= slack;
    if (++pending < kSpan) return;
    pending = 0;
    if (product >= std::numeric_limits<double>::min() && product < kInf) {
      const auto bits = std::bit_cast<std::uint64_t>(product);
      constexpr std::uint64_t kExponentMask = 0x7ffULL << 52, kHalfExponent = 1022ULL << 52;
      exponent += static_cast<long>((bits & kExponentMask) >> 52) - 1022;
      product = std::bit_cast<double>((bits & ~kExponentMask) | kHalfExponent);  // in [0.5, 1)
    } else {
      int e;
      product = std::frexp(product, &e);
      exponent += e;
    }
  };
  for (int k = 0; k < n; ++k) {
    time += 2.0 * ds / (std::sqrt(v[k]) + std::sqrt(v[k + 1]));
    const Row* rows = &all_rows_[static_cast<std::size_t>(k) * stage_rows];
    for (int i = 0; i < stage_rows; ++i) {
      const double sl = rows[i].r - rows[i].p * v[k + 1] - rows[i].q * v[k];
      if (!(sl > 0.0)) return kInf;
      take(sl);
    }
  }
  for (int k = 1; k < n; ++k) {
    if (!(v[k] > 0.0)) return kInf;
    take(v[k]);
    if (std::isfinite(x_vel_[k])) {
      if (!(x_vel_[k] - v[k] > 0.0)) return kInf;
      take(x_vel_[k] - v[k]);
    }
  }
  return t * time - (std::log(product) + exponent * std::numbers::ln2);
}

// Newton steps on t·T − Σ log(slack) at fixed t from the current profile until the Newton
// decrement is below `tolerance` (or kBarrierNewton steps), with a backtracking line search on
// the barrier value (+inf outside the domain).
void Toppra::centre(int n, double t, double tolerance) {
  const int stage_rows = rows_per_stage_;  // a local: the row loops store through aliasing pointers
  const int m = n - 1;
  double* x = x_.data();
  auto row_slack = [&](const Row& r, int k, const double* v) { return r.r - r.p * v[k + 1] - r.q * v[k]; };
  auto barrier = [&](const double* v, double weight) { return barrier_value(n, v, weight); };
  // Largest step along d (d[i] ↔ node i + 1) keeping every slack positive, times kToBoundary.
  auto max_step = [&](const double* d) {
    double alpha = 1.0;
    auto limit = [&](double slack, double decrease) {
      if (decrease > 0.0) alpha = std::min(alpha, kToBoundary * slack / decrease);
    };
    for (int k = 0; k < n; ++k) {
      const double dk = k > 0 ? d[k - 1] : 0.0, dk1 = k + 1 < n ? d[k] : 0.0;
      const Row* rows = &all_rows_[static_cast<std::size_t>(k) * stage_rows];
      for (int i = 0; i < stage_rows; ++i) limit(row_slack(rows[i], k, x), rows[i].p * dk1 + rows[i].q * dk);
    }
    for (int k = 1; k < n; ++k) {
      limit(x[k], -d[k - 1]);
      if (std::isfinite(x_vel_[k])) limit(x_vel_[k] - x[k], d[k - 1]);
    }
    return alpha;
  };
  for (int newton = 0; newton < kBarrierNewton; ++newton) {
    // Gradient and tridiagonal Hessian of t·T − Σ log(slack); index i ↔ node i + 1.
    std::fill(grad_.begin(), grad_.begin() + m, 0.0);
    std::fill(diag_.begin(), diag_.begin() + m, 0.0);
    std::fill(off_.begin(), off_.begin() + m, 0.0);
    add_time_derivatives(n, x, t, grad_.data(), diag_.data(), off_.data());
    for (int k = 0; k < n; ++k) {
      const Row* rows = &all_rows_[static_cast<std::size_t>(k) * stage_rows];
      for (int i = 0; i < stage_rows; ++i) {
        const double inv = 1.0 / row_slack(rows[i], k, x);
        const double cq = k > 0 ? rows[i].q * inv : 0.0, cp = k + 1 < n ? rows[i].p * inv : 0.0;
        if (k > 0) {
          grad_[k - 1] += cq;
          diag_[k - 1] += cq * cq;
        }
        if (k + 1 < n) {
          grad_[k] += cp;
          diag_[k] += cp * cp;
        }
        if (k > 0 && k + 1 < n) off_[k - 1] += cq * cp;
      }
    }
    for (int k = 1; k < n; ++k) {
      grad_[k - 1] -= 1.0 / x[k];
      diag_[k - 1] += 1.0 / (x[k] * x[k]);
      if (std::isfinite(x_vel_[k])) {
        const double inv = 1.0 / (x_vel_[k] - x[k]);
        grad_[k - 1] += inv;
        diag_[k - 1] += inv * inv;
      }
    }
    // Solve H d = −g.
    for (int i = 0; i < m; ++i) step_[i] = -grad_[i];
    solve_tridiagonal(m, diag_.data(), off_.data(), step_.data());
    double decrement = 0.0;
    for (int i = 0; i < m; ++i) decrement -= grad_[i] * step_[i];
    if (!(decrement > tolerance)) break;  // centred: the remaining error is ~decrement / t in T
    // Backtracking line search on the barrier function (it is +inf outside the domain).
    const double b0 = barrier(x, t);
    double alpha = max_step(step_.data());
    bool moved = false;
    for (int ls = 0; ls < kLineSearchSteps; ++ls, alpha *= 0.5) {
      trial_[0] = 0.0;
      trial_[n] = 0.0;
      for (int i = 0; i < m; ++i) trial_[i + 1] = x[i + 1] + alpha * step_[i];
      // Armijo; below the resolution of b0 (t·T is large near the end) any non-increase will do.
      const double expected = kArmijo * alpha * decrement;
      const double b1 = barrier(trial_.data(), t);
      if (b1 <= b0 - expected || (expected < kBarrierResolution * std::abs(b0) && b1 <= b0)) {
        moved = true;
        break;
      }
    }
    if (!moved) break;
    std::copy(trial_.begin() + 1, trial_.begin() + n, x + 1);
    if (decrement < tolerance) break;
  }
}

// Primal log-barrier method: centres on t·T − Σ log(slack) for t growing by kBarrierGrowth per
// outer iteration until the duality gap (constraints / t) is below kGapTolerance·T.
void Toppra::polish_barrier(int n, double greedy_time) {
  const int stage_rows = rows_per_stage_;  // a local: the row loops store through aliasing pointers
  const int constraints = n * stage_rows + 2 * (n - 1);
  double t = constraints / (kStartGap * greedy_time);  // duality gap ≈ the start's distance to the bounds
  for (int outer = 0; outer < kBarrierOuter; ++outer) {
    centre(n, t, kCentred);
    if (constraints / t < kGapTolerance * greedy_time) break;
    t *= kBarrierGrowth;
  }
}

}  // namespace robotour
