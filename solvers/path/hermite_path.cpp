#include "solvers/path/hermite_path.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/QR>

#include "solvers/robot/kinematics.hpp"

namespace robotour {

namespace {

// Roots of a + b s + c s² strictly inside (0, 1), ascending; returns how many (0..2).
int interior_roots(double a, double b, double c, double roots[2]) {
  int n = 0;
  auto keep = [&](double s) {
    if (s > 0.0 && s < 1.0) roots[n++] = s;
  };
  const double scale = std::abs(a) + std::abs(b) + std::abs(c);
  if (scale == 0.0) return 0;
  if (std::abs(c) <= 1e-14 * scale) {  // (numerically) linear
    if (b != 0.0) keep(-a / b);
  } else {
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0.0) return 0;
    // Stable pair: q = −(b + sign(b)√disc)/2, roots q/c and a/q.
    const double sq = std::sqrt(disc);
    const double q = -0.5 * (b + (b >= 0.0 ? sq : -sq));
    if (q != 0.0) {
      keep(q / c);
      keep(a / q);
    } else {
      keep(0.0);
    }
  }
  if (n == 2 && roots[0] > roots[1]) std::swap(roots[0], roots[1]);
  return n;
}

}  // namespace

HermitePath::HermitePath(const JointVec& qa, const JointVec& qb, const Slopes& slopes)
    : qa_(qa), qb_(qb), slopes_(slopes) {
  const int n = static_cast<int>(qa.size());
  const int k = interior_knots_of(static_cast<int>(slopes.size()), n);
  if (qb.size() != n || k < 0)
    throw std::invalid_argument("HermitePath: the end configurations and the path parameters disagree in size");
  if (k > 0 && !slopes.tail(k * n).isZero(0.0)) {
    build_spline(k);
    return;
  }
  const JointVec ra = slopes.head(n), rb = slopes.segment(n, n);
  Piece& p = first_;
  p.c0 = qa;
  p.c1 = ra;
  p.c2 = 3.0 * (qb - qa) - 2.0 * ra - rb;
  p.c3 = 2.0 * (qa - qb) + ra + rb;
}

int HermitePath::interior_knots_of(int parameters, int dof) {
  if (dof <= 0 || parameters % dof != 0) return -1;
  const int k = parameters / dof - 2;
  return k >= 0 && k <= max_interior_knots(dof) ? k : -1;
}

int HermitePath::max_interior_knots(int dof) { return dof > 0 ? kMaxSlopes / dof - 2 : 0; }

namespace {

// The clamped uniform knot vector of a cubic B-spline with k interior knots: 0 four times, i/(k+1)
// for i = 1..k, 1 four times (k + 8 values). i/(k+1) is the correctly rounded quotient, the same
// double as a grid node j/N at the same parameter.
std::vector<double> clamped_knots(int k) {
  std::vector<double> t(static_cast<std::size_t>(k) + 8, 0.0);
  for (int i = 1; i <= k; ++i) t[static_cast<std::size_t>(3 + i)] = static_cast<double>(i) / (k + 1);
  for (int i = 0; i < 4; ++i) t[static_cast<std::size_t>(k + 4 + i)] = 1.0;
  return t;
}

// The blossom (polar form) F(u1, u2, u3) of the cubic with Bézier points b[0..3] on [0, 1]:
// de Casteljau with a different parameter at each level.
JointVec bezier_blossom(const std::array<JointVec, 4>& b, double u1, double u2, double u3) {
  std::array<JointVec, 4> d = b;
  const double u[3] = {u1, u2, u3};
  for (int r = 0; r < 3; ++r)
    for (int i = 0; i + r < 3; ++i) d[i] = (1.0 - u[r]) * d[i] + u[r] * d[i + 1];
  return d[0];
}

// The blossom of the B-spline piece on [t_l, t_l+1) (control points p[l−3..l]) at (u1, u2, u3):
// de Boor's recurrence with a different parameter at each level.
JointVec spline_blossom(const std::vector<JointVec>& p, const std::vector<double>& t, int l, double u1, double u2,
                        double u3) {
  std::array<JointVec, 4> d;
  for (int i = 0; i < 4; ++i) d[i] = p[static_cast<std::size_t>(l - 3 + i)];
  const double u[3] = {u1, u2, u3};
  for (int r = 1; r <= 3; ++r)
    for (int i = 3; i >= r; --i) {  // d[i] holds the point of knot index l − 3 + i
      const int g = l - 3 + i;
      const double alpha = (u[r - 1] - t[static_cast<std::size_t>(g)]) /
                           (t[static_cast<std::size_t>(g + 4 - r)] - t[static_cast<std::size_t>(g)]);
      d[i] = (1.0 - alpha) * d[i - 1] + alpha * d[i];
    }
  return d[3];
}

// The control points of the cubic (qa, ra, rb, qb) on the knots t, from its blossom.
std::vector<JointVec> cubic_control_points(const JointVec& qa, const JointVec& qb, const JointVec& ra,
                                           const JointVec& rb, const std::vector<double>& t) {
  const std::array<JointVec, 4> bezier = {qa, qa + ra / 3.0, qb - rb / 3.0, qb};
  const std::size_t count = t.size() - 4;
  std::vector<JointVec> p(count);
  for (std::size_t i = 0; i < count; ++i) p[i] = bezier_blossom(bezier, t[i + 1], t[i + 2], t[i + 3]);
  p.front() = qa;
  p.back() = qb;
  return p;
}

}  // namespace

