// The exact polish of the TOPP-RA solver (Toppra::polish, toppra.hpp): from the greedy profile,
// where the forward pass could not certify it, to the true minimiser of T, by the primal–dual
// method or the log-barrier method; what both need of the problem (feasibility, T's derivatives).
#include <algorithm>
#include <cmath>

#include "solvers/toppra/toppra.hpp"

namespace robotour {

namespace {
// The start: the greedy profile scaled by the first of these factors that is strictly inside
// every row (the greedy profile itself sits on its bounds).
constexpr double kStartShrink[] = {1.0 - 1e-3, 0.99, 0.9};
}  // namespace

// Exact minimiser of T(x) = Σ 2Δs/(√x_k + √x_k+1) over the stage rows, started from the (feasible,
// nearly optimal) greedy profile. T is strictly convex and every row couples two neighbouring
// nodes, so each Newton system is tridiagonal (O(N) per step). The primal–dual method
// (Mehrotra predictor–corrector) is tried first; the primal log-barrier method, slower but with
// a line search on a merit function, is the fallback if it does not converge. Either ends with a
// duality gap below kGapTolerance·T. Returns false (greedy profile kept) when no strictly
// feasible start exists near the greedy profile, e.g. where gravity alone sits on a bound.
bool Toppra::polish(int n) {
  const int m = n - 1;  // unknowns x_1..x_N−1
  if (m < 1) return true;
  double* x = x_.data();  // x[0] = x[n] = 0 stay fixed
  const double greedy_time = profile_time({x, static_cast<std::size_t>(n + 1)});
  std::copy(x, x + n + 1, greedy_.begin());
  bool started = false;
  for (double theta : kStartShrink) {
    for (int k = 0; k <= n; ++k) trial_[k] = theta * greedy_[k];
    if (strictly_feasible(n, trial_.data())) {
      started = true;
      break;
    }
  }
  if (!started) return false;
  std::copy(trial_.begin(), trial_.begin() + n + 1, start_.begin());
  std::copy(start_.begin(), start_.begin() + n + 1, x);
  bool done = !polish_by_barrier_only_ && polish_primal_dual(n, greedy_time);
  if (!done) {
    std::copy(start_.begin(), start_.begin() + n + 1, x);
    polish_barrier(n, greedy_time);
  }
  if (profile_time({x, static_cast<std::size_t>(n + 1)}) > greedy_time) {  // never worse than greedy
    std::copy(greedy_.begin(), greedy_.begin() + n + 1, x);
    return false;
  }
  return true;
}

bool Toppra::strictly_feasible(int n, const double* v) const {
  const int stage_rows = rows_per_stage_;  // a local: the row loops store through aliasing pointers
  for (int k = 0; k < n; ++k) {
    const Row* rows = &all_rows_[static_cast<std::size_t>(k) * stage_rows];
    for (int i = 0; i < stage_rows; ++i)
      if (!(rows[i].r - rows[i].p * v[k + 1] - rows[i].q * v[k] > 0.0)) return false;
  }
  for (int k = 1; k < n; ++k)
    if (!(v[k] > 0.0) || (std::isfinite(x_vel_[k]) && !(x_vel_[k] - v[k] > 0.0))) return false;
  return true;
}

// Gradient and tridiagonal Hessian of T at x (index i ↔ node i + 1), scaled by `weight`, added
// to grad, diag, off.
void Toppra::add_time_derivatives(int n, const double* x, double weight, double* grad, double* diag,
                                  double* off) const {
  const double ds = 1.0 / n;
  for (int k = 0; k < n; ++k) {
    const double u = std::sqrt(x[k]), w = std::sqrt(x[k + 1]), sum = u + w;
    if (k > 0) {
      grad[k - 1] += weight * (-ds / (u * sum * sum));
      diag[k - 1] += weight * ds * (0.5 / (u * u * u * sum * sum) + 1.0 / (u * u * sum * sum * sum));
    }
    if (k + 1 < n) {
      grad[k] += weight * (-ds / (w * sum * sum));
      diag[k] += weight * ds * (0.5 / (w * w * w * sum * sum) + 1.0 / (w * w * sum * sum * sum));
    }
    if (k > 0 && k + 1 < n) off[k - 1] += weight * ds / (u * w * sum * sum * sum);
  }
}

}  // namespace robotour
