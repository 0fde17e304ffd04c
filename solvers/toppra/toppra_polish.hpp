#pragma once
// Inside the TOPP-RA solver (toppra.hpp): what the exact polish's two methods share, the
// primal–dual interior point (toppra_primal_dual.cpp) and the log-barrier method it falls back to
// (toppra_barrier.cpp), whose centring also warm-starts the primal–dual method. Not for callers.
namespace robotour::toppra_detail {

// Initial duality gap, relative to T: about the start's distance to its bounds (1e-3 shrink).
inline constexpr double kStartGap = 1e-3;
// Converged when the duality gap (and, primal–dual, the stationarity error Σ|∇L_k|·x_k, a
// first-order bound on what is left in T) is below this fraction of T.
inline constexpr double kGapTolerance = 1e-11;
// Fraction of the way to the nearest bound that a step may go (keeps slacks and multipliers > 0).
inline constexpr double kToBoundary = 0.99;
// The backtracking line searches (primal–dual merit, barrier centring): their steps, Armijo's
// sufficient-decrease fraction, and the relative resolution of the barrier value below which any
// non-increase is accepted.
inline constexpr int kLineSearchSteps = 60;
inline constexpr double kArmijo = 0.25;
inline constexpr double kBarrierResolution = 1e-13;

// Solves the tridiagonal SPD system (diag, off) d = rhs in place of rhs (LDLᵀ sweep; diag is
// overwritten by the pivots).
inline void solve_tridiagonal(int m, double* diag, const double* off, double* rhs) {
  for (int i = 1; i < m; ++i) {
    const double l = off[i - 1] / diag[i - 1];
    diag[i] -= l * off[i - 1];
    rhs[i] -= l * rhs[i - 1];
  }
  rhs[m - 1] /= diag[m - 1];
  for (int i = m - 2; i >= 0; --i) rhs[i] = (rhs[i] - off[i] * rhs[i + 1]) / diag[i];
}

}  // namespace robotour::toppra_detail
