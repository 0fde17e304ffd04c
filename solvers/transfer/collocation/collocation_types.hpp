#pragma once
// Plain data of the free-path minimum-time reference (docs/collocation.md): its settings, the
// trajectory it returns (states at the knots, one constant torque per interval, the free final
// time) and the figures of its forward check.
#include <string>
#include <vector>

#include "solvers/robot/robot_model.hpp"

namespace robotour {

struct CollocationSettings {
  // Knot intervals K: the torque is constant on each of the K equal time intervals of [0, T].
  // 40 puts knots at T/4 and T/2, where the switches of the one-joint closed forms lie.
  int intervals = 40;
  // Runge–Kutta steps per interval in the shooting defects, even (half of them reach the
  // interval's midpoint, where the velocity bound is imposed too): the defect's own error
  // (O((h/S)⁴)) must stay below the end-state tolerance of the forward check.
  int substeps = 4;
  double tolerance = 1e-9;  // Ipopt's tol and constr_viol_tol
  int max_iterations = 3000;
  // Samples per interval of the forward check (besides the knots).
  int check_samples = 16;
};

// A time-optimal candidate: q, q̇ at the K + 1 knots t_i = i·time/K and the motor torque on each
// of the K intervals.
struct ArmTrajectory {
  double time = 0.0;
  std::vector<JointVec> q, qd;  // K + 1
  std::vector<JointVec> tau;    // K
  int intervals() const { return static_cast<int>(tau.size()); }
};

// The torque profile integrated forward from qa at rest by an adaptive Dormand–Prince 5(4)
// integrator (error-controlled), and the bounds checked along it between the knots.
struct ForwardCheck {
  double end_position_error = 0.0;  // max_j |q_j(T) − qb_j|, rad
  double end_velocity_error = 0.0;  // max_j |q̇_j(T)|, rad/s
  double max_torque_ratio = 0.0;    // max |τ_j| / τ_b,j (the controls themselves)
  double max_velocity_ratio = 0.0;  // max |q̇_j| / q̇_b,j over every sample
  double joint_limit_violation = 0.0;  // max excess beyond a joint limit, rad (0: inside)
  double plane_violation = 0.0;        // max PathGeometry plane value, m (≤ 0: clear)
  int samples = 0;
  bool passed = false;  // every figure within the tolerances of forward_check.hpp
};

struct CollocationResult {
  bool converged = false;  // Ipopt reported success (or an acceptable point)
  std::string status;      // Ipopt's return status, in words
  double time = 0.0;       // the reference's minimum time T, seconds
  double warm_start_time = 0.0;  // the Hermite time it started from
  int iterations = 0;
  double solve_seconds = 0.0;  // wall time of the collocation (not of the warm start)
  ArmTrajectory trajectory;
  ForwardCheck check;
};

}  // namespace robotour
