#pragma once
// The free-path minimum-time reference of one transfer (docs/collocation.md): multiple shooting
// through Ipopt (collocation_nlp.hpp), warm-started from a verified Hermite trajectory, checked by
// forward integration (forward_check.hpp). A reference and a refinement tool: seconds per pair,
// not the inner loop.
#include "solvers/path/hermite_path.hpp"
#include "solvers/robot/robot_model.hpp"
#include "solvers/transfer/collocation/collocation_types.hpp"
#include "solvers/transfer/path_geometry.hpp"
#include "solvers/transfer/verification.hpp"

namespace robotour {

// The verified Hermite trajectory at the knots of `intervals` equal time intervals: q and q̇ at
// the knots, and per interval the mean motor torque (trapezoid rule on inverse dynamics over
// kWarmStartSamples sub-samples), clipped to the bounds. Throws std::invalid_argument for an
// infeasible profile.
ArmTrajectory warm_start_from_profile(const RobotModel& model, const HermitePath& path, const VerifiedProfile& profile,
                                      int intervals);

// Solves from `warm` (which runs from qa to qb at rest) and checks the answer. Throws
// std::invalid_argument for settings out of range or a warm start of another size.
CollocationResult solve_collocation(const RobotModel& model, const PathGeometry& geometry, const ArmTrajectory& warm,
                                    const CollocationSettings& settings);

}  // namespace robotour
