#include "solvers/collision/obstacle_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "solvers/collision/fcl_geometry.hpp"

namespace robotour {

namespace {
// m: the radius of the sphere FCL measures a node's distance with (GJK needs a solid); it is
// added back, far below the grid's own error.
constexpr double kProbeRadius = 1e-6;

// How deep x (in the obstacle's own frame) lies inside a primitive, ≥ 0 inside: the distance to
// its nearest face. Meshes have no inside here (an open mesh has none, and a node inside a closed
// one reads 0: the rows' gradient still points out from the nodes around it).
double inside_depth(const Shape& shape, const Vec3& x) {
  if (const auto* b = std::get_if<Box>(&shape)) return (0.5 * b->size - x.cwiseAbs()).minCoeff();
  if (const auto* c = std::get_if<Cylinder>(&shape))
    return std::min(c->radius - std::hypot(x.x(), x.y()), 0.5 * c->length - std::abs(x.z()));
  if (const auto* s = std::get_if<Sphere>(&shape)) return s->radius - x.norm();
  return 0.0;
}
}  // namespace

ObstacleField::ObstacleField(const CollisionModel& model) {
  const int parts = model.part_count();
  if (parts == 0) return;
  const CollisionModel::Geometry& g = model.geometry();
  std::vector<fcl::CollisionObjectd> obstacles;
  for (int p = 0; p < parts; ++p) obstacles.emplace_back(g.obstacles[p], g.obstacle_pose[p]);
  // The grid spans the obstacles' world boxes (FCL's, tight for meshes and rotated primitives)
  // grown by the reach.
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (fcl::CollisionObjectd& o : obstacles) {
    o.computeAABB();
    lo = lo.cwiseMin(o.getAABB().min_);
    hi = hi.cwiseMax(o.getAABB().max_);
  }
  lo -= Vec3::Constant(kReach);
  hi += Vec3::Constant(kReach);
  origin_ = lo;
  for (int a = 0; a < 3; ++a) count_[a] = static_cast<int>(std::ceil((hi[a] - lo[a]) / kSpacing)) + 1;
  values_.assign(static_cast<std::size_t>(count_[0]) * count_[1] * count_[2], kReach);

  // Every node on its own, so that the z-slices can be filled in parallel with the same values
  // for any thread count: the field is built once per cell, on first use, by one transfer's
  // thread while the others wait for it. Isolated, so that this thread does not pick up another
  // transfer meanwhile (which would wait for this very field).
  const fcl::DistanceRequestd request(false, false, 0.0, 0.0, kGjkTolerance, kSolver);
  tbb::this_task_arena::isolate([&] { tbb::parallel_for(0, count_[2], [&](int k) {
    fcl::CollisionObjectd probe(std::make_shared<fcl::Sphered>(kProbeRadius));
    for (int j = 0; j < count_[1]; ++j)
      for (int i = 0; i < count_[0]; ++i) {
        const Vec3 x = origin_ + kSpacing * Vec3(i, j, k);
        double best = kReach;
        for (int p = 0; p < parts; ++p) {
          const CollisionModel::BoundingSphere& s = model.part_sphere(p);
          if ((x - s.centre).norm() - s.radius >= best) continue;  // this part cannot be nearer
          probe.setTranslation(x);
          fcl::DistanceResultd result;
          // The mesh first: FCL's primitive–mesh order swaps the objects (collision_model.cpp).
          fcl::distance(&obstacles[static_cast<std::size_t>(p)], &probe, request, result);
          double d = result.min_distance + kProbeRadius;
          if (result.min_distance <= 0.0) {
            const CellObstacle& o = model.cell().obstacles[static_cast<std::size_t>(model.part_obstacle(p))];
            d = -std::max(0.0, inside_depth(o.shape, o.pose.rotation.transpose() * (x - o.pose.translation)));
          }
          best = std::min(best, d);
        }
        values_[static_cast<std::size_t>((k * count_[1] + j) * count_[0] + i)] = best;
      }
  }); });
}

double ObstacleField::distance(const Vec3& x, Vec3* gradient) const {
  if (gradient) gradient->setZero();
  if (values_.empty()) return kReach;
  const Vec3 u = (x - origin_) / kSpacing;
  std::array<int, 3> cell{};
  Vec3 t;
  for (int a = 0; a < 3; ++a) {
    if (!(u[a] >= 0.0) || u[a] > count_[a] - 1) return kReach;  // beyond the grid (or not finite)
    cell[a] = std::min(static_cast<int>(u[a]), count_[a] - 2);
    t[a] = u[a] - cell[a];
  }
  const auto [i, j, k] = cell;
  // The cube's corners, then linear interpolation along x, y and z in turn.
  const double c000 = node(i, j, k), c100 = node(i + 1, j, k), c010 = node(i, j + 1, k), c110 = node(i + 1, j + 1, k);
  const double c001 = node(i, j, k + 1), c101 = node(i + 1, j, k + 1), c011 = node(i, j + 1, k + 1),
               c111 = node(i + 1, j + 1, k + 1);
  const double c00 = c000 + t.x() * (c100 - c000), c10 = c010 + t.x() * (c110 - c010);
  const double c01 = c001 + t.x() * (c101 - c001), c11 = c011 + t.x() * (c111 - c011);
  const double c0 = c00 + t.y() * (c10 - c00), c1 = c01 + t.y() * (c11 - c01);
  if (gradient) {
    const double dx0 = (c100 - c000) + t.y() * ((c110 - c010) - (c100 - c000));
    const double dx1 = (c101 - c001) + t.y() * ((c111 - c011) - (c101 - c001));
    *gradient = Vec3(dx0 + t.z() * (dx1 - dx0), (c10 - c00) + t.z() * ((c11 - c01) - (c10 - c00)), c1 - c0) / kSpacing;
  }
  return c0 + t.z() * (c1 - c0);
}

}  // namespace robotour
