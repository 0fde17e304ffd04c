#pragma once
// The minimum-time transfer between two configurations at rest (docs/transfer.md): the straight
// joint line first, then the path optimiser (settings.optimizer) over the Hermite end slopes from
// each deterministic start (start_slopes.hpp), on a grid half as fine as the verification's and
// to a looser tolerance; a start that comes close to the best verified time so far is polished
// on the verification's grid to the full tolerance. Every optimised candidate is verified
// (verification.hpp) and the best verified one is reported, never a NaN.
//
// Properties that hold by construction and are tested:
//   - more effort is never worse: start i does not depend on `starts`, and every start's
//     verified result competes for the best;
//   - for a model without friction T(a→b) = T(b→a) exactly: the solver works in the canonical
//     direction and mirrors the result.
//
// In a robot cell, a pair that no single path clears gets a detour: the fastest of the paths
// qa → via → qb, stopping at `via`, over sampled collision-free candidates (detour_search.hpp),
// each leg solved and certified as above. Without a cell nothing changes.
#include <memory>
#include <vector>

#include "solvers/path/hermite_path.hpp"
#include "solvers/robot/robot_model.hpp"
#include "solvers/transfer/path_geometry.hpp"
#include "solvers/transfer/path_optimizer.hpp"
#include "solvers/transfer/slope_evaluator.hpp"
#include "solvers/transfer/start_slopes.hpp"
#include "solvers/transfer/transfer_types.hpp"
#include "solvers/transfer/verification.hpp"

namespace robotour {

class TransferSolver {
 public:
  // Throws std::invalid_argument for settings out of range. `collision` (null: planes only) adds
  // the robot cell's whole-arm check to every geometric check (path_geometry.hpp).
  TransferSolver(const RobotModel& model, std::vector<PlaneObstacle> obstacles, TransferSettings settings,
                 std::shared_ptr<const CollisionModel> collision = nullptr);
  // The same search with another path-shape optimiser than settings.optimizer's: the Ipopt
  // reference (ipopt_optimizer.hpp) that the tests and benchmarks compare the default with.
  TransferSolver(const RobotModel& model, std::vector<PlaneObstacle> obstacles, TransferSettings settings,
                 std::unique_ptr<PathShapeOptimizer> optimizer, std::shared_ptr<const CollisionModel> collision = nullptr);
  TransferSolver(const TransferSolver&) = delete;
  TransferSolver& operator=(const TransferSolver&) = delete;

  // The full transfer qa → qb (status, straight-line time, optimised slopes, verification).
  TransferResult solve(const JointVec& qa, const JointVec& qb);
  // One fixed path, verified exactly like a candidate of solve(); status straight when feasible.
  TransferResult evaluate_path(const JointVec& qa, const JointVec& qb, const Slopes& slopes);
  // The verified profile of a path (what the trajectory sampler samples).
  VerifiedProfile verify(const JointVec& qa, const JointVec& qb, const Slopes& slopes);

  // The start slopes solve() would use if no start improved on the straight line (the
  // perturbations of "the best path so far" are then taken around the straight line); the fold
  // start only where solve() makes it.
  std::vector<Slopes> start_slopes(const JointVec& qa, const JointVec& qb);

  const TransferSettings& settings() const { return settings_; }
  // Seconds spent in the robot cell's collision queries so far (0 without a cell).
  double collision_seconds() const { return geometry_.collision_seconds(); }
  long collision_queries() const { return geometry_.collision_queries(); }  // FCL distance queries
  CheckCounts collision_checks() const { return geometry_.collision_checks(); }  // the certified checks

 private:
  TransferResult solve_canonical(const JointVec& qa, const JointVec& qb);
  // One path qa → qb (no detour).
  TransferResult solve_path(const JointVec& qa, const JointVec& qb);
  // Replaces the infeasible `out` by the fastest detour found, if any (robot cells only).
  void try_detour(const JointVec& qa, const JointVec& qb, TransferResult& out);
  bool degenerate(const JointVec& qa, const JointVec& qb, TransferResult& out) const;
  bool endpoints_infeasible(const JointVec& qa, const JointVec& qb, TransferResult& out) const;
  void optimise(const JointVec& qa, const JointVec& qb, TransferResult& out);
  void fill(const JointVec& qa, const JointVec& qb, const Slopes& u, const VerifiedProfile& v, TransferResult& out) const;
  // Verifies an optimiser's candidate, keeps it when it beats `best`, returns its verified time
  // (+inf when it has none, or when it is not below `cutoff`, which the caller sets at or above
  // best.time: such a candidate could neither win nor change what the caller does next).
  double compete(const JointVec& qa, const JointVec& qb, const OptimizerRun& run, VerifiedProfile& best, Slopes& best_u,
                 double cutoff);

  RobotModel model_;
  PathGeometry geometry_;
  TransferSettings settings_;
  Verifier verifier_;
  SlopeEvaluator evaluator_;          // the objective on the verification's grid (the polish)
  SlopeEvaluator coarse_evaluator_;   // the objective on the optimiser grid (the starts)
  StartSlopes starts_;
  std::unique_ptr<PathShapeOptimizer> optimizer_;
  int verifications_ = 0;
};

// The qb → qa result of a model without friction, from the qa → qb one: the same trajectory run
// backwards, slopes (−rb, −ra) (a detour's legs swapped), every time and measure unchanged.
TransferResult mirror_result(const TransferResult& r);

}  // namespace robotour
