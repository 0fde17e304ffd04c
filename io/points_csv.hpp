#pragma once
// Task point sets as CSV: a header "x,y,z" or "x,y,z,nx,ny,nz" (whitespace around names allowed),
// then one point per row in metres; with the second header each row also carries the surface
// normal at the point (pointing out of the surface, any length: it is normalised on read; the tool
// of a six-axis arm approaches along −n). Blank lines and '#' comments (whole-line or trailing)
// are ignored.
#include <string>
#include <vector>

#include "solvers/robot/robot_model.hpp"

namespace robotour {

struct TaskPointsCsv {
  std::vector<Vec3> points;
  std::vector<Vec3> normals;  // unit, one per point; empty when the file has no nx,ny,nz columns
};

// Throws InputError(path, "line L", ...) for a missing file, a bad header, a row without exactly
// the header's number of columns, a value that is not a finite number, or a zero normal.
TaskPointsCsv read_task_points_csv(const std::string& path);
// The points alone (the normals, if any, are checked and dropped).
std::vector<Vec3> read_points_csv(const std::string& path);

// Why `n` (written `text`, e.g. "0, 0, 0") is no surface normal: zero (empty when it is one).
// The points CSV and the library's plan_tour check their normals by it.
std::string surface_normal_problem(const Vec3& n, const std::string& text);
// A surface normal as read here: its direction made unit (`n` finite and nonzero).
Vec3 unit_surface_normal(const Vec3& n);

}  // namespace robotour
