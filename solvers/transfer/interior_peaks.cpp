#include "solvers/transfer/interior_peaks.hpp"

#include <algorithm>
#include <cmath>

#include "solvers/robot/dynamics.hpp"

namespace robotour {

namespace {

// A node parabola's vertex is probed when its height reaches this fraction of the bound below it.
// The parabola's height is exact to O(Δs³·f'''): within 9e-9 of the true peak on the 1,797
// probes of tests/unit/test_trajectory_sampler.cpp's three arms (default grid), so no peak above the bound hides
// below this screen, which is still close enough to the bound that a verification probes only
// the few maxima that ride it.
constexpr double kPeakScreen = 1e-4;
// refine_peak samples the true dynamics this fraction of a fine spacing either side of a probe:
// small enough that the parabola through the three is exact to rounding for the peak's height,
// large enough that the differences are not rounding noise.
constexpr double kRefineStep = 0.25;
// A vertex is probed from the node nearest to it (offset below half a spacing, with a margin for
// the neighbours' slightly different parabolas), not again from the next one.
constexpr double kNearestCentre = 0.75;

// Offset t (in units of the spacing) of the vertex of the parabola through (−1, f0), (0, f1),
// (1, f2), and its height, when the vertex is a maximum of |f|. False otherwise.
bool max_abs_vertex(double f0, double f1, double f2, double& t, double& height) {
  const double curvature = f0 - 2.0 * f1 + f2;
  if (!(curvature * f1 < 0.0)) return false;  // a maximum of |f| has f'' of the other sign than f
  const double slope = 0.5 * (f2 - f0);
  t = -slope / curvature;
  height = f1 - 0.5 * slope * slope / curvature;
  return std::isfinite(t) && std::isfinite(height);
}

// The time law of interval k at a path parameter s, extended linearly beyond the interval's ends
// (only node parabolas use the extension, to see a peak close to a coarse node).
double xs_in_interval(std::span<const double> x, int k, int n, double s) {
  return std::max(0.0, x[k] + (x[k + 1] - x[k]) * (s * n - k));
}

}  // namespace

void locate_interior_peaks(const RobotModel& model, const PathGrid& fine, std::span<const double> x,
                           std::span<const double> a, double b, std::vector<PeakProbe>& out,
                           std::span<const int> knot_nodes) {
  const int n = static_cast<int>(a.size()), nf = fine.intervals(), factor = nf / n;
  const std::size_t width = static_cast<std::size_t>(factor) + 3;  // nodes lo..hi of one interval
  std::vector<double> xs(width), root(width), f(width);
  auto is_knot = [&](int coarse_node) {
    return std::find(knot_nodes.begin(), knot_nodes.end(), coarse_node) != knot_nodes.end();
  };
  // The vertices of the parabolas through f at the centres first..last (f holds nodes lo..hi).
  // At a knot of the path on an end of the interval, the parabola centred there would mix two
  // pieces (the path's third derivative jumps, so f has a kink): it is skipped, and its inner
  // neighbour looks for vertices up to the knot instead (a whole spacing on that side).
  auto scan = [&](int k, int j, bool is_torque, int lo, int first, int last, int hi) {
    const bool knot_first = factor >= 2 && is_knot(k), knot_last = factor >= 2 && is_knot(k + 1);
    for (int centre = std::max(lo + 1, first); centre <= std::min(hi - 1, last); ++centre) {
      if ((knot_first && centre == first) || (knot_last && centre == last)) continue;
      const double reach_down = knot_first && centre == first + 1 ? 1.0 : kNearestCentre;
      const double reach_up = knot_last && centre == last - 1 ? 1.0 : kNearestCentre;
      const int c = centre - lo;
      // |vertex height| ≤ |f1| + reach·|slope|/2 for a vertex within that reach: most nodes are
      // far from the bound and leave here without a division.
      if (std::abs(f[c]) + 0.25 * std::max(reach_down, reach_up) * std::abs(f[c + 1] - f[c - 1]) < 1.0 - kPeakScreen)
        continue;
      double t, height;
      if (!max_abs_vertex(f[c - 1], f[c], f[c + 1], t, height) || t >= reach_up || t <= -reach_down) continue;
      if (std::abs(height) < 1.0 - kPeakScreen) continue;
      const double s = (centre + t) / nf;
      if (s <= static_cast<double>(first) / nf || s >= static_cast<double>(last) / nf) continue;
      out.push_back({s, k, j, is_torque});
    }
  };
  for (int k = 0; k < n; ++k) {
    // Nodes of interval k and one on each side: a vertex near a coarse node is seen from inside.
    const int first = k * factor, last = (k + 1) * factor;
    const int lo = std::max(0, first - 1), hi = std::min(nf, last + 1);
    for (int i = lo; i <= hi; ++i) {
      xs[i - lo] = xs_in_interval(x, k, n, static_cast<double>(i) / nf);
      root[i - lo] = std::sqrt(xs[i - lo]);
    }
    for (int j = 0; j < model.dof(); ++j) {
      const double *m = fine.m(j), *c = fine.c(j), *v = fine.v(j), *g = fine.g(j), *dq = fine.dq(j);
      const double to_torque = 1.0 / model.torque_limits[j], to_speed = b / model.velocity_limits[j];
      for (int i = lo; i <= hi; ++i) f[i - lo] = scaled_torque(m[i], c[i], v[i], g[i], xs[i - lo], root[i - lo], a[k], b) * to_torque;
      scan(k, j, true, lo, first, last, hi);
      for (int i = lo; i <= hi; ++i) f[i - lo] = dq[i] * root[i - lo] * to_speed;
      scan(k, j, false, lo, first, last, hi);
    }
  }
}

PathSample sample_path(const RobotModel& model, const HermitePath& path, std::span<const double> x,
                       std::span<const double> a, int k, double s) {
  PathSample p;
  p.s = s;
  const int n = static_cast<int>(a.size());
  p.xs = xs_in_interval(x, k, n, s);
  p.acc = a[k];
  JointVec q, ddq;
  // The interval's own polynomial piece, also at an end of it that is a knot.
  path.evaluate_in(path.span_of((k + 0.5) / n), s, q, p.dq, ddq);
  PathDynamicsPoint d = path_dynamics(model, q, p.dq, ddq);
  p.m = d.m;
  p.c = d.c;
  p.v = d.v;
  p.g = d.g;
  return p;
}

void refine_peak(const RobotModel& model, const HermitePath& path, std::span<const double> x,
                 std::span<const double> a, int fine_intervals, const PeakProbe& probe, double b,
                 std::vector<PathSample>& out) {
  const int n = static_cast<int>(a.size()), k = probe.interval, j = probe.joint;
  const double lo = static_cast<double>(k) / n, hi = static_cast<double>(k + 1) / n;
  const double step = kRefineStep / fine_intervals;  // ≤ a quarter of the interval: the three fit
  const double centre = std::clamp(probe.s, lo + step, hi - step);
  auto value = [&](const PathSample& p) {
    return probe.torque ? scaled_torque(p.m[j], p.c[j], p.v[j], p.g[j], p.xs, std::sqrt(p.xs), p.acc, b) / model.torque_limits[j]
                        : p.dq[j] * std::sqrt(p.xs) * b / model.velocity_limits[j];
  };
  const std::size_t first = out.size();
  for (const double s : {centre - step, centre, centre + step}) out.push_back(sample_path(model, path, x, a, k, s));
  double t = 0.0, height;
  if (max_abs_vertex(value(out[first]), value(out[first + 1]), value(out[first + 2]), t, height))
    out.push_back(sample_path(model, path, x, a, k, std::clamp(centre + t * step, lo, hi)));
}

}  // namespace robotour
