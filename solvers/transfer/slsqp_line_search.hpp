#pragma once
// Follows NLopt's SLSQP through the sequence of its objective calls, to tell when a gradient it
// asks for is certainly never read, so that the gradient pass (~70 % of an evaluation with the
// exact TOPP-RA gradient) can be skipped there without changing a single iterate.
//
// NLopt's SLSQP (slsqp.c, "mode −2") asks for the gradient at the first point of every line
// search, x0 + s, which saves a call when that point is accepted. When it is rejected, the line
// search backtracks with value-only calls and asks for the gradient again at the point it
// accepts, so the rejected point's gradient is overwritten unread. The inexact line search
// accepts its first point only if the L1 merit f + Σ μ_j·max(0, −c_j) has decreased from x0
// (by a tenth of a negative directional derivative). Where x0 violates no constraint, its merit
// is f(x0), and the merit of any point is at least its value: a first point whose value is not
// below f(x0) is certainly rejected.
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
#include "solvers/robot/robot_model.hpp"

namespace robotour {

class SlsqpLineSearch {
 public:
  // A call for the value only, at u.
  void value_call(const Slopes& u) {
    trial_.known = false;  // a pending trial was rejected: the line search backtracks from x0
    last_value_u_ = u;
    after_value_call_ = true;
  }

  // A call that asks for the gradient at u, whose value (as returned to SLSQP) is `value`.
  // Returns true when that gradient is certainly never read.
  bool gradient_unused(const Slopes& u, double value) {
    const bool first = !started_;
    started_ = true;
    const bool accepted_backtrack = after_value_call_ && same_bits(u, last_value_u_);
    const bool unexpected = after_value_call_ && !accepted_backtrack;
    after_value_call_ = false;
    if (first || accepted_backtrack) {  // this point starts the next line search
      start_ = {true, false, value};
      pending_ = &start_;
      trial_.known = false;
      return false;
    }
    if (trial_.known) start_ = trial_;  // the previous trial was accepted
    if (unexpected) start_.known = false;
    trial_.known = false;
    if (start_.known && start_.feasible && !(value < start_.value)) {
      pending_ = nullptr;
      return true;
    }
    trial_ = {true, false, value};
    pending_ = &trial_;
    return false;
  }

  // The constraints at the point of the last gradient call whose gradient is computed: whether
  // SLSQP sees none violated there (its sign convention: violated when c > 0 in NLopt's terms).
  void constraints_at_last_gradient(bool none_violated) {
    if (pending_) pending_->feasible = none_violated;
    pending_ = nullptr;
  }

 private:
  struct Point {
    bool known = false, feasible = false;
    double value = 0.0;
  };
  bool started_ = false, after_value_call_ = false;
  Slopes last_value_u_;
  Point start_, trial_;         // the line search's x0; the last trial whose gradient was computed
  Point* pending_ = nullptr;    // the point whose constraint values come next
};

}  // namespace robotour
