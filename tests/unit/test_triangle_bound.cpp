// The triangle-plane lower bound of the certified sweep (triangle_bound.hpp): its support
// functions against the shapes' own farthest points, its exactness on a face contact against the
// closed form, and on the example cell never above FCL's distance, the measurement it stands in
// for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "api/pipeline.hpp"
#include "solvers/collision/collision_model.hpp"
#include "solvers/collision/triangle_bound.hpp"
#include "tests/support/cell_ur5_geometry.hpp"

using namespace robotour;

namespace {

Mat3 random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  return q.normalized().toRotationMatrix();
}

Vec3 random_direction(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

// The shape's farthest extent along n from points on its surface: a box's corners, a cylinder's
// two rims sampled finely, a sphere's radius.
double sampled_support(const Shape& shape, const Mat3& rotation, const Vec3& n) {
  double best = -1.0;
  if (const auto* b = std::get_if<Box>(&shape)) {
    for (int c = 0; c < 8; ++c) {
      const Vec3 corner(((c & 1) ? 0.5 : -0.5) * b->size[0], ((c & 2) ? 0.5 : -0.5) * b->size[1],
                        ((c & 4) ? 0.5 : -0.5) * b->size[2]);
      best = std::max(best, n.dot(rotation * corner));
    }
  } else if (const auto* c = std::get_if<Cylinder>(&shape)) {
    constexpr int kRimSamples = 20000;
    for (int e = 0; e < 2; ++e)
      for (int k = 0; k < kRimSamples; ++k) {
        const double a = 2.0 * M_PI * k / kRimSamples;
        const Vec3 x(c->radius * std::cos(a), c->radius * std::sin(a), (e ? 0.5 : -0.5) * c->length);
        best = std::max(best, n.dot(rotation * x));
      }
  } else {
    best = std::get<Sphere>(shape).radius;
  }
  return best;
}

std::vector<BoundTriangle> one_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices = {a, b, c};
  mesh->triangles = {{0, 1, 2}};
  return bound_triangles(*mesh, Pose{});
}

}  // namespace

TEST(TriangleBound, SupportOffsetIsTheShapesFarthestPointAlongTheDirection) {
  std::mt19937_64 rng(3);
  const Shape shapes[] = {Box{Vec3(0.1, 0.04, 0.3)}, Cylinder{0.035, 0.39}, Cylinder{0.075, 0.05}, Sphere{0.06}};
  for (const Shape& shape : shapes)
    for (int k = 0; k < 200; ++k) {
      const Mat3 r = random_rotation(rng);
      const Vec3 n = random_direction(rng);
      const double exact = support_offset(support_shape(shape), r, n);
      const double sampled = sampled_support(shape, r, n);
      // The samples lie on the shape, so they never pass its support; a rim's samples fall
      // short of it by at most r(1 − cos(π/20000)) ≈ 1e-9 r.
      EXPECT_LE(sampled, exact + 1e-12);
      EXPECT_GT(sampled, exact - 1e-9);
    }
}

TEST(TriangleBound, IsExactOnAFaceContactAndALowerBoundOtherwise) {
  std::mt19937_64 rng(5);
  // A large triangle in the plane z = 0, normal +z.
  const std::vector<BoundTriangle> floor = one_triangle(Vec3(-5, -5, 0), Vec3(5, -5, 0), Vec3(0, 5, 0));
  const Cylinder cylinder{0.02, 0.1};
  const SupportShape s = support_shape(cylinder);
  std::uniform_real_distribution<double> height(0.06, 0.2), across(-0.5, 0.5);
  for (int k = 0; k < 500; ++k) {
    const Mat3 r = random_rotation(rng);
    const Vec3 centre(across(rng), across(rng), height(rng));
    // The closed form: the centre's height less the cylinder's half-extent along z (its axis
    // z_w: h·|z_w·z| + r·√(1 − (z_w·z)²)), whenever that lowest point lies over the triangle.
    const double along = r.col(2).z();
    const double closed = centre.z() - (0.05 * std::abs(along) + 0.02 * std::sqrt(1.0 - along * along));
    if (closed <= 0.0) continue;
    EXPECT_NEAR(triangle_lower_bound(s, centre, r, floor), closed, 1e-12);
  }
  // Off the triangle's side its plane still bounds, from below: a small triangle 1 m away.
  const std::vector<BoundTriangle> far = one_triangle(Vec3(1, 0, 0), Vec3(1.01, 0, 0), Vec3(1, 0.01, 0));
  const double bound = triangle_lower_bound(s, Vec3(0, 0, 0.2), Mat3::Identity(), far);
  EXPECT_LE(bound, 1.0);
  EXPECT_GT(bound, 0.9);  // the capsule's gap to the triangle's sphere: the plane alone says 0.15
}

TEST(TriangleBound, NeverAboveFclsDistanceOnTheExampleCell) {
  const JobPlan plan = load_job_plan(cell_ur5::kJob, {});
  const CollisionModel& model = *plan.cell.collision;
  CollisionData data(model);
  std::mt19937_64 rng(11);
  const RobotModel& m = model.model();
  long compared = 0, near = 0, tight = 0;
  for (int k = 0; k < 300; ++k) {
    JointVec q(m.dof());
    for (int j = 0; j < m.dof(); ++j)
      q[j] = std::uniform_real_distribution<double>(std::max(m.lower[j], -M_PI), std::min(m.upper[j], M_PI))(rng);
    data.set_configuration(q);
    for (const CollisionPair& p : model.pairs()) {
      const double bound = data.mesh_distance_lower_bound(p);
      if (!std::isfinite(bound)) continue;  // not a link primitive against a mesh part
      // Only where the shapes' spheres leave the pair close enough for the sweep to ask.
      if (data.distance_lower_bound(p) > 0.05) continue;
      const double exact = data.distance(p, false).distance;
      ++compared;
      // FCL's GJK stops within its tolerance above the distance, so the bound may sit that much
      // above FCL's value, never more.
      EXPECT_LE(bound, exact + 1e-7) << "pair " << model.describe(p);
      if (exact > 0.001 && exact < 0.05) {
        ++near;
        if (bound > 0.5 * exact) ++tight;
      }
    }
  }
  EXPECT_GT(compared, 500);  // 667 when it was written
  EXPECT_GT(near, 100);      // 320
  // Most near pairs are face-on to the panel, where the bound holds more than half the distance
  // (202 of the 320); the others face an edge of the panel, where FCL is asked.
  EXPECT_GT(tight, near / 2);
}

TEST(TriangleBound, IsExactAboveAWallSeenEdgeOn) {
  // A wall in the plane x = 0 below z = 0 (a panel's side wall), and a drill lying along y above
  // its top edge: the wall's plane runs through the drill, so only the edge's axis bounds it.
  const std::vector<BoundTriangle> wall = one_triangle(Vec3(0, -1, 0), Vec3(0, 1, 0), Vec3(0, 0, -1));
  const SupportShape s = support_shape(Cylinder{0.02, 0.1});
  const Mat3 along_y = rotation_from_rpy(Vec3(M_PI / 2, 0, 0));
  for (const double height : {0.03, 0.05, 0.2}) {
    // The drill's lowest line lies `height − radius` above the edge, right over it.
    EXPECT_NEAR(triangle_lower_bound(s, Vec3(0, 0, height), along_y, wall), height - 0.02, 1e-12);
  }
}
