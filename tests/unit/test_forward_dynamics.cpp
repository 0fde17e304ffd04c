// Forward dynamics (solvers/robot/forward_dynamics.hpp), which the collocation reference's forward
// check integrates: it inverts inverse dynamics, friction included.
#include <gtest/gtest.h>

#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/forward_dynamics.hpp"
#include "solvers/robot/presets.hpp"

namespace robotour {
namespace {

TEST(ForwardDynamics, InvertsInverseDynamics) {
  RobotModel m = make_elbow3();
  m.viscous = joint_values({0.5, 0.3, 0.2});
  const JointVec q = joint_values({0.2, -0.3, 1.1}), qd = joint_values({0.7, -0.4, 1.3}), qdd = joint_values({2.0, -1.0, 0.5});
  const JointVec tau = inverse_dynamics<double>(m, q, qd, qdd);
  EXPECT_LT((forward_dynamics(m, q, qd, tau) - qdd).cwiseAbs().maxCoeff(), 1e-10);
}

}  // namespace
}  // namespace robotour
