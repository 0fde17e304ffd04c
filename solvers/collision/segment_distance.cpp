#include "solvers/collision/segment_distance.hpp"

#include <algorithm>
#include <cmath>

namespace robotour {

double segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  // x(s) = p0 + s·u, y(t) = q0 + t·v on [0, 1]²: the squared distance is a convex quadratic in
  // (s, t), so its minimum over the square is the unconstrained one when that lies inside, and
  // otherwise lies on an edge of the square. Each edge is a one-dimensional clamp; taking the
  // least of the four edges and the interior point needs no case analysis of degenerate segments.
  const Vec3 u = p1 - p0, v = q1 - q0, w = p0 - q0;
  const double a = u.squaredNorm(), b = u.dot(v), c = v.squaredNorm(), d = u.dot(w), e = v.dot(w);
  auto at = [&](double s, double t) { return (w + s * u - t * v).squaredNorm(); };
  // The best s for a fixed t, and the best t for a fixed s, clamped to [0, 1].
  auto best_s = [&](double t) { return a > 0.0 ? std::clamp((t * b - d) / a, 0.0, 1.0) : 0.0; };
  auto best_t = [&](double s) { return c > 0.0 ? std::clamp((s * b + e) / c, 0.0, 1.0) : 0.0; };
  double best = std::min({at(best_s(0.0), 0.0), at(best_s(1.0), 1.0), at(0.0, best_t(0.0)), at(1.0, best_t(1.0))});
  const double det = a * c - b * b;
  // Parallel segments (det ≈ 0) have their minimum on an edge already.
  if (det > 1e-12 * a * c) {
    const double s = (b * e - c * d) / det, t = (a * e - b * d) / det;
    if (s > 0.0 && s < 1.0 && t > 0.0 && t < 1.0) best = std::min(best, at(s, t));
  }
  return std::sqrt(best);
}

}  // namespace robotour
