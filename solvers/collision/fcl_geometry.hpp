#pragma once
// The FCL side of CollisionModel, shared by the .cpp files of solvers/collision that query FCL
// (the model itself and the obstacle field); nothing outside this folder includes FCL.
#include <fcl/fcl.h>

#include <memory>
#include <vector>

#include "solvers/collision/collision_model.hpp"
#include "solvers/collision/triangle_bound.hpp"

namespace robotour {

// FCL's GJK stops when the distance changes by less than this (m): far below any clearance, and
// the certification subtracts it from every distance it relies on (continuous_check.cpp).
inline constexpr double kGjkTolerance = 1e-7;
// FCL's own GJK (GST_INDEP) rather than libccd's: libccd's distance between two boxes is off by
// up to 5 % at some offsets (an over-estimate, which a certificate cannot accept), while the
// independent solver is exact on the same cases (tests/unit/test_collision.cpp checks closed forms).
inline constexpr fcl::GJKSolverType kSolver = fcl::GST_INDEP;

struct CollisionModel::Geometry {
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> links, obstacles;  // obstacles: one per part
  std::vector<fcl::Transform3d> link_pose;  // link → its body's joint frame (world for the base)
  std::vector<fcl::Transform3d> obstacle_pose;
  // The cheap bound's side (triangle_bound.hpp): each link's primitive, each part's triangles in
  // the world (empty for a primitive obstacle).
  std::vector<SupportShape> link_support;
  std::vector<std::vector<BoundTriangle>> part_triangles;
};

}  // namespace robotour
