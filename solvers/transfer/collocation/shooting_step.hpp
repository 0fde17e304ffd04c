#pragma once
// One interval of the multiple-shooting reference (docs/collocation.md): the state x = (q, q̇)
// carried over a time h under a constant motor torque τ by `substeps` classical Runge–Kutta
// steps of the forward dynamics. The defect of interval i is step(x_i, τ_i, h) − x_i+1.
#include <Eigen/Core>

#include "solvers/robot/robot_model.hpp"

namespace robotour {

// (q, q̇) stacked: 2·dof values.
using ArmState = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 2 * kMaxDof, 1>;

ArmState shooting_step(const RobotModel& model, const ArmState& x, const JointVec& tau, double h, int substeps);

}  // namespace robotour
