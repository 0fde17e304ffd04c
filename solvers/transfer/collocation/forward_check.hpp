#pragma once
// The honest check of a collocation answer (docs/collocation.md, "The forward check"): its torque
// profile is integrated forward from qa at rest by Boost.Odeint's Dormand–Prince 5(4) with error
// control (one fresh integration per interval, since the torque jumps at the knots), and the
// integrated trajectory — not the knot states the optimiser reported — is checked: where it ends
// (against qb at rest) and, at `check_samples` points per interval besides the knots, the velocity
// bounds, joint limits and obstacle planes. The torque bounds are the controls' own.
#include "solvers/robot/robot_model.hpp"
#include "solvers/transfer/collocation/collocation_types.hpp"
#include "solvers/transfer/path_geometry.hpp"

namespace robotour {

// Tolerances of ForwardCheck::passed. The shooting defects use 4 Runge–Kutta steps per interval,
// whose error over a transfer is ~1e-6 rad on the bench pairs; an open-loop torque profile also
// amplifies its rounding. Above these the reference is not an honest trajectory of the arm.
inline constexpr double kCheckEndPosition = 1e-4;  // rad
inline constexpr double kCheckEndVelocity = 1e-3;  // rad/s
inline constexpr double kCheckBoundRatio = 1e-3;   // relative, on |q̇|/q̇_b between the knots
inline constexpr double kCheckGeometry = 1e-4;     // rad beyond a joint limit, m into a plane

ForwardCheck check_forward(const RobotModel& model, const PathGeometry& geometry, const JointVec& qa,
                           const JointVec& qb, const ArmTrajectory& trajectory, int check_samples);

}  // namespace robotour
