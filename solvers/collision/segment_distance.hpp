#pragma once
// The least distance between two line segments in space (either may be a single point): the
// cheap lower bound the collision check puts in front of FCL's queries, with each shape wrapped in
// a capsule (a segment and a radius; collision_model.cpp).
#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

// min |x − y| over x on [p0, p1] and y on [q0, q1].
double segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

}  // namespace robotour