void HermitePath::build_spline(int k) {
  const int n = dof();
  const std::vector<double> t = clamped_knots(k);
  std::vector<JointVec> p = cubic_control_points(qa_, qb_, slopes_.head(n), slopes_.segment(n, n), t);
  for (int i = 0; i < k; ++i) p[static_cast<std::size_t>(2 + i)] += slopes_.segment((2 + i) * n, n);
  knots_.assign(t.begin() + 4, t.begin() + 4 + k);
  later_.assign(static_cast<std::size_t>(k), Piece{});
  for (int span = 0; span <= k; ++span) {
    const int l = span + 3;
    const double a = t[static_cast<std::size_t>(l)], b = t[static_cast<std::size_t>(l + 1)], w = b - a;
    const JointVec c0 = spline_blossom(p, t, l, a, a, a), c1 = spline_blossom(p, t, l, a, a, b),
                   c2 = spline_blossom(p, t, l, a, b, b), c3 = spline_blossom(p, t, l, b, b, b);
    Piece& out = piece(span);
    out.start = a;
    out.width = w;
    out.c0 = span == 0 ? qa_ : c0;  // the path starts at qa to the bit
    out.c1 = 3.0 * (c1 - c0) / w;
    out.c2 = 3.0 * (c0 - 2.0 * c1 + c2) / (w * w);
    out.c3 = (c3 - 3.0 * c2 + 3.0 * c1 - c0) / (w * w * w);
  }
}

Slopes HermitePath::straight_slopes(const JointVec& qa, const JointVec& qb) {
  const int n = static_cast<int>(qa.size());
  Slopes u(2 * n);
  u.head(n) = qb - qa;
  u.tail(n) = qb - qa;
  return u;
}

Slopes HermitePath::reversed_slopes(const Slopes& u) {
  const int n = static_cast<int>(u.size()) / 2;
  Slopes r(2 * n);
  r.head(n) = -u.tail(n);
  r.tail(n) = -u.head(n);
  return r;
}

Slopes HermitePath::reversed_parameters(const Slopes& u, int dof) {
  const int k = interior_knots_of(static_cast<int>(u.size()), dof);
  if (k < 0) throw std::invalid_argument("reversed_parameters: not a path parameter vector of this joint count");
  Slopes r(u.size());
  r.head(dof) = -u.segment(dof, dof);
  r.segment(dof, dof) = -u.head(dof);
  // Control point 2 + i of the reversed path is control point k + 1 − i of this one.
  for (int i = 0; i < k; ++i) r.segment((2 + i) * dof, dof) = u.segment((2 + k - 1 - i) * dof, dof);
  return r;
}

Slopes HermitePath::with_interior_knots(const Slopes& slopes, int k) {
  const int n = static_cast<int>(slopes.size()) / 2;
  if (k < 0 || k > max_interior_knots(n)) throw std::invalid_argument("with_interior_knots: k out of range");
  Slopes u = Slopes::Zero((2 + k) * n);
  u.head(2 * n) = slopes.head(2 * n);
  return u;
}

namespace {
// Fit samples per piece of the finer spline in with_knots: more than its four polynomial
// coefficients, so the least-squares system has full rank and an exact fit is recovered.
constexpr int kFitSamplesPerPiece = 6;
}  // namespace

