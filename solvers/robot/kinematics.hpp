#pragma once
#include <array>
// Forward kinematics of the tool point and its (positional) geometric Jacobian; the tool's full
// pose Jacobian (tip velocity and flange angular velocity) for pose IK.
#include "solvers/robot/robot_model.hpp"

namespace robotour {

// Fills data with every joint frame and the tip; returns the world tip position.
Vec3 forward_kinematics(const RobotModel& model, RobotData& data, const JointVec& q);
// World tip position only (no data needed).
Vec3 tip_position(const RobotModel& model, const JointVec& q);
// d tip / d q (3 × dof): column i = z_i × (tip − o_i) in the world frame.
TipJacobian tip_jacobian(const RobotModel& model, RobotData& data, const JointVec& q);
// d (tip, flange rotation) / d q (6 × dof): rows 0–2 are tip_jacobian's, rows 3–5 the world
// angular velocity of the flange per unit rate of joint i (its world axis z_i).
using PoseJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxDof>;
PoseJacobian pose_jacobian(const RobotModel& model, RobotData& data, const JointVec& q);
// The joint frames as the batched kernels (FusedPathDynamics, BatchedKinematics) see them: each
// re-expressed in a constant orthonormal basis B_i whose z is the joint axis, so that a joint
// rotation is Rz(q) after a fixed matrix: x in the parent's basis = rotation · Rz(q_i) · x in B_i,
// with rotation = B_i−1ᵀ · R_i · B_i and origin = B_i−1ᵀ · o_i (B_−1 = I, the world frame).
struct AxisAlignedJoint {
  Mat3 basis;     // B_i: joint i's frame → its axis-aligned one (columns u, v, axis)
  Mat3 rotation;  // B_i−1ᵀ · rotation_i · B_i
  Vec3 origin;    // B_i−1ᵀ · origin_i
};
std::array<AxisAlignedJoint, kMaxDof> axis_aligned_joints(const RobotModel& model);
// World orientation of the last joint's frame (the flange) after forward_kinematics filled data.
inline const Mat3& flange_rotation(const RobotModel& model, const RobotData& data) {
  return data.world_rotation[model.dof() - 1];
}

}  // namespace robotour
