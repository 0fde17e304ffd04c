#include "solvers/transfer/collocation/forward_check.hpp"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <vector>

#include "solvers/robot/forward_dynamics.hpp"

namespace robotour {

namespace {
// Dormand–Prince error control: far below the end-state tolerances, so that the integration error
// does not hide in (or inflate) the figures it checks.
constexpr double kAbsoluteTolerance = 1e-12;
constexpr double kRelativeTolerance = 1e-11;

using OdeState = std::vector<double>;
}  // namespace

ForwardCheck check_forward(const RobotModel& model, const PathGeometry& geometry, const JointVec& qa,
                           const JointVec& qb, const ArmTrajectory& trajectory, int check_samples) {
  namespace odeint = boost::numeric::odeint;
  const int n = model.dof();
  const int intervals = trajectory.intervals();
  const double h = trajectory.time / intervals;
  ForwardCheck out;
  OdeState x(2 * static_cast<std::size_t>(n), 0.0);
  for (int j = 0; j < n; ++j) x[j] = qa[j];
  JointVec q(n), qd(n);
  auto observe = [&](const OdeState& s, double t) {
    for (int j = 0; j < n; ++j) {
      q[j] = s[j];
      qd[j] = s[n + j];
      out.max_velocity_ratio = std::max(out.max_velocity_ratio, std::abs(qd[j]) / model.velocity_limits[j]);
      out.joint_limit_violation = std::max({out.joint_limit_violation, model.lower[j] - q[j], q[j] - model.upper[j]});
    }
    const double s_path = std::clamp(t / trajectory.time, 0.0, 1.0);
    for (const PlaneObstacle& o : geometry.obstacles())
      out.plane_violation = std::max(out.plane_violation, geometry.plane_value(o, q, s_path));
    ++out.samples;
  };
  std::vector<double> times(static_cast<std::size_t>(check_samples) + 2);
  for (int k = 0; k < intervals; ++k) {
    const JointVec& tau = trajectory.tau[k];
    for (int j = 0; j < n; ++j)
      out.max_torque_ratio = std::max(out.max_torque_ratio, std::abs(tau[j]) / model.torque_limits[j]);
    auto rate = [&](const OdeState& s, OdeState& ds, double) {
      JointVec qs(n), qds(n);
      for (int j = 0; j < n; ++j) {
        qs[j] = s[j];
        qds[j] = s[n + j];
      }
      const JointVec acc = forward_dynamics(model, qs, qds, tau);
      for (int j = 0; j < n; ++j) {
        ds[j] = qds[j];
        ds[n + j] = acc[j];
      }
    };
    const double t0 = k * h;
    for (std::size_t i = 0; i < times.size(); ++i)
      times[i] = t0 + h * static_cast<double>(i) / static_cast<double>(times.size() - 1);
    times.back() = (k + 1) * h;
    // A fresh dense-output stepper per interval: the torque is constant inside, so the step
    // control never straddles its jump.
    auto stepper = odeint::make_dense_output(kAbsoluteTolerance, kRelativeTolerance, odeint::runge_kutta_dopri5<OdeState>());
    auto observer = [&](const OdeState& s, double t) {
      if (k == 0 || t > t0) observe(s, t);  // each knot once
    };
    odeint::integrate_times(stepper, rate, x, times.begin(), times.end(), h / 8.0, observer);
  }
  for (int j = 0; j < n; ++j) {
    out.end_position_error = std::max(out.end_position_error, std::abs(x[j] - qb[j]));
    out.end_velocity_error = std::max(out.end_velocity_error, std::abs(x[n + j]));
  }
  out.joint_limit_violation = std::max(0.0, out.joint_limit_violation);
  if (geometry.obstacles().empty()) out.plane_violation = 0.0;
  out.passed = out.end_position_error <= kCheckEndPosition && out.end_velocity_error <= kCheckEndVelocity &&
               out.max_torque_ratio <= 1.0 + kCheckBoundRatio && out.max_velocity_ratio <= 1.0 + kCheckBoundRatio &&
               out.joint_limit_violation <= kCheckGeometry && out.plane_violation <= kCheckGeometry;
  return out;
}

}  // namespace robotour
