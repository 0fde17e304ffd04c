#pragma once
// The verified trajectory of a solved transfer, sampled in time for output (trajectory.csv,
// results.h5, plots): positions, velocities, accelerations, motor torques and the tool tip.
#include <vector>

#include "solvers/robot/robot_model.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

struct TrajectorySample {
  double t;  // seconds from the start of the transfer
  Vec3 q, qd, qdd, tau, tip;
};

// Rebuilds the trajectory of `r` (its Hermite path, the TOPP-RA profile on settings.grid with
// constant s̈ per interval, stretched so that it lasts exactly r.time) and samples it at t = 0,
// 1/rate_hz, 2/rate_hz, ... and exactly t = r.time at the end. It starts at rest exactly on qa and
// ends at rest exactly on qb; tau = inverse_dynamics (friction included). A degenerate transfer
// gives one sample at rest on qa. Throws std::invalid_argument for an infeasible result or a
// non-positive rate, and std::logic_error if r does not belong to (model, qa, qb, settings).
std::vector<TrajectorySample> sample_transfer(const RobotModel& model, const Vec3& qa, const Vec3& qb,
                                              const TransferResult& r, const TransferSettings& settings,
                                              double rate_hz);

}  // namespace robotour
