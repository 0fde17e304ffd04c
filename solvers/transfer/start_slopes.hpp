#pragma once
// The deterministic starts of the path optimiser (docs/path_optimisers.md). Start i depends only
// on the pair and on the best path found by the starts before it, never on how many starts there
// are, so the starts of a smaller `starts` setting are a prefix of a larger one's: more effort
// is never worse.
//   0      the straight joint line;
//   1, 2   with obstacles: end slopes that follow the task-space chord, tilted away from every
//          plane an end point touches (the straight joint line usually bulges through the plane);
//   then   seeded perturbations, alternately of the straight line and of the best path so far.
#include "solvers/path/hermite_path.hpp"
#include "solvers/robot/robot_model.hpp"
#include "solvers/transfer/path_geometry.hpp"

namespace robotour {

class StartSlopes {
 public:
  StartSlopes(const RobotModel& model, const PathGeometry& geometry);

  // The box |u_i| ≤ w_i of the slopes for this pair: a few times the largest joint move (every
  // joint may bend, e.g. fold the elbow, or curve around a plane), with a floor so that a tiny
  // move still has room.
  static Slopes box_half_widths(const JointVec& qa, const JointVec& qb);

  // Start `index` for qa → qb, given the best slopes found so far (the straight line if none).
  Slopes start(int index, const JointVec& qa, const JointVec& qb, const Slopes& best_so_far, const Slopes& w);

 private:
  JointVec joint_slope_for(const JointVec& q, const Vec3& tip_velocity);
  Slopes task_space_start(double retreat, const JointVec& qa, const JointVec& qb, const Slopes& w);
  Slopes perturbed(int index, const Slopes& centre, const Slopes& w) const;

  const RobotModel& model_;
  const PathGeometry& geometry_;
  RobotData data_;
};

}  // namespace robotour
