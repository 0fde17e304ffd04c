#pragma once
// The tool's orientation at a task point (six-axis arms, docs/six_axis.md "The tool axis at a point"): the
// approach axis (the flange z axis) points into the surface, along −n for the surface normal n,
// and the rotation about it is sampled (task.tool_rotation). Each sampled rotation is one flange
// orientation the pose IK is asked for.
#include <string>

#include "solvers/robot/robot_model.hpp"

namespace robotour {

// The world orientation of the flange frame (columns: its x, y, z axes in the world) whose z axis
// is −surface_normal, turned by angle_deg about that axis. At 0° the flange x axis is the world
// x axis projected onto the surface (the world y axis when the approach axis is within 30° of x),
// so the rotation angles mean the same on every point of a plane. surface_normal must be unit.
Mat3 tool_flange_rotation(const Vec3& surface_normal, double angle_deg);

// The configuration-name suffix of a rotation: "@30", "@-15", "@22.5" (shortest exact text).
std::string rotation_tag(double angle_deg);

}  // namespace robotour
