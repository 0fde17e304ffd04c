#pragma once
// A cheap lower bound on the distance between a convex link shape (box, cylinder, sphere) and the
// triangles of one mesh part, for the certified sweep (continuous_check.hpp) and the closest-pair
// search. Per triangle it takes the greatest of separating gaps: along the triangle's normal
// (the shape's gap to the triangle's plane, from the shape's support function), along each
// edge's outward normal in that plane, and between the shape's bounding capsule and the
// triangle's bounding sphere. The part's bound is the least over its triangles.
//
// The plane gap is exact when the closest point of the triangle lies inside it: a link face-on
// to a smooth part, which is where FCL's distance visits nearly every triangle of the part with
// GJK (some 70 µs a query on the example cell; this bound costs about a microsecond). Across a
// crease of the surface the two planes pass a little in front of it, so the bound is lower than
// the distance, never higher: the certificate may use it wherever it leaves room enough, and
// asks FCL where it does not (docs/collision.md, "What is guaranteed").
#include <array>
#include <vector>

#include "solvers/collision/cell.hpp"

namespace robotour {

struct BoundTriangle {
  Vec3 normal = Vec3::Zero();  // unit; zero for a degenerate triangle, which has no plane gap
  double offset = 0.0;         // normal · (its vertices)
  // In the triangle's plane, each edge's outward unit normal and the edge's offset along it: a
  // shape beyond an edge's line is at least that far from the triangle (a wall seen edge-on).
  std::array<Vec3, 3> edge_normal{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  std::array<double, 3> edge_offset{0.0, 0.0, 0.0};
  Vec3 centre = Vec3::Zero();  // the centroid
  double radius = 0.0;         // the farthest vertex from the centroid
};

// The triangles of `mesh` placed by `pose` (local → world), in world coordinates.
std::vector<BoundTriangle> bound_triangles(const TriangleMesh& mesh, const Pose& pose);

// A convex primitive's extent along any direction (its support function about its centre).
struct SupportShape {
  enum class Kind { none, box, cylinder, sphere };
  Kind kind = Kind::none;          // none: not a primitive (a mesh link): no bound
  Vec3 half_size = Vec3::Zero();   // a box's half edges
  double radius = 0.0;             // a cylinder's or a sphere's
  double half_length = 0.0;        // a cylinder's, along its local z
  // The shape lies within `capsule_radius` of the segment ±capsule_half_length along its local
  // `capsule_axis` (through the centre): long links are far tighter in it than in a sphere.
  Vec3 capsule_axis = Vec3::UnitZ();
  double capsule_half_length = 0.0, capsule_radius = 0.0;
};
SupportShape support_shape(const Shape& shape);

// max over the shape of n · (x − centre), for the shape turned by `rotation` (local → world) and
// a unit direction n.
double support_offset(const SupportShape& shape, const Mat3& rotation, const Vec3& n);

// The bound described above for `shape` centred at `centre` and turned by `rotation`, in metres
// (≤ 0 where the shape may touch a triangle); +inf without triangles. Kind::none is not bounded.
double triangle_lower_bound(const SupportShape& shape, const Vec3& centre, const Mat3& rotation,
                            const std::vector<BoundTriangle>& triangles);

}  // namespace robotour
