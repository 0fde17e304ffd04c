#pragma once
// Follows NLopt's SLSQP through the sequence of its objective calls, to tell when a gradient it
// asks for is certainly never read, so that the gradient pass (~70 % of an evaluation with the
// exact TOPP-RA gradient) can be skipped there without changing a single iterate.
//
// NLopt's SLSQP (slsqp.c, "mode −2") asks for the gradient at the first point of every line
// search, x0 + s, which saves a call when that point is accepted. When it is rejected, the line
// search backtracks with value-only calls and asks for the gradient again at the point it
// accepts, so the rejected point's gradient is overwritten unread. The inexact line search
// accepts its first point x0 + s only if the L1 merit φ = f + Σ μ_j·max(0, −c_j) has decreased
// by at least a tenth of its directional derivative: φ(x0 + s) − φ(x0) ≤ (∇f(x0)·s − Σ μ_j·
// max(0, −c_j(x0)))/10. Where x0 violates no constraint, φ(x0) = f(x0) and the right side is
// ∇f(x0)·s/10; the merit of any point is at least its value. So a first point is certainly
// rejected when f(x0 + s) − f(x0) > ∇f(x0)·s/10, with a margin for the rounding of s (SLSQP's s
// is recovered here as the difference of the two points), and always when f(x0 + s) ≥ f(x0).
//
// The tracker infers which point the line search started from:
// - the first call is the start, x0 of the first line search;
// - a gradient call right after value-only calls at the same point is the point a backtracking
//   line search accepted;
// - a trial whose gradient was computed was accepted when the next call asks for a gradient
//   elsewhere (SLSQP then reuses the trial's gradient), and rejected when a value-only call
//   follows.
// Anything else (never seen with SLSQP) forgets the start, and no gradient is skipped until the
// next accepted point.
#include <cmath>

#include "solvers/robot/robot_model.hpp"

namespace robotour {

class SlsqpLineSearch {
 public:
  // SLSQP's sufficient decrease: a tenth of the directional derivative (slsqp.c, "h3 / ten").
  static constexpr double kArmijoFraction = 0.1;
  // Margin of the decrease test, relative to |f(x0)| + Σ|∇f_i(x0)|: the recovered step differs
  // from SLSQP's by the rounding of x0 + s (|x| ≤ 1 in the scaled box), ~1e-16 per component.
  static constexpr double kRoundingMargin = 1e-12;

  // Points are SLSQP's variables (the scaled box [−1, 1]^n) and the values it was given.
  // A call for the value only, at x.
  void value_call(const Slopes& x) {
    trial_.known = false;  // a pending trial was rejected: the line search backtracks from x0
    last_value_x_ = x;
    after_value_call_ = true;
  }

  // A call that asks for the gradient at x, whose value is `value`. Returns true when that
  // gradient is certainly never read; otherwise gradient_computed() must follow.
  bool gradient_unused(const Slopes& x, double value) {
    const bool first = !started_;
    started_ = true;
    const bool accepted_backtrack = after_value_call_ && same_bits(x, last_value_x_);
    const bool unexpected = after_value_call_ && !accepted_backtrack;
    after_value_call_ = false;
    if (first || accepted_backtrack) {  // this point starts the next line search
      start_ = {true, false, value, x, {}};
      pending_ = &start_;
      trial_.known = false;
      return false;
    }
    if (trial_.known) start_ = trial_;  // the previous trial was accepted
    if (unexpected) start_.known = false;
    trial_.known = false;
    if (start_.known && start_.feasible && certainly_rejected(x, value)) {
      pending_ = nullptr;
      return true;
    }
    trial_ = {true, false, value, x, {}};
    pending_ = &trial_;
    return false;
  }

  // The gradient at the point of the last gradient call, as given to SLSQP.
  void gradient_computed(const Slopes& gradient) {
    if (pending_) pending_->gradient = gradient;
  }

  // The constraints at that point: whether SLSQP sees none violated there.
  void constraints_at_last_gradient(bool none_violated) {
    if (pending_) pending_->feasible = none_violated;
    pending_ = nullptr;
  }

 private:
  struct Point {
    bool known = false, feasible = false;
    double value = 0.0;
    Slopes x, gradient;
  };
  bool certainly_rejected(const Slopes& x, double value) const {
    if (!(value < start_.value)) return true;
    double slope = 0.0, scale = std::abs(start_.value);
    for (int i = 0; i < x.size(); ++i) {
      if (std::abs(x[i]) == 1.0) return false;  // maybe clamped to the box: s is not x − x0
      slope += start_.gradient[i] * (x[i] - start_.x[i]);
      scale += std::abs(start_.gradient[i]);
    }
    return value - start_.value > kArmijoFraction * slope + kRoundingMargin * scale;
  }
  bool started_ = false, after_value_call_ = false;
  Slopes last_value_x_;
  Point start_, trial_;         // the line search's x0; the last trial whose gradient was computed
  Point* pending_ = nullptr;    // the point whose gradient and constraint values come next
};

}  // namespace robotour
