#include "solvers/transfer/verification.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace robotour {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// First β ∈ (0, ∞) with A β² + B β + E = 0 when E < 0 (the bound is not yet reached at β = 0);
// +inf when the quadratic never reaches it, 0 when E ≥ 0.
double first_exit(double A, double B, double E) {
  if (E >= 0.0) return 0.0;
  const double disc = B * B - 4.0 * A * E;
  if (disc < 0.0) return kInf;
  const double den = B + std::sqrt(disc);
  return den > 0.0 ? -2.0 * E / den : kInf;  // stable form of the smallest positive root
}
}  // namespace

TimeStretch stretch_to_bounds(const RobotModel& model, const PathGrid& fine, std::span<const double> x,
                              std::span<const double> a) {
  const int n = static_cast<int>(x.size()) - 1;
  const int nf = fine.intervals();
  if (n < 1 || nf % n != 0 || static_cast<int>(a.size()) != n)
    throw std::invalid_argument("stretch_to_bounds: fine grid must refine the profile's grid");
  const int factor = nf / n;
  TimeStretch out;
  bool feasible_unscaled = true;
  double beta = kInf;  // smallest first exit over all samples, in β = 1/α
  int beta_joint = 0, beta_index = 0;
  auto for_each_sample = [&](auto&& visit) {
    for (int k = 0; k < n; ++k)
      for (int i = 0; i <= factor; ++i) {
        const double xs = std::max(0.0, x[k] + (x[k + 1] - x[k]) * (static_cast<double>(i) / factor));
        visit(k * factor + i, xs, std::sqrt(xs), a[k]);
      }
  };
  bool gravity_broken = false;
  for_each_sample([&](int idx, double xs, double root, double acc) {
    if (gravity_broken) return;
    const PathPoint& p = fine[idx];
    for (int j = 0; j < model.dof(); ++j) {
      const double tb = model.torque_limits[j], vb = model.velocity_limits[j];
      const double D = p.m[j] * acc + p.c[j] * xs, V = p.v[j] * root, G = p.g[j];
      if (std::abs(G) >= tb) {
        gravity_broken = true;
        out.joint = j;
        out.s = static_cast<double>(idx) / nf;
        return;
      }
      if (std::abs(D + V + G) > tb) feasible_unscaled = false;
      const double e = std::min(first_exit(D, V, G - tb), first_exit(-D, -V, -G - tb));
      const double w = std::abs(p.dq[j]) * root;
      if (w > vb) feasible_unscaled = false;
      const double ev = w > 0.0 ? vb / w : kInf;
      if (std::min(e, ev) < beta) {
        beta = std::min(e, ev);
        beta_joint = j;
        beta_index = idx;
      }
    }
  });
  if (gravity_broken) return out;
  out.alpha = feasible_unscaled || beta >= 1.0 ? 1.0 : 1.0 / beta;
  if (!(beta > 0.0) || !std::isfinite(out.alpha)) {
    out.joint = beta_joint;
    out.s = static_cast<double>(beta_index) / nf;
    return out;
  }
  out.feasible = true;
  const double b = 1.0 / out.alpha;
  for_each_sample([&](int idx, double xs, double root, double acc) {
    const PathPoint& p = fine[idx];
    for (int j = 0; j < model.dof(); ++j) {
      const double tau = (p.m[j] * acc + p.c[j] * xs) * b * b + p.v[j] * root * b + p.g[j];
      out.max_torque_ratio = std::max(out.max_torque_ratio, std::abs(tau) / model.torque_limits[j]);
      out.max_velocity_ratio = std::max(out.max_velocity_ratio, std::abs(p.dq[j]) * root * b / model.velocity_limits[j]);
    }
  });
  return out;
}

bool is_canonical_direction(const JointVec& a, const JointVec& b) {
  return !std::lexicographical_compare(b.data(), b.data() + b.size(), a.data(), a.data() + a.size());
}

Verifier::Verifier(const RobotModel& model, const PathGeometry& geometry, int grid, int check_factor)
    : model_(model), geometry_(geometry), grid_(grid), check_factor_(check_factor),
      symmetric_(!model.has_friction()) {
  if (grid < 2) throw std::invalid_argument("transfer grid must have at least 2 intervals");
  if (check_factor < 1) throw std::invalid_argument("check_factor must be >= 1");
}

VerifiedProfile Verifier::verify(const HermitePath& path, Geometry geometry, double cutoff) {
  if (!symmetric_ || is_canonical_direction(path.start(), path.end())) return verify_in_direction(path, geometry, cutoff);
  // The reversed path passes through the same tool positions, so a certificate carries over.
  VerifiedProfile v =
      verify_in_direction(HermitePath(path.end(), path.start(), HermitePath::reversed_slopes(path.slopes())), geometry,
                          cutoff);
  // The same trajectory run backwards: node k of the reversed path is node N − k of this one.
  std::reverse(v.x.begin(), v.x.end());
  std::reverse(v.a.begin(), v.a.end());
  for (double& acc : v.a) acc = -acc;
  return v;
}

VerifiedProfile Verifier::verify_in_direction(const HermitePath& path, Geometry geometry, double cutoff) {
  VerifiedProfile v;
  const int nf = fine_intervals();
  if (geometry == Geometry::unchecked && geometry_.certified_violation(path, nf, &v.message) > PathGeometry::kTolerance)
    return v;
  v.message.clear();
  coarse_.compute(model_, path, grid_);
  const ToppraResult r = toppra_.solve(model_, coarse_);
  if (!r.ok()) {
    v.message = std::string("no feasible time law on this path: ") + to_string(r.status) + " at stage " +
                std::to_string(r.stage) + " of " + std::to_string(grid_);
    return v;
  }
  v.coarse_time = r.time;
  if (r.time >= cutoff) {  // α ≥ 1: the verified time α·T could not be below the cutoff
    v.message = "not faster than the cutoff";
    return v;
  }
  v.x.assign(toppra_.x().begin(), toppra_.x().end());
  v.a.assign(toppra_.a().begin(), toppra_.a().end());
  fine_.compute(model_, path, nf);
  const TimeStretch stretch = stretch_to_bounds(model_, fine_, v.x, v.a);
  if (!stretch.feasible) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "gravity alone exceeds the torque bound of joint %d at s = %.4f", stretch.joint + 1,
                  stretch.s);
    v.message = buf;
    return v;
  }
  v.feasible = true;
  v.alpha = stretch.alpha;
  v.time = stretch.alpha * r.time;
  v.max_torque_ratio = stretch.max_torque_ratio;
  v.max_velocity_ratio = stretch.max_velocity_ratio;
  return v;
}

}  // namespace robotour
