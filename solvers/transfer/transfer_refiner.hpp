#pragma once
// A sharper final grid for a solved transfer (docs/collocation.md, "The sharp grid"): the chosen
// path re-timed on a finer uniform grid (TOPP-RA with the exact polish) and verified exactly as
// every candidate is (the fine check grid check_factor × finer still, with the interior peaks
// between its nodes). The coarse grid's two-ended torque check is conservative by O(Δs) (the
// torque is checked at both ends of an interval with one s̈), so the finer grid gives a shorter
// verified time for the same path; the search itself stays on the coarse grid.
//
// Properties, tested: the refined time is never above the time of the result it refines (when the
// fine grid does not verify faster, the result is kept as it is, with its own grid); without
// friction T(a→b) = T(b→a) for refined times too (the verifier solves the canonical direction);
// the refined trajectory passes the same verification (sample_transfer with the refined grid).
#include <memory>
#include <vector>

#include "solvers/robot/robot_model.hpp"
#include "solvers/transfer/path_geometry.hpp"
#include "solvers/transfer/transfer_types.hpp"
#include "solvers/transfer/verification.hpp"

namespace robotour {

// A refined transfer: the result with the refined time, stretch and bound ratios (the path, its
// measures, status and counts unchanged), and the grid its time law lives on.
struct RefinedTransfer {
  TransferResult result;
  int grid = 0;          // the TOPP-RA grid of result's time law (settings.grid when not refined)
  bool refined = false;  // the fine grid verified faster and its time law was kept
};

class TransferRefiner {
 public:
  // `refine_grid` > settings.grid. Throws std::invalid_argument otherwise. `collision` is the
  // solver's (TransferSolver's argument of the same name): the refiner only re-times a path whose
  // geometry the solve certified against every plane and, in a robot cell, every collision pair,
  // and its geometry object carries the same obstacles so that nothing it holds describes fewer.
  TransferRefiner(const RobotModel& model, std::vector<PlaneObstacle> obstacles, const TransferSettings& settings,
                  int refine_grid, std::shared_ptr<const CollisionModel> collision = nullptr);
  TransferRefiner(const TransferRefiner&) = delete;
  TransferRefiner& operator=(const TransferRefiner&) = delete;

  // `r` is a result of TransferSolver(model, obstacles, settings) for qa → qb.
  RefinedTransfer refine(const JointVec& qa, const JointVec& qb, const TransferResult& r);

  int grid() const { return refine_grid_; }

 private:
  RobotModel model_;
  PathGeometry geometry_;
  TransferSettings settings_;
  int refine_grid_;
  Verifier verifier_;
};

// The settings whose sample_transfer rebuilds `t`'s time law: `settings` with t's grid.
TransferSettings settings_of(const RefinedTransfer& t, const TransferSettings& settings);

}  // namespace robotour
