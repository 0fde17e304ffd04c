#pragma once
// results.h5's /cell group (docs/formats.md, "/cell"): the robot and its cell as the viewer
// (scripts/report_html.py) draws them and `robotour export` resamples them. The kinematic chain
// with the mass properties, bounds and friction of every joint, the tip and the guarded points,
// the obstacle planes, the solid obstacles and the link shapes (box, cylinder, sphere or triangle
// mesh, each with its pose). The stored model's fingerprint lets a reader prove that the model it
// rebuilt is the one the run used, bit for bit.
#include <string>

#include "io/hdf5_util.hpp"
#include "solvers/collision/cell.hpp"

namespace robotour {

void write_cell_group(h5::Group& file, const RobotModel& model, const Cell& cell);

// The robot model of /cell (name, joints, tip, guarded points, gravity, bounds, friction).
// Throws InputError naming `path` and the dataset when /cell is missing or incomplete, or when the
// rebuilt model's fingerprint differs from the stored one.
RobotModel read_cell_model(const h5::Group& file, const std::string& path);

}  // namespace robotour
