#pragma once
// Task points against the obstacle planes, within the job's task.plane_tolerance: a point that
// lies within the tolerance of a plane (on either side) counts as on it and is projected onto it,
// so its transfers are planned from the plane itself — CAD exports round coordinates to
// micrometres, and a point 2e-7 m beyond a plane would otherwise make every transfer from it
// infeasible. A point beyond a plane by more than the tolerance is reported, never moved.
#include <cstddef>
#include <string>
#include <vector>

#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

struct PlaneOffset {
  std::size_t point = 0;  // 0-based task point
  std::size_t plane = 0;  // 0-based obstacle (obstacles[plane] in the job file)
  double distance = 0;    // signed n·(x − p) before projection, m; > 0 is the forbidden side
};

struct PointsOnPlanes {
  std::vector<Vec3> points;          // the task points, projected where they were within tolerance
  std::vector<PlaneOffset> moved;    // every projection that moved a point (distance ≠ 0)
  std::vector<PlaneOffset> beyond;   // every point beyond a plane by more than the tolerance
};

// A point within `tolerance` of several planes (an edge) goes to the nearest point on all of
// them (minimum-norm correction). Planes' normals must be unit.
PointsOnPlanes place_points_on_planes(const std::vector<Vec3>& points, const std::vector<PlaneObstacle>& planes,
                                      double tolerance);

// Why the points `beyond` cannot be planned, every one listed: "2 task points lie beyond an obstacle
// plane by more than <tolerance_key> = 1e-05 m, ...: P3 (x, y, z) is 1.000e-03 m beyond obstacles[0]
// (point ..., normal ...) ...". `points` as given, before placing; points are 1-based as everywhere
// in the CLI. The job file and plan_tour report it alike.
std::string points_beyond_problem(const std::vector<Vec3>& points, const std::vector<PlaneObstacle>& planes,
                                  const std::vector<PlaneOffset>& beyond, double tolerance,
                                  const std::string& tolerance_key);

}  // namespace robotour
