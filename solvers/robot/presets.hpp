#pragma once
// Built-in reference robots of docs/robots.md. jobs/robots/ ships the same robots as URDF files.
#include <string>
#include <vector>

#include "solvers/robot/robot_model.hpp"

namespace robotour {

// Throws ModelError for an unknown name (the message lists the known ones).
RobotModel make_preset(const std::string& name);
std::vector<std::string> preset_names();

RobotModel make_elbow3();

// The PUMA 560 positioning arm (Corke's standard-DH parameter set). The wrist joints 4–6 are locked
// at `locked_wrist` = (q4, q5, q6) and their links ride rigidly on link 3; the tip is the wrist
// centre (the common origin of DH frames 4, 5 and 6), so the tip does not depend on the wrist.
RobotModel make_puma560(const Vec3& locked_wrist = Vec3::Zero());

// The whole six-joint PUMA 560 (the same parameter set, wrist links moving); the tip is the
// flange, the origin of DH frame 6 (the wrist centre, as d6 = 0).
RobotModel make_puma560_6dof();

}  // namespace robotour
