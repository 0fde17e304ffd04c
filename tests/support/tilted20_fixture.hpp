#pragma once
// The tilted-plane task with a clearance margin (jobs/tilted20.yaml) as solver inputs, for
// tests and benchmarks: 20 points on a work plane tilted 15° about y through (1, 0, 0.6) with a
// 2 cm clearance, written to 6 decimals (jobs/points/tilted20.csv). The inputs come from the job
// file through the engine's own job plan (task.plane_tolerance projection, robot, IK), so a
// benchmark sees exactly the pairs `robotour run jobs/tilted20.yaml` solves: 20 front_up
// configurations, 380 ordered pairs. Needs robotour_engine (ROBOTOUR_SOURCE_DIR).
#include <cmath>
#include <string>
#include <vector>

#include "api/pipeline.hpp"
#include "engine/pipeline/configurations.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour::test_support {

inline std::string tilted20_job_file() { return std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/tilted20.yaml"; }

// The plane as stated independently of the job file (the tests check the job agrees).
inline PlaneObstacle tilted20_work_plane() {
  constexpr double kTiltDeg = 15.0;
  const double t = kTiltDeg * M_PI / 180.0;
  PlaneObstacle plane;
  plane.point = Vec3(1.0, 0.0, 0.6);
  plane.normal = Vec3(std::cos(t), 0.0, std::sin(t));
  plane.clearance = 0.02;
  return plane;
}

struct Tilted20Task {
  RobotModel model;                      // elbow3 as the job builds it
  std::vector<PlaneObstacle> obstacles;  // the tilted plane with its clearance
  TransferSettings settings;             // the job's transfer settings
  std::vector<Vec3> points;              // projected onto the plane (task.plane_tolerance)
  std::vector<Vec3> configurations;      // front_up, one per point, in point order
};

inline Tilted20Task tilted20_task() {
  const JobPlan plan = load_job_plan(tilted20_job_file(), RunOverrides{});
  Tilted20Task task{plan.model, plan.cell.planes, plan.transfer, plan.points, {}};
  for (const Configuration& c : compute_configurations(plan)) task.configurations.push_back(c.q);
  return task;
}

}  // namespace robotour::test_support
