#include "solvers/collision/triangle_bound.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace robotour {

std::vector<BoundTriangle> bound_triangles(const TriangleMesh& mesh, const Pose& pose) {
  std::vector<BoundTriangle> out;
  out.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Vec3 a = pose.apply(mesh.vertices[static_cast<std::size_t>(t[0])]);
    const Vec3 b = pose.apply(mesh.vertices[static_cast<std::size_t>(t[1])]);
    const Vec3 c = pose.apply(mesh.vertices[static_cast<std::size_t>(t[2])]);
    BoundTriangle bt;
    bt.centre = (a + b + c) / 3.0;
    bt.radius = std::max({(a - bt.centre).norm(), (b - bt.centre).norm(), (c - bt.centre).norm()});
    const Vec3 n = (b - a).cross(c - a);
    // A sliver's normal is noise: it keeps the sphere gap alone.
    if (n.norm() > 1e-12 * std::max(1.0, (b - a).squaredNorm())) {
      bt.normal = n.normalized();
      // b and c give the same offset to rounding (~1e-16 m), far below the accuracy the
      // certificate allows FCL's distances (ContinuousCheck::kDistanceAccuracy).
      bt.offset = bt.normal.dot(a);
      const std::array<Vec3, 3> v{a, b, c};
      for (int e = 0; e < 3; ++e) {
        const Vec3& from = v[static_cast<std::size_t>(e)];
        const Vec3& to = v[static_cast<std::size_t>((e + 1) % 3)];
        // Counter-clockwise about the normal, edge × normal points out of the triangle.
        const Vec3 out_of = (to - from).cross(bt.normal);
        if (out_of.norm() == 0.0) continue;  // a repeated vertex: the edge has no line
        bt.edge_normal[static_cast<std::size_t>(e)] = out_of.normalized();
        bt.edge_offset[static_cast<std::size_t>(e)] = bt.edge_normal[static_cast<std::size_t>(e)].dot(from);
      }
    }
    out.push_back(bt);
  }
  return out;
}

SupportShape support_shape(const Shape& shape) {
  SupportShape s;
  if (const auto* b = std::get_if<Box>(&shape)) {
    s.kind = SupportShape::Kind::box;
    s.half_size = 0.5 * b->size;
    int longest = 0;
    s.half_size.maxCoeff(&longest);
    s.capsule_axis = Vec3::Unit(longest);
    s.capsule_half_length = s.half_size[longest];
    s.capsule_radius = std::hypot(s.half_size[(longest + 1) % 3], s.half_size[(longest + 2) % 3]);
  } else if (const auto* c = std::get_if<Cylinder>(&shape)) {
    s.kind = SupportShape::Kind::cylinder;
    s.radius = c->radius;
    s.half_length = 0.5 * c->length;
    s.capsule_half_length = s.half_length;
    s.capsule_radius = s.radius;
  } else if (const auto* p = std::get_if<Sphere>(&shape)) {
    s.kind = SupportShape::Kind::sphere;
    s.radius = p->radius;
    s.capsule_radius = p->radius;
  }
  return s;
}

double support_offset(const SupportShape& shape, const Mat3& rotation, const Vec3& n) {
  switch (shape.kind) {
    case SupportShape::Kind::box:
      return shape.half_size[0] * std::abs(n.dot(rotation.col(0))) + shape.half_size[1] * std::abs(n.dot(rotation.col(1))) +
             shape.half_size[2] * std::abs(n.dot(rotation.col(2)));
    case SupportShape::Kind::cylinder: {
      // The end disc's rim, or the end face's centre when n runs along the axis.
      const double along = n.dot(rotation.col(2));
      return shape.half_length * std::abs(along) + shape.radius * std::sqrt(std::max(0.0, 1.0 - along * along));
    }
    case SupportShape::Kind::sphere: return shape.radius;
    case SupportShape::Kind::none: break;
  }
  return std::numeric_limits<double>::infinity();
}

double triangle_lower_bound(const SupportShape& shape, const Vec3& centre, const Mat3& rotation,
                            const std::vector<BoundTriangle>& triangles) {
  double best = std::numeric_limits<double>::infinity();
  const Vec3 axis = rotation * shape.capsule_axis;
  for (const BoundTriangle& t : triangles) {
    const Vec3 to = t.centre - centre;
    const double along = std::clamp(to.dot(axis), -shape.capsule_half_length, shape.capsule_half_length);
    const double capsule = (to - along * axis).norm() - shape.capsule_radius - t.radius;
    if (capsule >= best) continue;  // the triangle's gap is at least this: it cannot lower the least
    double gap = capsule;
    if (t.normal.squaredNorm() > 0.0) {
      // The shape spans [s − e, s + e] along the normal; the plane lies at 0.
      const double s = t.normal.dot(centre) - t.offset;
      gap = std::max(gap, std::abs(s) - support_offset(shape, rotation, t.normal));
      for (int e = 0; e < 3; ++e) {
        const Vec3& m = t.edge_normal[static_cast<std::size_t>(e)];
        if (m.squaredNorm() == 0.0) continue;
        // The shape's nearest extent along m, less the edge's: the triangle lies at or below it.
        gap = std::max(gap, m.dot(centre) - support_offset(shape, rotation, m) - t.edge_offset[static_cast<std::size_t>(e)]);
      }
    }
    best = std::min(best, gap);
  }
  return best;
}

}  // namespace robotour
