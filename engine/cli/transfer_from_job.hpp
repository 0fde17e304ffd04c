#pragma once
// The job-file form of `robotour transfer`: JOB.yaml --from P[:BRANCH] --to P[:BRANCH] names two
// task points (1-based, as in the paper's schedules) and optionally their IK branches; this
// resolves them to the job's robot, obstacles, transfer settings and joint configurations.
#include <string>
#include <vector>

#include "solvers/collision/cell_model.hpp"
#include "solvers/robot/robot_model.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

struct JobTransfer {
  RobotModel model;
  CellModel cell;
  TransferSettings settings;
  int refine_grid = 0;  // transfer.refine_grid: the job refines its tours' transfers on this grid (0: off)
  int refine_knots = 0;  // transfer.refine_knots: and tries the richer path with this many interior knots
  JointVec qa, qb;
  std::string from, to;  // "P3:front_up", for messages and output
};

// Throws InputError for a bad job, point number or branch.
JobTransfer resolve_job_transfer(const std::string& job_file, const std::string& from, const std::string& to);

}  // namespace robotour
