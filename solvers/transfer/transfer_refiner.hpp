#pragma once
// A sharper final grid and a richer path for a solved transfer (docs/collocation.md, "The sharp
// grid"; docs/path_optimisers.md, "The richer path family").
//
// The sharp grid: the chosen path re-timed on a finer uniform grid (TOPP-RA with the exact
// polish) and verified exactly as every candidate is (the fine check grid check_factor × finer
// still, with the interior peaks between its nodes). The coarse grid's two-ended torque check is
// conservative by O(Δs) (the torque is checked at both ends of an interval with one s̈), so the
// finer grid gives a shorter verified time for the same path; the search itself stays on the
// coarse grid.
//
// The richer path (interior_knots k > 0): the cubic B-spline with k interior knots
// (hermite_path.hpp), started from the solve's cubic itself (knot insertion: the same path, zero
// offsets), optimised by SLSQP over its (2 + k)·dof parameters on the fine grid with the sampled
// geometry rows (forward differences of T*: the exact gradient pass is the cubic's), its best
// point certified on the fine check grid and verified on the fine grid like any candidate. It
// replaces the sharp-grid result only when it verifies strictly faster. `restarts` > 0 runs SLSQP
// again from its own result, up to that many times while its objective still falls (a fresh
// quasi-Newton model gets past where the first one stalled); each run's point is verified and the
// fastest verified one kept, so a restart never makes the result slower. `continuation` runs the
// nested uniform families up to k (k = 7: 1, 3, 7 knots; the chain halves k + 1 while it is
// even), each started from the previous one's last point re-expressed exactly with the finer knots
// (HermitePath::with_knots), each with its restarts, the fastest verified point of any of them
// kept: from the cubic SLSQP stops far above what seven knots can do, and the coarser families
// lead it there (bench/RESULTS.md, "Free-path reference and sharp grid"). The result may then be
// a coarser family's path (its interior knots say which). `tolerance` > 0 replaces
// transfer.tolerance for the richer path's SLSQP. `family_grids` (with `continuation`) runs each
// coarser family once, at transfer.tolerance, on the refine grid's intervals per knot span kept
// for its fewer spans (k = 1 and 3 under k = 7 on 200: 50 and 100 intervals, so its knots are
// nodes there too); only the last family takes the
// refine grid, `restarts` and `tolerance`. Every run's point is still verified on the refine grid.
// On the bench sets that takes 0.66–0.73× the CPU per transfer, the gap targets still met
// (bench/RESULTS.md, "Free-path reference and sharp grid"). Not in a robot cell: the
// cell's continuous collision check certifies cubics only, so there the richer path is not tried.
//
// Properties, tested: the refined time is never above the time of the result it refines (when
// neither the fine grid nor the richer path verifies faster, the result is kept as it is, with its
// own grid); without friction T(a→b) = T(b→a) for refined times too, to the bit (the verifier and
// the richer optimisation both work in the canonical direction); the refined trajectory passes the
// same verification (sample_transfer with the refined grid and the refined path's parameters);
// with `continuation`, the refined time is never above that of its first family run alone.
#include <memory>
#include <vector>

#include "solvers/robot/robot_model.hpp"
#include "solvers/transfer/nlopt_optimizer.hpp"
#include "solvers/transfer/path_geometry.hpp"
#include "solvers/transfer/slope_evaluator.hpp"
#include "solvers/transfer/transfer_types.hpp"
#include "solvers/transfer/verification.hpp"

namespace robotour {

// A refined transfer: the result with the refined time, stretch and bound ratios (status and
// counts unchanged; with the richer path, its parameters in `slopes`, (2 + k)·dof values, and its
// measures), and the grid its time law lives on.
struct RefinedTransfer {
  TransferResult result;
  int grid = 0;          // the TOPP-RA grid of result's time law (settings.grid when not refined)
  bool refined = false;  // the fine grid (or the richer path) verified faster and was kept
  int interior_knots = 0;  // the richer path was kept: its interior knots (0: the cubic)
};

class TransferRefiner {
 public:
  // `refine_grid` > settings.grid, and a multiple of interior_knots + 1 (the knots are nodes of
  // the fine grid, and so are those of the continuation's coarser families); 0 ≤ interior_knots ≤
  // HermitePath::max_interior_knots(dof). Throws std::invalid_argument
  // otherwise. `collision` is the solver's (TransferSolver's argument of the same name): the
  // refiner only re-times a path whose geometry the solve certified against every plane and, in a
  // robot cell, every collision pair, and its geometry object carries the same obstacles so that
  // nothing it holds describes fewer. With a cell, interior_knots is not used (see above).
  // `restarts` ≥ 0: the richer path's SLSQP restarts (see above); throws std::invalid_argument
  // when negative, as for a negative `tolerance`.
  TransferRefiner(const RobotModel& model, std::vector<PlaneObstacle> obstacles, const TransferSettings& settings,
                  int refine_grid, std::shared_ptr<const CollisionModel> collision = nullptr, int interior_knots = 0,
                  int restarts = 0, bool continuation = false, double tolerance = 0.0, bool family_grids = false);
  TransferRefiner(const TransferRefiner&) = delete;
  TransferRefiner& operator=(const TransferRefiner&) = delete;

  // `r` is a result of TransferSolver(model, obstacles, settings) for qa → qb.
  RefinedTransfer refine(const JointVec& qa, const JointVec& qb, const TransferResult& r);

  int grid() const { return refine_grid_; }
  // The richer family's interior knots this refiner tries (0: the sharp grid alone).
  int interior_knots() const { return rich_ ? interior_knots_ : 0; }

 private:
  // The richer path qa → qb from the cubic `slopes`, verified on the fine grid; feasible only
  // when strictly faster than `incumbent`. `u` receives its parameters.
  VerifiedProfile rich_path(const JointVec& qa, const JointVec& qb, const Slopes& slopes, double incumbent, Slopes& u);

  RobotModel model_;
  PathGeometry geometry_;
  TransferSettings settings_;
  int refine_grid_;
  int interior_knots_;
  int restarts_;
  std::vector<int> families_;  // the richer path's interior knots, in the order they run
  double tolerance_;           // the richer path's SLSQP tolerance (its last family's, with family_grids_)
  bool family_grids_;          // the coarser families once, on their own grids (see above)
  bool rich_;  // interior_knots_ > 0 and no cell
  Verifier verifier_;
  SlopeEvaluator evaluator_;  // T* of the richer family on the fine grid
  std::vector<std::unique_ptr<SlopeEvaluator>> family_evaluators_;  // the coarser families' grids, with family_grids_
  NloptPathOptimizer optimizer_;
};

// The settings whose sample_transfer rebuilds `t`'s time law: `settings` with t's grid.
TransferSettings settings_of(const RefinedTransfer& t, const TransferSettings& settings);

}  // namespace robotour
