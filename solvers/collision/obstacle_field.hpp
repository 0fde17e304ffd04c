#pragma once
// A sampled distance field of a cell's solid obstacles: on a regular grid around them each node
// holds its distance to the nearest obstacle (negative inside a box, cylinder or sphere; a mesh
// reads 0 inside), and between the nodes the field is interpolated trilinearly. The optimisers'
// collision rows measure the arm against it (clearance_proxy.hpp): eight loads per sphere instead
// of FCL queries of tens of microseconds each. It approximates; it certifies nothing. The
// certified check (continuous_check.hpp) measures the real shapes with FCL.
#include <array>
#include <vector>

#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

class CollisionModel;

class ObstacleField {
 public:
  // m: the grid spacing. Where a row is near its bound, a sphere of the arm (2 cm in radius or
  // more) is about a clearance from an obstacle, so its centre is 2.5 cm or more away; there the
  // distance is smooth and a 1-cm grid interpolates it to a fraction of a millimetre
  // (ObstacleField.InterpolatesTheDistanceWhereTheArmsSpheresAre). A finer grid costs its nodes'
  // queries: 8 times as many per halving.
  static constexpr double kSpacing = 0.02;
  // m: how far around the obstacles the grid reaches. Beyond it the field reads kReach with no
  // gradient: the arm's largest spheres (6 cm) are then 6 cm clear, where no row is near its
  // bound.
  static constexpr double kReach = 0.09;

  // The field of `model`'s solid obstacles (empty without any).
  explicit ObstacleField(const CollisionModel& model);

  bool empty() const { return values_.empty(); }
  long nodes() const { return static_cast<long>(values_.size()); }
  // The distance from the world point x to the nearest obstacle, interpolated (kReach beyond the
  // grid), and its gradient in x (when given).
  double distance(const Vec3& x, Vec3* gradient = nullptr) const;

 private:
  double node(int i, int j, int k) const {
    return values_[static_cast<std::size_t>((k * count_[1] + j) * count_[0] + i)];
  }

  Vec3 origin_ = Vec3::Zero();  // the node (0, 0, 0), world frame
  std::array<int, 3> count_{0, 0, 0};
  std::vector<double> values_;  // x fastest, then y, then z
};

}  // namespace robotour
