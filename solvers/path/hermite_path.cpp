#include "solvers/path/hermite_path.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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
  if (qb.size() != n || slopes.size() != 2 * n)
    throw std::invalid_argument("HermitePath: the end configurations and the 2·dof slopes disagree in size");
  const JointVec ra = slopes.head(n), rb = slopes.tail(n);
  c0_ = qa;
  c1_ = ra;
  c2_ = 3.0 * (qb - qa) - 2.0 * ra - rb;
  c3_ = 2.0 * (qa - qb) + ra + rb;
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

double HermitePath::angular_travel() const {
  double total = 0.0;
  for (int j = 0; j < dof(); ++j) {
    double roots[2];
    const int n = interior_roots(c1_[j], 2.0 * c2_[j], 3.0 * c3_[j], roots);
    double prev_q = qa_[j];  // q'_j keeps its sign between consecutive roots
    for (int i = 0; i <= n; ++i) {
      const double q = i < n ? position(roots[i])[j] : qb_[j];
      total += std::abs(q - prev_q);
      prev_q = q;
    }
  }
  return total;
}

void HermitePath::joint_range(JointVec& lowest, JointVec& highest) const {
  lowest = qa_.cwiseMin(qb_);
  highest = qa_.cwiseMax(qb_);
  for (int j = 0; j < dof(); ++j) {
    double roots[2];
    const int n = interior_roots(c1_[j], 2.0 * c2_[j], 3.0 * c3_[j], roots);
    for (int i = 0; i < n; ++i) {
      const double q = position(roots[i])[j];
      lowest[j] = std::min(lowest[j], q);
      highest[j] = std::max(highest[j], q);
    }
  }
}

HermiteBasis hermite_basis(double s) {
  const double s2 = s * s, s3 = s2 * s;
  return {2.0 * s3 - 3.0 * s2 + 1.0, s3 - 2.0 * s2 + s, -2.0 * s3 + 3.0 * s2, s3 - s2};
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
