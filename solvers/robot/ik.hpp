#pragma once
// Inverse kinematics of the tool point: every joint configuration that puts the tip on a target.
// Closed form for the "elbow family" (both presets and any chain with the same geometry, detected
// from the model itself), damped-least-squares multi-start numerical IK for any other chain.
#include <string>
#include <vector>

#include "solvers/robot/robot_model.hpp"

namespace robotour {

// One configuration reaching the target. branch is front_up, front_down, back_up or back_down
// (docs/robots.md: front = the waist angle within ±90° of the target's azimuth atan2(y, x); up = the
// elbow above the line from the shoulder to the target), or ik0, ik1, ... for a chain where those
// words have no meaning (no vertical waist) or do not tell its solutions apart. Pose IK
// (pose_ik.hpp) appends the wrist branch: front_up_noflip, front_up_flip, ...
struct IkSolution {
  std::string branch;
  JointVec q;
};

// Tool-point IK fixes three joints; solve_ik and ik_failure_reason take arms of this many joints
// (others: ModelError).
inline constexpr int kPositioningDof = 3;

// a wrapped to [−π, π].
double wrap_angle(double a);
// Picks, per joint, the representative q + 2πk inside the limits (smallest |q| if several).
// Returns the index of the first joint that has none (q unchanged), or −1 when q now lies within
// the limits.
int fit_to_limits(const RobotModel& model, JointVec& q);
// True when every joint of a and b agrees to tol modulo 2π.
bool same_configuration(const JointVec& a, const JointVec& b, double tol);

// The branch names of the elbow family, in the order solve_ik lists them.
const std::vector<std::string>& elbow_branch_names();

// True when the model is an elbow-family arm: the waist axis is the world z axis, the shoulder
// axis is horizontal at q = 0, and the elbow axis is parallel to the shoulder axis (any lateral,
// shoulder and elbow offsets). Such arms get the closed-form solver.
bool has_closed_form_ik(const RobotModel& model);

// Every distinct configuration within the joint limits whose tip is at target (world frame),
// named and listed in the fixed order front_up, front_down, back_up, back_down (numerical names
// in lexicographic order of q). Angles are the representatives inside the limits (smallest |q|
// when several are). Empty when the target cannot be reached; ik_failure_reason says why.
std::vector<IkSolution> solve_ik(const RobotModel& model, const Vec3& target);

// Why solve_ik(model, target) is empty, for a human: out of reach, inside the inner hole (too
// close to the waist axis or to the shoulder), or reachable only outside the joint limits (naming
// the joint). Empty string when the target is reachable.
std::string ik_failure_reason(const RobotModel& model, const Vec3& target);

}  // namespace robotour
