#include "solvers/robot/forward_dynamics.hpp"

#include <Eigen/Cholesky>

#include "solvers/robot/dynamics.hpp"

namespace robotour {

JointVec forward_dynamics(const RobotModel& model, const JointVec& q, const JointVec& qd, const JointVec& tau) {
  const int n = model.dof();
  // rnea with q̈ = 0 is the bias C(q, q̇) q̇ + g(q); M is symmetric positive definite for a valid model.
  const JointVec bias = rnea<double>(model, q, qd, JointVec::Zero(n)) + friction_torques<double>(model, qd);
  const JointMat m = mass_matrix(model, q);
  return m.ldlt().solve(tau - bias);
}

}  // namespace robotour
