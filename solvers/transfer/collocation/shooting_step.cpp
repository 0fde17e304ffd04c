#include "solvers/transfer/collocation/shooting_step.hpp"

#include "solvers/robot/forward_dynamics.hpp"

namespace robotour {

namespace {
ArmState rate(const RobotModel& model, const ArmState& x, const JointVec& tau) {
  const int n = model.dof();
  ArmState dx(2 * n);
  dx.head(n) = x.tail(n);
  dx.tail(n) = forward_dynamics(model, x.head(n), x.tail(n), tau);
  return dx;
}
}  // namespace

ArmState shooting_step(const RobotModel& model, const ArmState& x0, const JointVec& tau, double h, int substeps) {
  const double dt = h / substeps;
  ArmState x = x0;
  for (int i = 0; i < substeps; ++i) {
    const ArmState k1 = rate(model, x, tau);
    const ArmState k2 = rate(model, x + 0.5 * dt * k1, tau);
    const ArmState k3 = rate(model, x + 0.5 * dt * k2, tau);
    const ArmState k4 = rate(model, x + dt * k3, tau);
    x += (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

}  // namespace robotour
