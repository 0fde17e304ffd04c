#pragma once
// The deterministic starts of the path optimiser (docs/path_optimisers.md). Start i depends only
// on the pair and on the best path found by the starts before it, never on how many starts there
// are, so the starts of a smaller `starts` setting are a prefix of a larger one's: more effort
// is never worse.
//   0      the straight joint line;
//   1, 2   with obstacles: end slopes that follow the task-space chord, tilted away from every
//          plane an end point touches (the straight joint line usually bulges through the plane);
//   3      the fold start: fast and folding out of the higher end, slow into the lower one (the
//          basin of the worst bench pairs, which none of the others reaches); only for
//          moves that go up or down enough (fold_applies), skipped for the others;
//   then   seeded perturbations, alternately of the straight line and of the best path so far.
// The default (4) is the first four: further starts found better basins on a few pairs only,
// at about 0.2 ms each (bench/log/transfer_solver.md, "Transfer solver: four starts, each run further").
#include <functional>

#include "solvers/path/hermite_path.hpp"
#include "solvers/robot/robot_model.hpp"
#include "solvers/transfer/path_geometry.hpp"

namespace robotour {

class StartSlopes {
 public:
  // The index of the fold start: right after the starts that need no search (straight line and
  // chords), ahead of the perturbations (which are numbered without it, start_slopes.cpp).
  static constexpr int kFoldStart = 3;
  // The optimiser's objective (coarse T*, +inf without a time law): the fold start is the fastest
  // of a small family.
  using TimeOf = std::function<double(const Slopes&)>;

  StartSlopes(const RobotModel& model, const PathGeometry& geometry);

  // The box |u_i| ≤ w_i of the slopes for this pair: a few times the largest joint move (every
  // joint may bend, e.g. fold the elbow, or curve around a plane), with a floor so that a tiny
  // move still has room.
  static Slopes box_half_widths(const JointVec& qa, const JointVec& qb);

  // Start `index` for qa → qb, given the best slopes found so far (the straight line if none).
  Slopes start(int index, const JointVec& qa, const JointVec& qb, const Slopes& best_so_far, const Slopes& w,
               const TimeOf& time_of);
  // Whether the fold start is made for this pair (the move goes up or down enough); when not,
  // the solver skips start kFoldStart.
  bool fold_applies(const JointVec& qa, const JointVec& qb) const;

 private:
  JointVec joint_slope_for(const JointVec& q, const Vec3& tip_velocity);
  Slopes task_space_start(double retreat, const JointVec& qa, const JointVec& qb, const Slopes& w);
  // V(qb) − V(qa) by the trapezoid rule on the gravity torques (∂V/∂q): < 0 when qa is higher.
  double potential_change(const JointVec& qa, const JointVec& qb) const;
  JointVec inertia_descent(const JointVec& q, const JointVec& dq) const;
  Slopes fold_start(const JointVec& qa, const JointVec& qb, const Slopes& w, const TimeOf& time_of) const;
  Slopes perturbed(int index, const Slopes& centre, const Slopes& w) const;

  const RobotModel& model_;
  const PathGeometry& geometry_;
  RobotData data_;
};

}  // namespace robotour
