#pragma once
// The geometric side of a transfer: joint position limits and obstacle planes, checked on a
// Hermite path. This is the one implementation of those checks; the optimisers' cheap pre-checks,
// Ipopt's sampled constraint rows and the verification all call it (docs/transfer.md).
//
// A plane keeps the tool tip on its non-normal side with a clearance that grows away from the
// end points: n·(tip(s) − p) + 4c·s(1 − s) ≤ 0. The end points themselves may lie on the plane
// (drilling points do), so the clearance is zero there and c in the middle of the path. A model
// with guarded points (RobotModel::guarded_points: the flange behind a tool) has the same
// condition for each of them too; the guarded points are numbered 0 (the tip), 1, 2, ...
#include <string>
#include <vector>

#include "solvers/path/hermite_path.hpp"
#include "solvers/collision/collision_model.hpp"
#include "solvers/collision/continuous_check.hpp"
#include "solvers/robot/robot_model.hpp"
#include "solvers/transfer/plane_certificate.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

class PathGeometry {
 public:
  // Metres or radians: a violation up to this size counts as none. It absorbs the rounding of
  // forward kinematics (~1e-15 m) and of an end point projected onto its plane, far below any
  // machining tolerance.
  static constexpr double kTolerance = 1e-9;

  // `collision` (may be null: planes only) must outlive this object. The collision state is this
  // object's own, so a PathGeometry with one is used by one thread at a time.
  PathGeometry(const RobotModel& model, std::vector<PlaneObstacle> obstacles,
               std::shared_ptr<const CollisionModel> collision = nullptr);

  const std::vector<PlaneObstacle>& obstacles() const { return obstacles_; }
  bool has_obstacles() const { return !obstacles_.empty() || has_collision(); }
  bool has_collision() const { return collision_ != nullptr; }
  // The robot cell's collision model (null: planes only).
  const CollisionModel* collision_model() const { return collision_model_.get(); }

  // m: the optimisers' collision rows ask for this much more than the clearance, so that an
  // optimum resting on its rows keeps room for the continuous check between the samples and for
  // what the rows' spheres leave out (a cylinder's rim, 0.41 of its radius: 8 mm on the drill).
  // On the example cell's 200 bench pairs 12 mm made the certified times no slower (geometric
  // means 0.9935 and 1.0000) at 0.71× and 0.81× the CPU of 2 mm; 8, 16 and 20 mm did worse on one
  // set or the other (bench/log/cell.md, "The rows' margin").
  static constexpr double kCollisionRowMargin = 12e-3;
  // The optimisers' collision row at configuration q: (required + kCollisionRowMargin − distance)
  // of the closest pair, ≤ 0 when clear, and its gradient in q, as the cell's ClearanceProxy
  // approximates them (clearance_proxy.hpp: spheres on the links against a distance field of the
  // obstacles, no FCL query). Only with has_collision(). The certified check measures the real
  // shapes.
  double collision_row(const JointVec& q, JointVec* gradient) const;
  // d(distance)/dq of the closest pair at q, measured exactly (FCL): the way out of the closest
  // contact. Only with has_collision().
  JointVec clearance_gradient(const JointVec& q) const;
  // A new pair of end configurations for the collision check (ContinuousCheck::start_pair).
  void start_pair() {
    if (collision_) collision_->start_pair();
  }
  // Seconds this object has spent in collision queries (0 without a cell), for the cost figures.
  double collision_seconds() const { return collision_ ? collision_->data().seconds() : 0.0; }
  long collision_queries() const { return collision_ ? collision_->data().queries() : 0; }
  CheckCounts collision_checks() const { return collision_ ? collision_->counts() : CheckCounts{}; }

  // The points the planes keep out: the tip and the model's guarded points.
  int guarded_count() const { return 1 + static_cast<int>(model_.guarded_points.size()); }
  // n·(x(q) − p) + 4c·s(1 − s) for guarded point `point` at the path point q at parameter s:
  // > 0 means inside the obstacle (or its clearance band).
  double point_plane_value(const PlaneObstacle& o, const JointVec& q, double s, int point) const;
  // Its gradient in q, nᵀ · d x / d q (the constant clearance term has none).
  JointVec point_plane_gradient(const PlaneObstacle& o, const JointVec& q, int point) const;
  // The same two from the guarded point's world position x and the world origins and axes of the
  // joint frames (BatchedKinematics), so that the optimisers' sampled rows pay for the kinematics
  // of all their samples in one batch.
  double point_plane_value(const PlaneObstacle& o, const Vec3& x, double s) const;
  JointVec point_plane_gradient(const PlaneObstacle& o, const Vec3& x, const Vec3* origins, const Vec3* axes) const;
  // The largest point_plane_value over the guarded points.
  double plane_value(const PlaneObstacle& o, const JointVec& q, double s) const;
  // Whether the configuration q puts guarded point `point` (default: the tool tip) on plane o
  // (within kTolerance).
  bool touches(const PlaneObstacle& o, const JointVec& q, int point = 0) const;

  // Largest violation of the end configurations alone (joint limits, planes); no path can fix it.
  double endpoint_violation(const JointVec& qa, const JointVec& qb, std::string* why) const;
  // The same for a configuration where the arm stops away from the task points (a detour's
  // stop): within the limits, the guarded points the full clearance off every plane (not the
  // band that narrows to the ends of a path), and the cell's clearance.
  // Exact where it is above kTolerance (the only use: whether the stop is clear).
  double stop_violation(const JointVec& q) const;
  // The certified check of a candidate path: the exact joint range, and every plane bounded by
  // PlaneCertificate (plane_certificate.hpp) down to intervals of 1/`intervals`, below which a
  // golden-section search decides. Returns the largest violation found (the first one on a plane,
  // refined), ≤ kTolerance when the path is clear; `why` (when given) says what is violated.
  double certified_violation(const HermitePath& path, int intervals, std::string* why) const;

 private:
  // Guarded point `point` (0: the tip) in world coordinates, from forward kinematics.
  Vec3 guarded_position(const RobotData& data, int point) const;
  const char* what_is_guarded() const { return guarded_count() == 1 ? "tool" : "tool (tip or flange)"; }

  RobotModel model_;
  std::vector<PlaneObstacle> obstacles_;
  // Per guarded point (0: the tip): the model with that point as its tip, and its certificate.
  std::vector<RobotModel> point_models_;
  std::vector<PlaneCertificate> certificates_;
  std::shared_ptr<const CollisionModel> collision_model_;
  std::unique_ptr<ContinuousCheck> collision_;  // this object's collision state (not thread-safe)
};

}  // namespace robotour
