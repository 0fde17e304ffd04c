#include "solvers/transfer/plane_certificate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "solvers/robot/kinematics.hpp"

namespace robotour {

namespace {
// Uniform intervals before any bisection: a transfer's plane function has one or two humps, and
// 8 intervals of 1/8 certify a path that stays ~1 cm inside with the reach bound of a 1-m arm.
constexpr int kInitialIntervals = 8;
// Golden-section steps of the search below the minimum width: 0.618^30 ≈ 5e-7 of the interval,
// where the plane function is flat to ~1e-13 m.
constexpr int kGoldenSteps = 30;
}  // namespace

struct PlaneCertificate::Call {
  const RobotModel& model;
  const PlaneObstacle& plane;
  const HermitePath& path;
  mutable RobotData data;
  mutable int evaluations = 0;
};

PlaneCertificate::PlaneCertificate(const RobotModel& model) : reach_(JointVec::Zero(model.dof())) {
  // R_j = |tip offset| + Σ_{k > j} |origin_k|: every later link and the tool are rigid segments.
  double r = model.tip.norm();
  for (int j = model.dof() - 1; j >= 0; --j) {
    reach_[j] = r;
    r += model.joints[j].origin.norm();
  }
}

double PlaneCertificate::value(const Call& c, double s) const {
  ++c.evaluations;
  const Vec3 tip = forward_kinematics(c.model, c.data, c.path.position(s));
  return c.plane.normal.dot(tip - c.plane.point) + 4.0 * c.plane.clearance * s * (1.0 - s);
}

PlaneCertificate::Node PlaneCertificate::node(const Call& c, double s) const {
  ++c.evaluations;
  const TipJacobian j = tip_jacobian(c.model, c.data, c.path.position(s));
  const double f = c.plane.normal.dot(c.data.tip - c.plane.point) + 4.0 * c.plane.clearance * s * (1.0 - s);
  const double df = c.plane.normal.dot(j * c.path.first_derivative(s)) + 4.0 * c.plane.clearance * (1.0 - 2.0 * s);
  return {s, f, df};
}

double PlaneCertificate::curvature_bound(const Call& c, double a, double b) const {
  const int n = static_cast<int>(reach_.size());
  // [a, b] lies within one polynomial piece (maximum() starts from nodes at every knot), whose
  // polynomial also holds at an end that is a knot.
  const int span = c.path.span_of(0.5 * (a + b));
  const JointVec da = c.path.first_derivative_in(span, a), db = c.path.first_derivative_in(span, b);
  const JointVec dda = c.path.second_derivative_in(span, a), ddb = c.path.second_derivative_in(span, b);
  JointVec speed(n), accel(n);  // max |q'_j|, max |q''_j| on [a, b]
  for (int j = 0; j < n; ++j) {
    speed[j] = std::max(std::abs(da[j]), std::abs(db[j]));
    // q'_j is a quadratic: its vertex is where the linear q''_j crosses zero.
    if ((dda[j] < 0.0) != (ddb[j] < 0.0)) {
      const double sv = a + (b - a) * dda[j] / (dda[j] - ddb[j]);
      speed[j] = std::max(speed[j], std::abs(c.path.first_derivative_in(span, sv)[j]));
    }
    accel[j] = std::max(std::abs(dda[j]), std::abs(ddb[j]));
  }
  double m = 0.0;
  for (int i = 0; i < n; ++i) {
    m += reach_[i] * accel[i];
    for (int j = 0; j < n; ++j) m += reach_[std::max(i, j)] * speed[i] * speed[j];
  }
  return std::max(0.0, m - 8.0 * c.plane.clearance);
}

double PlaneCertificate::interval_bound(const Call& c, const Node& a, const Node& b) const {
  // f ≤ Ta(s) = fa + fa'(s − a) + M(s − a)²/2 and f ≤ Tb(s) likewise from b. Ta − Tb is linear in
  // s, so min(Ta, Tb) is one convex parabola on each side of their crossing s*, and its maximum
  // over [a, b] is at a, b or s*; at a and b it is at most fa and fb.
  const double m = curvature_bound(c, a.s, b.s);
  const double h = b.s - a.s;
  const double slope = (a.df - b.df) + m * h;
  const double offset = a.f - b.f - a.df * a.s + b.df * b.s - 0.5 * m * h * (a.s + b.s);
  double bound = std::max(a.f, b.f);
  if (slope != 0.0) {
    const double cross = -offset / slope;
    if (cross > a.s && cross < b.s) {
      const double t = cross - a.s;
      bound = std::max(bound, a.f + a.df * t + 0.5 * m * t * t);
    }
  }
  return bound;
}

double PlaneCertificate::golden_maximum(const Call& c, double lo, double hi) const {
  const double inv_phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = hi - inv_phi * (hi - lo), b = lo + inv_phi * (hi - lo);
  double fa = value(c, a), fb = value(c, b);
  for (int i = 0; i < kGoldenSteps; ++i) {
    if (fa > fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - inv_phi * (hi - lo);
      fa = value(c, a);
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + inv_phi * (hi - lo);
      fb = value(c, b);
    }
  }
  return std::max(fa, fb);
}

PlaneCertificate::Maximum PlaneCertificate::maximum(const RobotModel& model, const PlaneObstacle& plane,
                                                    const HermitePath& path, double tolerance,
                                                    double min_width) const {
  const Call c{model, plane, path, {}, 0};
  // The uniform nodes and every knot of the path: each interval then lies within one polynomial
  // piece, where q' is a quadratic and q'' linear, as the curvature bound needs.
  std::vector<double> at;
  at.reserve(kInitialIntervals + 1 + path.knots().size());
  for (int k = 0; k <= kInitialIntervals; ++k) at.push_back(static_cast<double>(k) / kInitialIntervals);
  if (!path.knots().empty()) {
    at.insert(at.end(), path.knots().begin(), path.knots().end());
    std::sort(at.begin(), at.end());
    at.erase(std::unique(at.begin(), at.end()), at.end());
  }
  std::vector<Node> nodes;
  nodes.reserve(at.size());
  for (const double s : at) nodes.push_back(node(c, s));
  Maximum worst{-std::numeric_limits<double>::infinity(), 0.0};
  for (const Node& n : nodes) {
    if (std::isnan(n.f)) return {n.f, n.s, c.evaluations};  // a non-finite path is never clear
    if (n.f > worst.value) worst = {n.f, n.s};
  }
  if (worst.value > tolerance) {
    // A violation: report the largest value near the worst sample, as the dense check did.
    // (a golden search across a knot still finds a value the path takes: a violation is real)
    const double lo = std::max(0.0, worst.s - 1.0 / kInitialIntervals), hi = std::min(1.0, worst.s + 1.0 / kInitialIntervals);
    const double refined = golden_maximum(c, lo, hi);
    return {std::max(worst.value, refined), worst.s, c.evaluations};
  }
  std::vector<std::pair<Node, Node>> open;
  for (std::size_t k = nodes.size() - 1; k-- > 0;) open.emplace_back(nodes[k], nodes[k + 1]);
  while (!open.empty()) {
    const auto [a, b] = open.back();
    open.pop_back();
    if (interval_bound(c, a, b) <= tolerance) continue;  // certified
    if (b.s - a.s <= min_width) {
      const double v = golden_maximum(c, a.s, b.s);
      if (!(v <= worst.value)) worst = {v, 0.5 * (a.s + b.s)};  // NaN included
      if (!(v <= tolerance)) break;
      continue;
    }
    const Node mid = node(c, 0.5 * (a.s + b.s));
    if (!(mid.f <= worst.value)) worst = {mid.f, mid.s};  // NaN included
    if (!(mid.f <= tolerance)) break;
    open.emplace_back(mid, b);
    open.emplace_back(a, mid);
  }
  worst.evaluations = c.evaluations;
  return worst;
}

}  // namespace robotour
