#pragma once
// The arms the acceleration-bound tests run on, named for their messages: the three-joint presets,
// the six-joint PUMA 560 and the shipped UR5.
#include <string>
#include <vector>

#include "solvers/robot/presets.hpp"
#include "tests/support/shipped_arms.hpp"

namespace robotour::test_support {

struct Arm {
  std::string name;
  RobotModel model;
};

inline std::vector<Arm> arms() {
  return {{"elbow3", make_elbow3()}, {"puma560", make_puma560()}, {"puma560_6dof", make_puma560_6dof()},
          {"ur5", shipped::load_ur5()}};
}

}  // namespace robotour::test_support
