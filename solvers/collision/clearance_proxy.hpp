#pragma once
// The optimisers' cheap model of the cell (PathGeometry::collision_row): each link shape as a row
// of spheres along the axis of its bounding capsule, measured against the obstacles' sampled
// distance field (obstacle_field.hpp) and against the spheres of the links it must keep apart
// from. A collision row at an iterate then costs a few microseconds instead of a closest-pair
// search of FCL queries (bench/RESULTS.md, "Robot cell"). It approximates the shapes to a few
// millimetres either way; the certified check still measures every candidate's real shapes with
// FCL, so no result relies on it.
#include <utility>
#include <vector>

#include "solvers/collision/collision_model.hpp"
#include "solvers/collision/obstacle_field.hpp"

namespace robotour {

class ClearanceProxy {
 public:
  // Spheres along a capsule's axis are at most this share of their radius apart: the arm's
  // surface between two of them then dips in by 3 % of the radius (1.3 mm on the UR5's 4.25-cm
  // upper arm).
  static constexpr double kSphereSpacing = 0.5;

  explicit ClearanceProxy(const CollisionModel& model);

  struct LinkSphere {
    int link = 0;
    Vec3 centre = Vec3::Zero();  // in the link's body frame (the world for a base link)
    double radius = 0.0;
  };
  const std::vector<LinkSphere>& spheres() const { return spheres_; }
  const ObstacleField& field() const { return field_; }

  // The least (distance − required) over the model's pairs at the configuration `data` was last
  // set to, as the spheres and the field see it, and its gradient in q (when given).
  double margin(const CollisionData& data, JointVec* gradient = nullptr) const;

 private:
  // The world centre of sphere s at the configuration `data` was last set to.
  Vec3 world_centre(const CollisionData& data, const LinkSphere& s) const;
  // Adds sign · d(n · x)/dq to `gradient`, for a world point x riding on `link`'s body.
  void add_point_gradient(const CollisionData& data, int link, const Vec3& x, const Vec3& n, double sign,
                          JointVec& gradient) const;

  const CollisionModel& model_;
  ObstacleField field_;
  std::vector<LinkSphere> spheres_;
  // Per link: one sphere holding all of its spheres (body frame), so that a link, or a pair of
  // links, that cannot come closer than the best margin found so far is passed over whole.
  std::vector<LinkSphere> link_bound_;
  std::vector<int> first_sphere_;  // link l's spheres: [first_sphere_[l], first_sphere_[l + 1])
  std::vector<double> obstacle_required_;  // per link: its required distance to the obstacles (< 0: none)
  std::vector<std::pair<int, int>> self_pairs_;  // link pairs that must keep apart (required 0)
};

}  // namespace robotour
