#pragma once
// Inverse kinematics of the whole tool pose (tip position and flange rotation) for arms of 6 or 7
// joints: closed form for spherical-wrist arms (the last three axes meet in one point, detected
// from the model), damped-least-squares multi-start numerical IK for any other chain. A 7-joint
// chain is solved with its redundant joint held (docs/robots.md, "Pose IK").
#include <string>
#include <vector>

#include "solvers/robot/ik.hpp"
#include "solvers/robot/robot_model.hpp"

namespace robotour {

// Pose IK fixes six joints; solve_pose_ik and pose_ik_failure_reason take arms of at least this
// many joints (others: ModelError).
inline constexpr int kPoseDof = 6;

// A tool pose: the world position of the model's tip and the world rotation of the last
// joint's frame (the flange; columns = its x, y, z axes; the tool's approach axis is the
// flange z axis).
struct PoseTarget {
  Vec3 tip;
  Mat3 flange_rotation;
};

// The closed-form branch names of an elbow-family arm with a spherical wrist, in the order
// solve_pose_ik lists them: front_up_noflip, front_up_flip, front_down_noflip, ..., back_down_flip.
const std::vector<std::string>& pose_branch_names();

// The tool pose of configuration q (forward kinematics).
PoseTarget tool_pose(const RobotModel& model, const JointVec& q);

// Every distinct configuration within the joint limits with tip_position == target.tip and
// flange rotation == target.flange_rotation, named and in a fixed, documented order:
//  - closed form: the wrist centre's position branches in solve_ik's order (front_up, front_down,
//    back_up, back_down, or ik0, ik1, ... for a non-elbow arm), each with the wrist's two branches
//    "_noflip" then "_flip" (e.g. front_up_noflip, front_up_flip, front_down_noflip, ...): noflip is
//    the wrist solution with the larger wrap_angle(q5), i.e. q5 >= 0 for the usual wrist that is
//    straight at q5 = 0, whose two solutions are (q4, q5, q6) and (q4 ± π, −q5, q6 ± π). At the
//    wrist singularity (axes 4 and 6 aligned) only q4 + q6 is determined: q4 = 0 is chosen and one
//    configuration ("_noflip") is listed;
//  - numerical: ik0, ik1, ... in lexicographic order of q.
// Angles are the representatives inside the limits (smallest |q| when several are), distinct
// modulo 2π. Empty when unreachable. Requires model.dof() >= 6 (ModelError otherwise).
std::vector<IkSolution> solve_pose_ik(const RobotModel& model, const PoseTarget& target);

// Why solve_pose_ik is empty, for a human ("" when reachable).
std::string pose_ik_failure_reason(const RobotModel& model, const PoseTarget& target);

// True when solve_pose_ik uses the closed form for this model: 6 joints (or 7, with the held
// joint removed) whose last three axes intersect in one point, the fourth and fifth and the fifth
// and sixth axes not parallel.
bool has_closed_form_pose_ik(const RobotModel& model);

// The numerical solver alone (what solve_pose_ik uses for chains without a closed form), with the
// same naming (ik0, ik1, ...), order and limits handling; the tests compare it with the closed form.
std::vector<IkSolution> solve_pose_ik_numerical(const RobotModel& model, const PoseTarget& target);

// The joint a 7-joint chain holds fixed during pose IK (0-based: the third joint, the upper-arm
// rotation of the common S-R-S arms) and the value it is held at: 0 when inside its limits, else
// the middle of its range.
inline constexpr int kHeldJoint = 2;
double held_joint_value(const RobotModel& model);

// solve_pose_ik for a 7-joint chain with joint kHeldJoint held at `held` (rad, within its limits)
// instead of held_joint_value: sampling it explores each branch's self-motion. ModelError for
// other joint counts or a value outside the limits.
std::vector<IkSolution> solve_pose_ik_holding(const RobotModel& model, const PoseTarget& target, double held);

}  // namespace robotour
