#pragma once
// A proven upper bound on every joint's acceleration |q̈_j| over every state an arm can be in
// while it respects its torque and velocity limits, and the least time of a rest-to-rest joint
// motion under such bounds (docs/lower_bounds.md, "A torque-aware transfer bound").
//
// From M(q) q̈ = τ − h(q, q̇) − friction(q̇): for every q (all angles: M and h depend on q only
// through cos and sin), every |q̇_j| ≤ v_j and every |τ_j| ≤ τ_b,j, |q̈| ≤ |M(q)⁻¹| s with
// s_j = τ_b,j + max |h_j| + max |friction_j|. The bound over a box of angles is proven by
// interval arithmetic (outward-rounded) over the Newton–Euler recursion, with M(q)⁻¹ enclosed by
// a Neumann series around the inverse of the box's midpoint matrix; a deterministic
// branch-and-bound splits the boxes where the bound is loosest, within a budget of boxes.
#include <vector>

#include "solvers/robot/robot_model.hpp"

namespace robotour {

struct AccelerationBoundSettings {
  // Boxes of joint angles evaluated at most; each costs about dof + 1 interval Newton–Euler passes.
  int max_boxes = 4000;
  // Refinement stops once no box's bound exceeds, by more than this fraction, the largest
  // value of the same bound at any box centre seen (a lower estimate of what refinement could reach).
  double tolerance = 0.02;
  // The velocity and torque bounds are raised by these fractions first, the margins by which a
  // verified transfer may pass them between the points its verification checks.
  double velocity_margin = 1e-6;
  double torque_margin = 1e-3;
};

// lower_j ≤ q̈_j ≤ upper_j.
struct AccelerationRange {
  JointVec lower, upper;
};

struct AccelerationBound {
  JointVec limit;          // |q̈_j| ≤ limit_j, rad/s²; +inf where no box budget proved one
  bool certified = false;  // every joint's limit is finite
  int boxes = 0;           // boxes evaluated
  int unresolved = 0;      // boxes left where the interval enclosure of M⁻¹ failed
};

// Deterministic (no clock, no threads).
AccelerationBound certified_acceleration_bound(const RobotModel& model, const AccelerationBoundSettings& settings = {});

// Certified bounds per cell of a grid over the angles of joints 1..n−1 (joint 0's angle never
// changes M, and the bounds hold for all of its values), merged into coarser levels so that a box
// of any size is covered by a few cells. Arms of more than `max_grid_joints` + 1 joints get a
// single cell, the bound of certified_acceleration_bound.
struct AccelerationMapSettings {
  AccelerationBoundSettings bound;
  int cells_per_joint = 256;  // a power of two: 0.025 rad cells
  int max_grid_joints = 2;    // 256² cells; beyond, the grid's size grows as 256^(n−1)
  int split_depth = 4;       // an unresolved cell is bisected up to this many times
};

class AccelerationMap {
 public:
  AccelerationMap() = default;
  AccelerationMap(const RobotModel& model, const AccelerationMapSettings& settings = {});
  // The range of q̈ at every state whose angles q_k, k ≥ 1, lie in [lo_k, hi_k] (any joint 0
  // angle; lo_0, hi_0 unread), any |q̇| ≤ v and |τ| ≤ τ_b; ±inf where no bound was proven.
  AccelerationRange over(const JointVec& lo, const JointVec& hi) const;
  // True when a box of these half-widths (per joint, around any centre) covers every cell, so
  // that `over` reads the whole map.
  bool spans_all(const JointVec& half_width) const;
  int dof() const { return dof_; }
  bool empty() const { return dof_ == 0; }
  int unresolved_cells() const { return unresolved_; }
  // Per joint, the smallest acceleration (towards or against a move) any cell allows: it sizes
  // the largest bound a pair can have.
  JointVec least() const;

 private:
  int dof_ = 0;
  int dims_ = 0;  // angle dimensions of the grid (joints 1..dims_)
  std::vector<int> cells_;  // cells per dimension at each level (level 0 the finest)
  std::vector<std::vector<AccelerationRange>> levels_;
  int unresolved_ = 0;
};

// A lower bound of the time of any rest-to-rest motion from qa to qb with |q̇_j| ≤ speed_j and
// the accelerations `map` allows: every joint j covers |Δq_j| under bang-coast-bang limits, and a
// motion of time T keeps q_j within v_j·T/2 of the midpoint (qa_j + qb_j)/2, so its
// accelerations are bounded by the map over that box; the largest T consistent with both
// (T ≤ the joints' least time under the box of T, found by bisection) is returned. speed
// includes any margin.
double rest_to_rest_transfer_bound(const AccelerationMap& map, const JointVec& qa, const JointVec& qb,
                                   const JointVec& speed);

// The least time of a motion over `distance` ≥ 0 from rest to rest with |q̇| ≤ speed, an
// acceleration towards the goal of at most `accelerate` and against it of at most `brake`
// (both > 0): √(2·d·s) with s = 1/accelerate + 1/brake if 2·d ≤ v²·s, else d/v + v·s/2.
double rest_to_rest_time(double distance, double speed, double accelerate, double brake);

// The least time of a motion over `distance` ≥ 0 from rest to rest with |q̇| ≤ speed and
// |q̈| ≤ acceleration: 2·√(d/A) when d ≤ v²/A (bang-bang), else d/v + v/A (bang-coast-bang).
// acceleration = +inf gives d/v.
double rest_to_rest_time(double distance, double speed, double acceleration);

}  // namespace robotour