Slopes HermitePath::with_knots(const HermitePath& path, int k) {
  const int dof = path.dof();
  if (k < path.interior_knots() || k > max_interior_knots(dof)) throw std::invalid_argument("with_knots: k out of range");
  const int blocks = 2 + k;
  const int samples = kFitSamplesPerPiece * (k + 1) + 1;
  // q(s) − a(s)·qa − b(s)·qb = Σ_i w_i(s)·u_i at every sample, the same weights for every joint.
  Eigen::MatrixXd weights(samples, blocks), rhs(samples, dof);
  for (int m = 0; m < samples; ++m) {
    const double s = static_cast<double>(m) / (samples - 1);
    const PathWeights w = path_weights(k, s);
    const JointVec q = path.position(s);
    for (int c = 0; c < blocks; ++c) weights(m, c) = w.w[static_cast<std::size_t>(c)];
    for (int j = 0; j < dof; ++j) rhs(m, j) = q[j] - w.a * path.start()[j] - w.b * path.end()[j];
  }
  const Eigen::MatrixXd x = weights.colPivHouseholderQr().solve(rhs);
  Slopes u(blocks * dof);
  for (int c = 0; c < blocks; ++c)
    for (int j = 0; j < dof; ++j) u[c * dof + j] = x(c, j);
  return u;
}

double HermitePath::angular_travel() const {
  double total = 0.0;
  for (int j = 0; j < dof(); ++j) {
    double prev_q = qa_[j];  // q'_j keeps its sign between consecutive roots
    for (int span = 0; span <= interior_knots(); ++span) {
      const Piece& p = piece(span);
      double roots[2];  // in units of the piece's width
      const int n = interior_roots(p.c1[j], 2.0 * p.c2[j] * p.width, 3.0 * p.c3[j] * p.width * p.width, roots);
      const bool last = span == interior_knots();
      for (int i = 0; i <= n; ++i) {
        const double q = i < n ? position_in(span, p.start + roots[i] * p.width)[j]
                               : (last ? qb_[j] : position_in(span + 1, knots_[static_cast<std::size_t>(span)])[j]);
        total += std::abs(q - prev_q);
        prev_q = q;
      }
    }
  }
  return total;
}

void HermitePath::joint_range(JointVec& lowest, JointVec& highest) const {
  lowest = qa_.cwiseMin(qb_);
  highest = qa_.cwiseMax(qb_);
  for (int span = 0; span <= interior_knots(); ++span) {
    const Piece& p = piece(span);
    if (span > 0) {  // the knot where this piece starts
      lowest = lowest.cwiseMin(p.c0);
      highest = highest.cwiseMax(p.c0);
    }
    for (int j = 0; j < dof(); ++j) {
      double roots[2];
      const int n = interior_roots(p.c1[j], 2.0 * p.c2[j] * p.width, 3.0 * p.c3[j] * p.width * p.width, roots);
      for (int i = 0; i < n; ++i) {
        const double q = position_in(span, p.start + roots[i] * p.width)[j];
        lowest[j] = std::min(lowest[j], q);
        highest[j] = std::max(highest[j], q);
      }
    }
  }
}

HermiteBasis hermite_basis(double s) {
  const double s2 = s * s, s3 = s2 * s;
  return {2.0 * s3 - 3.0 * s2 + 1.0, s3 - 2.0 * s2 + s, -2.0 * s3 + 3.0 * s2, s3 - s2};
}

PathWeights path_weights(int k, double s) {
  // q(s) is linear in (qa, qb, u): each weight is the path of one joint with that input 1 and the
  // others 0.
  const int inputs = 2 + k;
  PathWeights out;
  auto one_joint = [](double a, double b, const Slopes& u, double at) {
    return HermitePath(joint_values({a}), joint_values({b}), u).position(at)[0];
  };
  const Slopes zero = Slopes::Zero(inputs);
  out.a = one_joint(1.0, 0.0, zero, s);
  out.b = one_joint(0.0, 1.0, zero, s);
  out.w.resize(static_cast<std::size_t>(inputs));
  for (int i = 0; i < inputs; ++i) {
    Slopes u = zero;
    u[i] = 1.0;
    out.w[static_cast<std::size_t>(i)] = one_joint(0.0, 0.0, u, s);
  }
  return out;
}

double tip_path_length(const RobotModel& model, const HermitePath& path, int intervals) {
  const int n = std::max(2, intervals + (intervals % 2));
  RobotData data;
  auto speed = [&](double s) { return (tip_jacobian(model, data, path.position(s)) * path.first_derivative(s)).norm(); };
  double sum = speed(0.0) + speed(1.0);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * speed(static_cast<double>(i) / n);
  return sum / (3.0 * n);
}

}  // namespace robotour
