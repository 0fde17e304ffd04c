// The TOPP-RA solver's driver (toppra.hpp): the velocity bounds, one pass without friction, then
// the conservative viscous passes. The passes themselves are in toppra_passes.cpp, the
// eliminations of a stage in toppra_envelope.cpp and toppra_fourier_motzkin.cpp, the exact polish
// in toppra_polish.cpp, toppra_primal_dual.cpp and toppra_barrier.cpp.
#include "solvers/toppra/toppra.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace robotour {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Viscous passes: √x is linearised around max(x̄, kTangentFloor·peak x̄). Near x̄ = 0 the tangent
// x/(2√x̄) would be infinitely steep and forbid any motion; the floor keeps the bound finite while
// staying tight where the speed matters (the bound is conservative for every floor).
constexpr double kTangentFloor = 1e-4;
}  // namespace

const char* to_string(ToppraStatus s) {
  switch (s) {
    case ToppraStatus::ok: return "ok";
    case ToppraStatus::not_startable: return "cannot start from rest";
    case ToppraStatus::empty_set: return "empty controllable set";
    case ToppraStatus::stalled: return "stalls at zero speed";
    case ToppraStatus::unbounded: return "speed unbounded (stationary path)";
  }
  return "unknown";
}

double profile_time(std::span<const double> x) {
  const int n = static_cast<int>(x.size()) - 1;
  const double two_ds = 2.0 / n;
  double t = 0.0;
  for (int k = 0; k < n; ++k) t += two_ds / (std::sqrt(x[k]) + std::sqrt(x[k + 1]));
  return t;
}

ToppraResult Toppra::solve(const RobotModel& model, const PathGrid& grid, bool exact) {
  const int n = grid.intervals();
  n_ = n;
  if (grid.dof() != model.dof()) throw std::invalid_argument("Toppra: the path grid was computed for another robot");
  rows_per_stage_ = kRowsPerJoint * model.dof();
  const std::size_t nodes = static_cast<std::size_t>(n) + 1;
  if (lo_.size() < nodes) {
    lo_.resize(nodes);
    hi_.resize(nodes);
    x_.resize(nodes);
    a_.resize(nodes);
    x_vel_.resize(nodes);
    tan0_.resize(nodes);
    tan1_.resize(nodes);
    up_rows_.resize(nodes * (kMaxRowsPerStage + 1));
    up_index_.resize(nodes * (kMaxRowsPerStage + 1));
    all_rows_.resize(nodes * kMaxRowsPerStage);
    grad_.resize(nodes);
    diag_.resize(nodes);
    off_.resize(nodes);
    step_.resize(nodes);
    trial_.resize(nodes);
    greedy_.resize(nodes);
    start_.resize(nodes);
    pivots_.resize(nodes);
    up_count_.resize(nodes);
    hi_src_.resize(nodes);
    lo_src_.resize(nodes);
    step_src_.resize(nodes);
  }
  std::fill(x_vel_.begin(), x_vel_.begin() + n + 1, kInf);
  for (int j = 0; j < model.dof(); ++j) {  // joint by joint: the same minimum as node by node
    const double* dq = grid.dq(j);
    const double vb2 = model.velocity_limits[j] * model.velocity_limits[j];
    for (int k = 0; k <= n; ++k) {
      const double d = dq[k];
      if (d != 0.0) x_vel_[k] = std::min(x_vel_[k], vb2 / (d * d));
    }
  }

  ToppraResult result = run_pass(model, grid, false, exact);
  bool viscous = false;
  if (result.ok() && model.viscous.any())
    for (int j = 0; j < model.dof() && !viscous; ++j)
      for (int k = 0; k <= n && !viscous; ++k) viscous = grid.v(j)[k] != 0.0;
  if (!viscous) return result;

  // Conservative viscous passes, each linearised around the previous profile.
  if (saved_x_.size() < nodes) {
    saved_x_.resize(nodes);
    saved_a_.resize(nodes);
  }
  for (int pass = 0; pass < kViscousPasses; ++pass) {
    double peak = 0.0;
    for (int k = 0; k <= n; ++k) peak = std::max(peak, x_[k]);
    const double floor = kTangentFloor * peak;
    for (int k = 0; k <= n; ++k) {
      const double xb = std::max(x_[k], floor);
      const double root = std::sqrt(xb);
      tan0_[k] = 0.5 * root;        // √x ≤ √x̄/2 + x/(2√x̄) for every x ≥ 0
      tan1_[k] = 0.5 / root;
    }
    // Keep the previous profile in case this pass is infeasible (too conservative).
    std::copy(x_.begin(), x_.begin() + n + 1, saved_x_.begin());
    std::copy(a_.begin(), a_.begin() + n, saved_a_.begin());
    const ToppraResult r = run_pass(model, grid, true, exact);
    if (!r.ok()) {
      std::copy(saved_x_.begin(), saved_x_.begin() + n + 1, x_.begin());
      std::copy(saved_a_.begin(), saved_a_.begin() + n, a_.begin());
      break;
    }
    result = r;
  }
  return result;
}

}  // namespace robotour
