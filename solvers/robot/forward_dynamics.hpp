#pragma once
// Forward dynamics of the joint chain: the joint accelerations a torque produces,
//   q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q) − viscous ∘ q̇ − coulomb ∘ sign(q̇)),
// with τ the motor torque (what inverse_dynamics returns for that q̈). The collocation reference
// and its forward check integrate it (solvers/transfer/collocation/, docs/collocation.md).
#include "solvers/robot/robot_model.hpp"

namespace robotour {

JointVec forward_dynamics(const RobotModel& model, const JointVec& q, const JointVec& qd, const JointVec& tau);

}  // namespace robotour
