// The acceleration map (solvers/robot/acceleration_bound.hpp): its bound over a box of angles is
// never passed by the accelerations of random admissible states in that box.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "solvers/robot/acceleration_bound.hpp"
#include "solvers/robot/forward_dynamics.hpp"
#include "tests/support/bound_arms.hpp"

namespace robotour {
namespace {

using test_support::Arm;
using test_support::arms;

// Random boxes of angles (any centre, half-widths up to 1 rad) and random admissible states in
// them: the accelerations stay within the map's bound over the box.
TEST(AccelerationMap, NoAdmissibleStateInABoxPassesItsBound) {
  constexpr int kBoxes = 300, kStatesPerBox = 20;
  for (const Arm& arm : arms()) {
    const RobotModel& m = arm.model;
    const AccelerationMap map(m);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> unit(-1.0, 1.0), share(0.0, 1.0);
    double slack = 0.0;  // the largest sampled / bound over the finite bounds
    for (int b = 0; b < kBoxes; ++b) {
      JointVec lo(m.dof()), hi(m.dof());
      for (int j = 0; j < m.dof(); ++j) {
        const double c = 4.0 * unit(rng), half = share(rng);
        lo[j] = c - half;
        hi[j] = c + half;
      }
      const AccelerationRange range = map.over(lo, hi);
      const JointVec bound = range.upper.cwiseMax(-range.lower);
      for (int k = 0; k < kStatesPerBox; ++k) {
        JointVec q(m.dof()), qd(m.dof()), tau(m.dof());
        for (int j = 0; j < m.dof(); ++j) {
          q[j] = lo[j] + (hi[j] - lo[j]) * share(rng);
          qd[j] = m.velocity_limits[j] * unit(rng);
          tau[j] = m.torque_limits[j] * (unit(rng) < 0 ? -1.0 : 1.0);
        }
        const JointVec qdd = forward_dynamics(m, q, qd, tau);
        for (int j = 0; j < m.dof(); ++j) {
          EXPECT_LE(qdd[j], range.upper[j]) << arm.name << " joint " << j;
          EXPECT_GE(qdd[j], range.lower[j]) << arm.name << " joint " << j;
          if (std::isfinite(bound[j])) slack = std::max(slack, std::abs(qdd[j]) / bound[j]);
        }
      }
    }
    std::printf("%s: %d unresolved cells, largest sampled / bound %.3f\n", arm.name.c_str(), map.unresolved_cells(),
                slack);
  }
}

}  // namespace
}  // namespace robotour
