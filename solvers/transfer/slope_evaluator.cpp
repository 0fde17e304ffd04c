#include "solvers/transfer/slope_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace robotour {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Central-difference step of the fallback gradient, relative to the largest slope (at least
// 1 rad): T*(u) is smooth between kinks to ~1e-12 relative, so 1e-6 balances rounding (1e-6
// relative error) against curvature.
constexpr double kDifferenceStep = 1e-6;
}  // namespace

SlopeEvaluator::SlopeEvaluator(const RobotModel& model, const PathGeometry& geometry, int grid, int check_intervals)
    : model_(model),
      geometry_(geometry),
      grid_(grid),
      check_intervals_(check_intervals),
      kernel_(model),
      smooth_kernel_(model, false) {}

void SlopeEvaluator::set_pair(const JointVec& qa, const JointVec& qb) {
  qa_ = qa;
  qb_ = qb;
  evaluations_ = 0;
  gradients_ = 0;
  solved_ = false;
}

const ToppraResult& SlopeEvaluator::solve_at(const Slopes& u) {
  if (solved_ && same_bits(solved_u_, u)) return solved_result_;
  path_grid_.compute(model_, HermitePath(qa_, qb_, u), grid_, &kernel_);
  ++evaluations_;
  solved_result_ = toppra_.solve(model_, path_grid_, false);
  solved_u_ = u;
  solved_ = true;
  return solved_result_;
}

double SlopeEvaluator::time(const Slopes& u) {
  const ToppraResult& r = solve_at(u);
  return r.ok() ? r.time : kInf;
}

double SlopeEvaluator::time_and_gradient(const Slopes& u, Slopes& grad) {
  const ToppraResult r = solve_at(u);
  if (!r.ok()) return kInf;
  double t = 0.0;
  // The exact pass differentiates through every parameter of either family; a model with viscous
  // friction takes the differences below.
  const int knots = HermitePath::interior_knots_of(static_cast<int>(u.size()), model_.dof());
  if (sensitivity_.gradient(model_, path_grid_, toppra_, t, grad, &smooth_kernel_, knots)) {
    ++gradients_;
    return r.time;
  }
  double scale = 1.0;
  for (double v : u) scale = std::max(scale, std::abs(v));
  const double h = kDifferenceStep * scale;
  grad.resize(u.size());
  // The richer family (more than the 2·dof end slopes) takes forward differences from the value
  // already solved: half the TOPP-RA solves of central ones, for about the same gaps to the
  // collocation reference on the bench sets (bench/log/transfer_solver.md, "The richer path family").
  const bool forward = u.size() != 2 * model_.dof();
  for (int i = 0; i < u.size(); ++i) {
    Slopes up = u;
    up[i] += h;
    if (forward) {
      grad[i] = (time(up) - r.time) / h;
      continue;
    }
    Slopes down = u;
    down[i] -= h;
    grad[i] = (time(up) - time(down)) / (2.0 * h);
  }
  return r.time;
}

bool SlopeEvaluator::certified(const Slopes& u) const {
  return geometry_.certified_violation(HermitePath(qa_, qb_, u), check_intervals_, nullptr) <= PathGeometry::kTolerance;
}

}  // namespace robotour
