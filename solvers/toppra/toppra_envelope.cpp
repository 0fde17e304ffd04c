// The envelope elimination of one backward-pass stage (Toppra::project_envelope, toppra.hpp):
// Newton's method on the gap between the lower and upper envelopes of the stage's lines in y.
#include <cmath>

#include "solvers/toppra/toppra.hpp"
#include "solvers/toppra/toppra_stage.hpp"

namespace robotour {

using toppra_detail::kInf;
using toppra_detail::kSetSlack;

// The projection onto x of {(x, y) : lr_i − lq_i·x ≤ y ≤ ur_j − uq_j·x for all i, j} within
// [xl, xu] (the bounds from x-only rows): the set where F(x) = max_i(lr_i − lq_i x) −
// min_j(ur_j − uq_j x) ≤ 0. F is convex and piecewise linear, so Newton's method from xu
// (leftwards) and from xl (rightwards) lands on the roots piece by piece, each step the crossing
// of the currently active lower and upper lines, in a few steps. The result equals Fourier–Motzkin's
// min/max over all pairs up to rounding (it is the same crossing). F ≤ kSetSlack·(size of the
// terms) counts as 0, as FM's tolerance on parallel pairs does. Returns false (undecided: use FM)
// for an unbounded xu or if the steps do not settle.
bool Toppra::project_envelope(const double* ur, const double* uq, int nu, const double* lr, const double* lq, int nl,
                              double& xl, double& xu, bool& empty, EnvelopeCrossings& crossings) {
  if (!std::isfinite(xu)) return false;
  struct Gap {
    double f, scale;
    int lower, upper;
  };
  auto gap = [&](double x) {
    Gap g{-kInf, 0.0, 0, 0};
    double lo = -kInf, hi = kInf;
    for (int i = 0; i < nl; ++i) {
      const double v = lr[i] - lq[i] * x;
      if (v > lo) {
        lo = v;
        g.lower = i;
      }
    }
    for (int j = 0; j < nu; ++j) {
      const double v = ur[j] - uq[j] * x;
      if (v < hi) {
        hi = v;
        g.upper = j;
      }
    }
    g.f = lo - hi;
    g.scale = std::abs(lr[g.lower]) + std::abs(ur[g.upper]) + (std::abs(lq[g.lower]) + std::abs(uq[g.upper])) * std::abs(x);
    return g;
  };
  const int max_steps = nl + nu + 2;  // each step moves to another piece of F
  enum class Walk { settled, empty, undecided };
  // Newton's method on F from `x` in direction `dir` (−1: leftwards from xu, +1: rightwards from
  // xl) until F ≤ 0 or the walk passes `stop` (the other end: then the caller's slack test
  // decides xl > xu); the lines whose crossing x ends on are kept (−1: the start itself).
  auto walk = [&](double& x, int dir, double stop, int& x_lower, int& x_upper) {
    x_lower = x_upper = -1;
    for (int step = 0; step < max_steps; ++step) {
      const Gap g = gap(x);
      if (!(g.f > 0.0)) return Walk::settled;
      const double slope = uq[g.upper] - lq[g.lower];
      if (!(-dir * slope > 0.0))  // F does not fall in this direction: no root beyond x
        return g.f <= kSetSlack * g.scale ? Walk::settled : Walk::empty;
      const double root = (ur[g.upper] - lr[g.lower]) / slope;
      if (!(dir * (root - x) > 0.0)) return Walk::settled;  // the active crossing is x itself (rounding)
      x = root;
      x_lower = g.lower;
      x_upper = g.upper;
      if (dir * (x - stop) > 0.0) return Walk::settled;
    }
    return Walk::undecided;
  };
  double x = xu;
  int x_lower = -1, x_upper = -1;
  Walk w = walk(x, -1, xl, x_lower, x_upper);
  if (w == Walk::empty) empty = true;
  if (w != Walk::settled) return w == Walk::empty;
  xu = x;
  crossings.xu_lower = x_lower;
  crossings.xu_upper = x_upper;
  if (xu < xl) return true;
  x = xl;
  w = walk(x, +1, xu, x_lower, x_upper);
  if (w == Walk::empty) empty = true;
  if (w != Walk::settled) return w == Walk::empty;
  xl = x;
  crossings.xl_lower = x_lower;
  crossings.xl_upper = x_upper;
  return true;
}

}  // namespace robotour
