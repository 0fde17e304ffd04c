#pragma once
// The verified trajectory of a solved transfer, sampled in time for output (trajectory.csv,
// results.h5, plots): positions, velocities, accelerations, motor torques and the tool tip.
#include <vector>

#include "solvers/robot/robot_model.hpp"
#include "solvers/path/hermite_path.hpp"
#include "solvers/transfer/transfer_types.hpp"
#include "solvers/transfer/verification.hpp"

namespace robotour {

struct TrajectorySample {
  double t;  // seconds from the start of the transfer
  JointVec q, qd, qdd, tau;
  Vec3 tip;
};

// Samples the verified profile of `path` as it is (constant s̈ = a_k per coarse interval, time
// stretched by its α) at t = 0, 1/rate_hz, 2/rate_hz, ... and exactly t = profile.time at the
// end. It starts at rest exactly on the path's start and ends at rest exactly on its end; tau =
// inverse_dynamics (friction included). Throws std::invalid_argument for an infeasible profile or
// a non-positive rate.
std::vector<TrajectorySample> sample_profile(const RobotModel& model, const HermitePath& path,
                                             const VerifiedProfile& profile, double rate_hz);

// The trajectory of a solved transfer `r`: its path verified again (the computation of the solve,
// so the same profile, bit for bit), then sampled by sample_profile; a detour's two legs one
// after the other, the arm at rest at the stop between them. A degenerate transfer gives
// one sample at rest on qa. Throws std::invalid_argument for an infeasible result or a
// non-positive rate, and std::logic_error if r does not belong to (model, qa, qb, settings).
std::vector<TrajectorySample> sample_transfer(const RobotModel& model, const JointVec& qa, const JointVec& qb,
                                              const TransferResult& r, const TransferSettings& settings,
                                              double rate_hz);

}  // namespace robotour
