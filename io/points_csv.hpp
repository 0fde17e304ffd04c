#pragma once
// Task point sets as CSV: a header "x,y,z" (whitespace around names allowed), then one point per
// row in metres. Blank lines and '#' comments (whole-line or trailing) are ignored.
#include <string>
#include <vector>

#include "solvers/robot/robot_model.hpp"

namespace robotour {

// Throws InputError(path, "line L", ...) for a missing file, a bad header, a row without exactly
// three columns, or a value that is not a finite number.
std::vector<Vec3> read_points_csv(const std::string& path);

}  // namespace robotour
