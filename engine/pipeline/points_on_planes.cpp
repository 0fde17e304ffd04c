#include "engine/pipeline/points_on_planes.hpp"

#include <fmt/format.h>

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

std::string points_beyond_problem(const std::vector<Vec3>& points, const std::vector<PlaneObstacle>& planes,
                                  const std::vector<PlaneOffset>& beyond, double tolerance,
                                  const std::string& tolerance_key) {
  std::string text = fmt::format(
      "{} task point{} beyond an obstacle plane by more than {} = {:g} m, where the tool may only touch it:",
      beyond.size(), beyond.size() == 1 ? " lies" : "s lie", tolerance_key, tolerance);
  for (const PlaneOffset& b : beyond) {
    const Vec3& x = points[b.point];
    const PlaneObstacle& o = planes[b.plane];
    text += fmt::format(
        "\n  P{} ({:.6f}, {:.6f}, {:.6f}) is {:.3e} m beyond obstacles[{}] (point ({:g}, {:g}, {:g}), normal "
        "({:.6g}, {:.6g}, {:.6g}))",
        b.point + 1, x.x(), x.y(), x.z(), b.distance, b.plane, o.point.x(), o.point.y(), o.point.z(), o.normal.x(),
        o.normal.y(), o.normal.z());
  }
  return text + fmt::format("\nMove these points onto the plane or to its allowed side (or raise {} if they are meant "
                            "to lie on it).",
                            tolerance_key);
}

}  // namespace robotour
