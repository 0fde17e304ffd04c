#pragma once
// Inside the TOPP-RA solver (toppra.hpp): what one stage of the backward pass works on, shared by
// the pass itself (toppra_passes.cpp) and its two eliminations of y, the envelope walk
// (toppra_envelope.cpp) and Fourier–Motzkin (toppra_fourier_motzkin.cpp). Not for callers.
#include <limits>

#include "solvers/toppra/toppra.hpp"

namespace robotour {

namespace toppra_detail {
inline constexpr double kInf = std::numeric_limits<double>::infinity();
// Relative gap tolerated between the ends of a controllable set (rounding of the elimination).
inline constexpr double kSetSlack = 1e-9;
}  // namespace toppra_detail

// The interval [xl, xu] a stage's rows leave for x, the bounds that set its ends, and whether it
// is empty. Starts as [0, the velocity bound] and only shrinks.
struct Toppra::StageBounds {
  explicit StageBounds(double velocity_bound) : xu(velocity_bound) {}

  double xl = 0.0, xu;
  BoundSource xl_src, xu_src{BoundSource::Kind::velocity, -1, -1};
  bool empty = false;

  // Applies e·x ≤ r from the bound `src`; `scale` sizes the terms of r, for the test of a row
  // with e = 0 (0 ≤ r up to rounding).
  void bound_x(double e, double r, double scale, BoundSource src) {
    if (e > 0.0) {
      if (r / e < xu) {
        xu = r / e;
        xu_src = src;
      }
    } else if (e < 0.0) {
      if (r / e > xl) {
        xl = r / e;
        xl_src = src;
      }
    } else if (r < -toppra_detail::kSetSlack * scale) {
      empty = true;
    }
  }
};

}  // namespace robotour
