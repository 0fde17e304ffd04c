#include "solvers/transfer/verification.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "solvers/transfer/interior_peaks.hpp"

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

namespace {

// The smallest β = 1/α at which some sample reaches a bound, over the samples visited so far.
struct ExitState {
  bool feasible_unscaled = true;  // every sample within its bounds at α = 1
  double beta = kInf;
  int joint = 0;
  double s = 0.0;
  bool gravity_broken = false;  // then joint and s say where
};

// One check point: a fine node (PathPoint) or an interior peak sample (PathSample).
template <class Terms>
void visit_exit(const RobotModel& model, const Terms& p, double xs, double acc, double s, ExitState& st) {
  if (st.gravity_broken) return;
  const double root = std::sqrt(xs);
  for (int j = 0; j < model.dof(); ++j) {
    const double tb = model.torque_limits[j], vb = model.velocity_limits[j];
    const double D = p.m[j] * acc + p.c[j] * xs, V = p.v[j] * root, G = p.g[j];
    if (std::abs(G) >= tb) {
      st.gravity_broken = true;
      st.joint = j;
      st.s = s;
      return;
    }
    const bool torque_inside = std::abs(D + V + G) <= tb;
    const double w = std::abs(p.dq[j]) * root;
    // Without a viscous term τ(β) = D β² + G is monotone in β > 0, so a sample within its bounds
    // at β = 1 reaches them only at β ≥ 1 (likewise the velocity, ∝ 1/β): it cannot set a
    // stretch, which only the samples outside their bounds do (scale_of).
    if (V == 0.0 && torque_inside && w <= vb) continue;
    if (!torque_inside) st.feasible_unscaled = false;
    const double e = std::min(first_exit(D, V, G - tb), first_exit(-D, -V, -G - tb));
    if (w > vb) st.feasible_unscaled = false;
    const double ev = w > 0.0 ? vb / w : kInf;
    if (std::min(e, ev) < st.beta) {
      st.beta = std::min(e, ev);
      st.joint = j;
      st.s = s;
    }
  }
}

template <class Terms>
void visit_ratios(const RobotModel& model, const Terms& p, double xs, double acc, double b, TimeStretch& out) {
  const double root = std::sqrt(xs);
  for (int j = 0; j < model.dof(); ++j) {
    const double tau = scaled_torque(p.m[j], p.c[j], p.v[j], p.g[j], xs, root, acc, b);
    out.max_torque_ratio = std::max(out.max_torque_ratio, std::abs(tau) / model.torque_limits[j]);
    out.max_velocity_ratio = std::max(out.max_velocity_ratio, std::abs(p.dq[j]) * root * b / model.velocity_limits[j]);
  }
}

double scale_of(const ExitState& st) { return st.feasible_unscaled || st.beta >= 1.0 ? 1.0 : st.beta; }

// Peak probing rounds: the second locates the peaks again under the stretch of the first (they
// move by O(Δα), the heights they would miss by O(Δα²)). More never changed a time on the bench sets.
constexpr int kPeakRounds = 2;

}  // namespace

TimeStretch stretch_to_bounds(const RobotModel& model, const HermitePath& path, const PathGrid& fine,
                              std::span<const double> x, std::span<const double> a) {
  const int n = static_cast<int>(x.size()) - 1;
  const int nf = fine.intervals();
  if (n < 1 || nf % n != 0 || static_cast<int>(a.size()) != n)
    throw std::invalid_argument("stretch_to_bounds: fine grid must refine the profile's grid");
  const int factor = nf / n;
  // The path's knots, as coarse nodes: each coarse interval then lies within one polynomial piece.
  std::vector<int> knot_nodes;
  for (const double knot : path.knots()) {
    const int node = static_cast<int>(std::lround(knot * n));
    if (static_cast<double>(node) / n != knot)
      throw std::invalid_argument("stretch_to_bounds: the path's knots must be nodes of the profile's grid");
    knot_nodes.push_back(node);
  }
  TimeStretch out;
  auto for_each_node = [&](auto&& visit) {
    for (int k = 0; k < n; ++k)
      for (int i = 0; i <= factor; ++i) {
        const double xs = std::max(0.0, x[k] + (x[k + 1] - x[k]) * (static_cast<double>(i) / factor));
        visit(fine[k * factor + i], xs, a[k], static_cast<double>(k * factor + i) / nf);
      }
  };
  ExitState st;
  for_each_node([&](const PathPoint& p, double xs, double acc, double s) { visit_exit(model, p, xs, acc, s, st); });
  // Between the nodes: the interior maxima of |τ| and |q̇| near a bound (interior_peaks.hpp).
  std::vector<PathSample> peaks;
  std::vector<PeakProbe> probes;
  for (int round = 0; round < kPeakRounds && !st.gravity_broken && st.beta > 0.0; ++round) {
    const double b = scale_of(st);
    probes.clear();
    locate_interior_peaks(model, fine, x, a, b, probes, knot_nodes);
    const std::size_t first = peaks.size();
    for (const PeakProbe& probe : probes) refine_peak(model, path, x, a, nf, probe, b, peaks);
    for (std::size_t i = first; i < peaks.size(); ++i) visit_exit(model, peaks[i], peaks[i].xs, peaks[i].acc, peaks[i].s, st);
    if (scale_of(st) == b) break;  // the peaks are where this round looked for them
  }
  if (st.gravity_broken) {
    out.joint = st.joint;
    out.s = st.s;
    return out;
  }
  out.alpha = 1.0 / scale_of(st);
  if (!(st.beta > 0.0) || !std::isfinite(out.alpha)) {
    out.joint = st.joint;
    out.s = st.s;
    return out;
  }
  out.feasible = true;
  const double b = 1.0 / out.alpha;
  for_each_node([&](const PathPoint& p, double xs, double acc, double) { visit_ratios(model, p, xs, acc, b, out); });
  for (const PathSample& p : peaks) visit_ratios(model, p, p.xs, p.acc, b, out);
  return out;
}

bool is_canonical_direction(const JointVec& a, const JointVec& b) {
  return !std::lexicographical_compare(b.data(), b.data() + b.size(), a.data(), a.data() + a.size());
}

Verifier::Verifier(const RobotModel& model, const PathGeometry& geometry, int grid, int check_factor)
    : model_(model), geometry_(geometry), grid_(grid), check_factor_(check_factor),
      symmetric_(!model.has_friction()), kernel_(model) {
  if (grid < 2) throw std::invalid_argument("transfer grid must have at least 2 intervals");
  if (check_factor < 1) throw std::invalid_argument("check_factor must be >= 1");
}

VerifiedProfile Verifier::verify(const HermitePath& path, Geometry geometry, double cutoff) {
  if (!symmetric_ || is_canonical_direction(path.start(), path.end())) return verify_in_direction(path, geometry, cutoff);
  // The reversed path passes through the same tool positions, so a certificate carries over.
  VerifiedProfile v = verify_in_direction(
      HermitePath(path.end(), path.start(), HermitePath::reversed_parameters(path.slopes(), path.dof())), geometry,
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
  coarse_.compute(model_, path, grid_, &kernel_);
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
  fine_.compute(model_, path, nf, &kernel_);
  const TimeStretch stretch = stretch_to_bounds(model_, path, fine_, v.x, v.a);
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
