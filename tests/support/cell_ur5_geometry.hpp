#pragma once
// The example cell's geometry for checks that do not use the collision solver (tests/
// test_cell_example.cpp): the panel's analytic shape (a cylindrical shell, as
// scripts/generate_cell_panel.py makes it and jobs/cell_ur5/cell_ur5.yaml places it), the clamp
// box's exact distance, and point samples on the link shapes about kSampleStep apart.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "solvers/collision/cell.hpp"

namespace robotour::cell_ur5 {

inline const std::string kJob = std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/cell_ur5/cell_ur5.yaml";
// The generator's defaults (scripts/generate_cell_panel.py) and the job's placement.
constexpr double kRadius = 1.2, kThickness = 0.003, kWidth = 0.6, kLength = 0.4;
inline const Vec3 kPanelAt(0.45, 0.0, -0.1);
constexpr double kSampleStep = 0.01;  // m between surface samples of a link shape

// Distance from a world point to the panel solid (0 inside), from its cylindrical coordinates.
inline double panel_distance(const Vec3& world) {
  const Vec3 p = world - kPanelAt;
  const double dy = p.y(), dz = p.z() + kRadius;  // about the cylinder's axis (x, 0, -R)
  const double r = std::hypot(dy, dz), theta = std::atan2(dy, dz);
  const double dr = std::max({r - kRadius, kRadius - kThickness - r, 0.0});
  const double darc = std::max(std::abs(theta) - 0.5 * kWidth / kRadius, 0.0) * r;
  const double dx = std::max(std::abs(p.x()) - 0.5 * kLength, 0.0);
  return std::sqrt(dr * dr + darc * darc + dx * dx);
}

inline double box_distance(const Box& box, const Pose& pose, const Vec3& world) {
  const Vec3 p = pose.rotation.transpose() * (world - pose.translation);
  return (p.cwiseAbs() - 0.5 * box.size).cwiseMax(0.0).norm();
}

// Distance from a world point to a primitive solid placed at `pose` (0 inside), in closed form:
// the second method for the arm's own pairs. Meshes are not link shapes of the example cell.
inline double shape_distance(const Shape& shape, const Pose& pose, const Vec3& world) {
  const Vec3 p = pose.rotation.transpose() * (world - pose.translation);
  if (const auto* b = std::get_if<Box>(&shape)) return (p.cwiseAbs() - 0.5 * b->size).cwiseMax(0.0).norm();
  if (const auto* s = std::get_if<Sphere>(&shape)) return std::max(p.norm() - s->radius, 0.0);
  const auto& c = std::get<Cylinder>(shape);
  const double radial = std::max(std::hypot(p.x(), p.y()) - c.radius, 0.0);
  const double axial = std::max(std::abs(p.z()) - 0.5 * c.length, 0.0);
  return std::hypot(radial, axial);
}

// Points on the surface of a link shape, in its own frame, about kSampleStep apart.
inline std::vector<Vec3> surface_samples(const Shape& shape) {
  std::vector<Vec3> out;
  const auto steps = [](double extent) { return std::max(2, static_cast<int>(std::ceil(extent / kSampleStep)) + 1); };
  if (const auto* c = std::get_if<Cylinder>(&shape)) {
    const int around = steps(2 * std::numbers::pi * c->radius), along = steps(c->length), across = steps(c->radius);
    for (int i = 0; i < along; ++i)
      for (int k = 0; k < around; ++k) {
        const double a = 2 * std::numbers::pi * k / around, z = c->length * (double(i) / (along - 1) - 0.5);
        out.emplace_back(c->radius * std::cos(a), c->radius * std::sin(a), z);
      }
    for (double z : {-0.5 * c->length, 0.5 * c->length})  // the end caps
      for (int j = 0; j < across; ++j)
        for (int k = 0; k < around; ++k) {
          const double a = 2 * std::numbers::pi * k / around, r = c->radius * j / (across - 1);
          out.emplace_back(r * std::cos(a), r * std::sin(a), z);
        }
  } else if (const auto* s = std::get_if<Sphere>(&shape)) {
    const int n = steps(std::numbers::pi * s->radius);
    for (int i = 0; i <= n; ++i)
      for (int k = 0; k < 2 * n; ++k) {
        const double polar = std::numbers::pi * i / n, a = std::numbers::pi * k / n;
        out.push_back(s->radius * Vec3(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), std::cos(polar)));
      }
  } else if (const auto* b = std::get_if<Box>(&shape)) {
    const Vec3 h = 0.5 * b->size;
    const int nx = steps(b->size.x()), ny = steps(b->size.y()), nz = steps(b->size.z());
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j)
        for (int k = 0; k < nz; ++k) {
          const Vec3 p(-h.x() + b->size.x() * i / (nx - 1), -h.y() + b->size.y() * j / (ny - 1), -h.z() + b->size.z() * k / (nz - 1));
          if (i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1) out.push_back(p);
        }
  }
  return out;
}


}  // namespace robotour::cell_ur5
