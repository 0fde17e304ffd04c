#include "engine/points_on_planes.hpp"

#include <Eigen/QR>
#include <cmath>

namespace robotour {

namespace {

double signed_distance(const PlaneObstacle& plane, const Vec3& x) { return plane.normal.dot(x - plane.point); }

}  // namespace

PointsOnPlanes place_points_on_planes(const std::vector<Vec3>& points, const std::vector<PlaneObstacle>& planes,
                                      double tolerance) {
  PointsOnPlanes out;
  out.points = points;
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::vector<std::size_t> on;  // planes the point counts as lying on
    for (std::size_t k = 0; k < planes.size(); ++k) {
      const double d = signed_distance(planes[k], points[i]);
      if (d > tolerance)
        out.beyond.push_back({i, k, d});
      else if (std::abs(d) <= tolerance)
        on.push_back(k);
    }
    if (on.empty()) continue;
    // Minimum-norm δ with n_k·(x + δ − p_k) = 0 for every plane k the point is on.
    Eigen::MatrixXd normals(static_cast<Eigen::Index>(on.size()), 3);
    Eigen::VectorXd offsets(static_cast<Eigen::Index>(on.size()));
    for (std::size_t r = 0; r < on.size(); ++r) {
      normals.row(static_cast<Eigen::Index>(r)) = planes[on[r]].normal.transpose();
      offsets[static_cast<Eigen::Index>(r)] = -signed_distance(planes[on[r]], points[i]);
    }
    const Vec3 delta = normals.completeOrthogonalDecomposition().solve(offsets);
    out.points[i] = points[i] + delta;
    for (std::size_t k : on) {
      const double d = signed_distance(planes[k], points[i]);
      if (d != 0.0) out.moved.push_back({i, k, d});
    }
  }
  return out;
}

}  // namespace robotour
