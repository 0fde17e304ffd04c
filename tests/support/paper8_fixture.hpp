#pragma once
// The docs/problem.md drilling task as solver inputs, shared by tests/unit/test_transfer_solver.cpp and
// bench/bench_transfer.cpp: the 8 points' front_up configurations of elbow3 and the work plane.
#include <stdexcept>
#include <vector>

#include "solvers/robot/ik.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour::test_support {

// The elbow3 front_up configuration reaching p (throws when p has none).
inline Vec3 elbow3_front_up(const Vec3& p) {
  static const RobotModel elbow3 = make_elbow3();
  for (const IkSolution& s : solve_ik(elbow3, p))
    if (s.branch == "front_up") return s.q;
  throw std::logic_error("no front_up configuration for this point");
}

inline std::vector<Vec3> paper8_configurations() {
  const double pts[8][3] = {{1.0, -0.55, 0.20}, {1.0, -0.05, 0.15}, {1.0, 0.50, 0.25}, {1.0, -0.60, 0.75},
                            {1.0, 0.55, 0.70},  {1.0, 0.05, 0.65},  {1.0, -0.30, 1.10}, {1.0, 0.35, 1.05}};
  std::vector<Vec3> q;
  for (const auto& p : pts) q.push_back(elbow3_front_up(Vec3(p[0], p[1], p[2])));
  return q;
}

inline PlaneObstacle paper8_work_plane() {
  PlaneObstacle plane;
  plane.point = Vec3(1.0, 0.0, 0.0);
  plane.normal = Vec3::UnitX();
  return plane;
}

}  // namespace robotour::test_support
