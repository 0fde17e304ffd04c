#pragma once
// Random joint angles and the two three-joint presets, for the rigid-body dynamics tests
// (test_dynamics, test_puma560, test_fused_path_dynamics).
#include <random>
#include <vector>

#include "solvers/robot/presets.hpp"

namespace robotour::test_support {

inline Vec3 uniform3(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  return Vec3(u(rng), u(rng), u(rng));
}

// elbow3 and a PUMA 560 with its wrist locked off zero.
inline std::vector<RobotModel> both_presets() { return {make_elbow3(), make_puma560(Vec3(0.3, -0.7, 1.1))}; }

inline JointVec uniform_joints(std::mt19937& rng, int dof, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  JointVec q(dof);
  for (double& v : q) v = u(rng);
  return q;
}

}  // namespace robotour::test_support
