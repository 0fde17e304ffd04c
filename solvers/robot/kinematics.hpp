#pragma once
// Forward kinematics of the tool point and its (positional) geometric Jacobian.
#include "solvers/robot/robot_model.hpp"

namespace robotour {

// Fills data with every joint frame and the tip; returns the world tip position.
Vec3 forward_kinematics(const RobotModel& model, RobotData& data, const Vec3& q);
// World tip position only (no data needed).
Vec3 tip_position(const RobotModel& model, const Vec3& q);
// d tip / d q (3×3): column i = z_i × (tip − o_i) in the world frame.
Mat3 tip_jacobian(const RobotModel& model, RobotData& data, const Vec3& q);

}  // namespace robotour
