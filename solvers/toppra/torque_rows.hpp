#pragma once
// The four torque rows p·y + q·x ≤ r of one joint on one interval of the two-sided TOPP-RA
// scheme (toppra.hpp), without viscous friction, in (x, y) = (x_k, x_k+1) with s̈ = (y − x)·h,
// h = 1/(2Δs):
//   τ at s_k   = m0 a + c0 x + g0 = (m0 h) y + (c0 − m0 h) x + g0
//   τ at s_k+1 = m1 a + c1 y + g1 = (m1 h + c1) y − (m1 h) x + g1
// each bounded above (τ ≤ tb) and below (−τ ≤ tb). Templated on the scalar so that the value
// kernel (double) and the sensitivity pass (AutoDiff) build the same rows from the same formula.
namespace robotour {

template <class S>
struct TorqueRow {
  S p, q, r;
};

// Rows in the order: upper at s_k, lower at s_k, upper at s_k+1, lower at s_k+1.
template <class S>
inline void torque_rows(const S& m0, const S& c0, const S& g0, const S& m1, const S& c1, const S& g1, double tb,
                        double h, TorqueRow<S>* rows) {
  const S py0 = m0 * h, qx0 = c0 - m0 * h;
  const S py1 = m1 * h + c1, qx1 = -(m1 * h);
  rows[0] = {py0, qx0, tb - g0};
  rows[1] = {-py0, -qx0, tb + g0};
  rows[2] = {py1, qx1, tb - g1};
  rows[3] = {-py1, -qx1, tb + g1};
}

}  // namespace robotour
