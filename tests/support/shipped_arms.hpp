#pragma once
// The six-axis arms shipped in jobs/robots/ as URDF files, loaded with all six joints moving.
#include <string>

#include "io/urdf_loader.hpp"

namespace robotour::shipped {

inline RobotModel load_shipped_arm(const std::string& file, std::vector<std::string> joints) {
  UrdfChainSpec spec;
  spec.file = std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/robots/" + file;
  spec.joints = std::move(joints);
  return load_urdf_model(spec);
}

// ABB IRB 120: spherical wrist (closed-form pose IK).
inline RobotModel load_irb120() {
  return load_shipped_arm("abb_irb120.urdf", {"joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6"});
}

// Universal Robots UR5: offset wrist (numerical pose IK).
inline RobotModel load_ur5() {
  return load_shipped_arm("ur5.urdf", {"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"});
}

}  // namespace robotour::shipped
