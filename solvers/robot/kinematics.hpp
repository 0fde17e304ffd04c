#pragma once
// Forward kinematics of the tool point and its (positional) geometric Jacobian.
#include "solvers/robot/robot_model.hpp"

namespace robotour {

// Fills data with every joint frame and the tip; returns the world tip position.
Vec3 forward_kinematics(const RobotModel& model, RobotData& data, const JointVec& q);
// World tip position only (no data needed).
Vec3 tip_position(const RobotModel& model, const JointVec& q);
// d tip / d q (3 × dof): column i = z_i × (tip − o_i) in the world frame.
TipJacobian tip_jacobian(const RobotModel& model, RobotData& data, const JointVec& q);
// World orientation of the last joint's frame (the flange) after forward_kinematics filled data.
inline const Mat3& flange_rotation(const RobotModel& model, const RobotData& data) {
  return data.world_rotation[model.dof() - 1];
}

}  // namespace robotour
