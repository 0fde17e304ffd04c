// Task points put onto the obstacle planes they lie on (engine/pipeline/points_on_planes.hpp):
// within the tolerance on either side they move along the normal, beyond it they are reported and
// never moved, and a point near the edge of two planes lands on both.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/pipeline/points_on_planes.hpp"

using namespace robotour;

namespace {

PlaneObstacle plane(const Vec3& point, const Vec3& normal) {
  PlaneObstacle p;
  p.point = point;
  p.normal = normal.normalized();
  return p;
}

}  // namespace

TEST(PointsOnPlanes, ProjectsWithinToleranceOnEitherSideAndReportsBeyond) {
  const PlaneObstacle wall = plane(Vec3(1, 0, 0), Vec3(1, 0, 0));
  const std::vector<Vec3> pts = {Vec3(1 + 2e-7, 0.1, 0.2), Vec3(1 - 3e-6, 0.2, 0.3), Vec3(1 + 1e-3, 0, 0.5),
                                 Vec3(0.9, 0, 0.4), Vec3(1, 0.3, 0.3)};
  const PointsOnPlanes r = place_points_on_planes(pts, {wall}, 1e-5);
  EXPECT_EQ(r.points[0], Vec3(1, 0.1, 0.2));  // beyond by 2e-7: onto the plane, along the normal only
  EXPECT_EQ(r.points[1], Vec3(1, 0.2, 0.3));  // in front by 3e-6: onto the plane as well
  EXPECT_EQ(r.points[2], pts[2]);             // 1 mm beyond: reported, never moved
  EXPECT_EQ(r.points[3], pts[3]);             // 10 cm in front: a free point, untouched
  EXPECT_EQ(r.points[4], pts[4]);             // exactly on it
  ASSERT_EQ(r.moved.size(), 2u);              // exact points are not listed as moved
  EXPECT_EQ(r.moved[0].point, 0u);
  EXPECT_NEAR(r.moved[0].distance, 2e-7, 1e-15);
  EXPECT_NEAR(r.moved[1].distance, -3e-6, 1e-15);
  ASSERT_EQ(r.beyond.size(), 1u);
  EXPECT_EQ(r.beyond[0].point, 2u);
  EXPECT_EQ(r.beyond[0].plane, 0u);
  EXPECT_NEAR(r.beyond[0].distance, 1e-3, 1e-15);
}

TEST(PointsOnPlanes, TiltedPlaneAndEdgeOfTwoPlanes) {
  const double t = 15.0 * M_PI / 180.0;
  const PlaneObstacle tilted = plane(Vec3(1, 0, 0.6), Vec3(std::cos(t), 0, std::sin(t)));
  const PlaneObstacle floor = plane(Vec3(0, 0, 0.1), Vec3(0, 0, -1));
  // On the line where both planes meet, nudged off both by micrometres.
  const Vec3 edge(1 + (0.6 - 0.1) * std::tan(t), 0.2, 0.1);
  const Vec3 off = edge + Vec3(3e-6, 1e-6, -2e-6);
  const PointsOnPlanes r = place_points_on_planes({off}, {tilted, floor}, 1e-5);
  EXPECT_TRUE(r.beyond.empty());
  EXPECT_NEAR(tilted.normal.dot(r.points[0] - tilted.point), 0.0, 1e-15);
  EXPECT_NEAR(floor.normal.dot(r.points[0] - floor.point), 0.0, 1e-15);
  EXPECT_NEAR(r.points[0].y(), off.y(), 1e-15);  // the edge runs along y: the correction is normal to it
  EXPECT_EQ(r.moved.size(), 2u);
  // Tolerance 0: only exact points count as on the plane.
  EXPECT_EQ(place_points_on_planes({off}, {tilted, floor}, 0.0).beyond.size(), 2u);  // off is beyond both
}
