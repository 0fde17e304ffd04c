#pragma once
// Plain data shared by the transfer solver, the cache and the engine: what a pair problem is and
// what its solution records. No behaviour lives here.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "solvers/robot/robot_model.hpp"

namespace robotour {

// Bump when a change to the transfer solver can change any result: it is part of every cache key.
inline constexpr const char* kTransferSolverVersion = "transfer/9";

// Keeps the tool tip on the non-normal side of a plane: n·(tip(s) − p) ≤ −clearance·4s(1−s).
struct PlaneObstacle {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitX();  // unit
  double clearance = 0.0;       // metres, >= 0
};

// The outer optimiser over the 2·dof Hermite end slopes (docs/path_optimisers.md): NLopt's SQP
// with the exact gradient of T*, toppra_sensitivity.hpp, and the geometry as sampled constraints.
// With 4 starts (the fourth is the fold start, start_slopes.hpp) it meets the quality targets on
// the bench sets (bench/RESULTS.md, "Transfer solver: quality and CPU per pair"). It is the one
// value of `transfer.optimizer`, which stays a key (and a part of every cache key) so that job
// files naming it keep reading and their caches keep hitting. The other optimisers measured
// against it were slower and no better (bench/log/transfer_solver.md); the Ipopt reference that
// the tests and benchmarks compare it with is a library class (ipopt_optimizer.hpp), not a mode.
enum class PathOptimizer { slsqp };
// Every value, as the messages list them: the one list that names parse and the CLI offer.
inline constexpr PathOptimizer kPathOptimizers[] = {PathOptimizer::slsqp};
const char* to_string(PathOptimizer o);
// Throws std::invalid_argument for an unknown name.
PathOptimizer path_optimizer_from_string(const std::string& s);

struct TransferSettings {
  int grid = 50;               // N: TOPP-RA stages on s ∈ [0, 1]
  bool optimize_path = true;   // optimise the Hermite end slopes; false: straight joint line only
  int starts = 4;              // optimiser starts (the straight line is always the first)
  int check_factor = 10;       // verification grid = check_factor × grid
  // Relative, on T: where the polish stops. SLSQP stops on one iteration that gains less than this,
  // and T*(u) has kinked valleys where a step is short long before the valley ends: 1e-6 left the
  // worst pair of task25 at 1.03 % above the best known where 1e-7 reaches 0.68 % (with four
  // starts; bench/log/transfer_solver.md, "Transfer solver: four starts, each run further").
  double tolerance = 1e-7;
  int max_iterations = 200;    // per optimiser start
  PathOptimizer optimizer = PathOptimizer::slsqp;
  // Relative, on T: where each start's run on the coarse grid stops. It only has to show the
  // start's basin; the polish reaches `tolerance` from the promising ones. On the 3-joint bench
  // sets 3e-4 reached better basins than 1e-3 with four starts; on the six-axis pairs 1e-3 did
  // (bench/log/transfer_solver.md, "Transfer solver: four starts, each run further").
  double start_tolerance = 3e-4;
  // A start whose coarse optimum lies within this distance (max-norm, in box half-widths) of an
  // earlier polished start's coarse optimum is taken to be in that basin and is not polished.
  // 0.2 took 0.67–0.77× the CPU per pair of 0.03 on the bench sets, the worst gaps
  // staying within 1 % (0.66–0.98 % against 0.48–0.93 %); 0.3 lost basins (task25 1.5 %).
  double same_basin_distance = 0.2;
};

enum class TransferStatus {
  optimal,        // path optimiser converged (or straight line was already optimal)
  straight,       // fixed straight joint line was requested (optimize_path = false)
  fallback,       // optimiser failed; the best verified path found is reported
  infeasible,     // gravity alone breaks a bound on every path tried: time = +inf
  degenerate,     // qa == qb: time 0
};
const char* to_string(TransferStatus s);
// Throws std::invalid_argument for an unknown name.
TransferStatus transfer_status_from_string(const std::string& s);
inline bool is_feasible(TransferStatus s) { return s != TransferStatus::infeasible; }

struct TransferResult {
  double time = std::numeric_limits<double>::infinity();           // verified α·T, seconds
  double straight_time = std::numeric_limits<double>::infinity();  // verified straight-line time
  Slopes slopes;  // Hermite end slopes (ra, rb) of the reported path, 2·dof values
  TransferStatus status = TransferStatus::infeasible;
  int iterations = 0;        // optimiser iterations, all starts
  int evaluations = 0;       // TOPP-RA solves, all starts
  double solve_seconds = 0;  // wall time of this solve (not of a cache hit)
  double path_length = 0;    // tool-tip path length in task space, metres
  double angular_travel = 0; // Σ_j ∫ |dq_j/ds| ds, radians
  double alpha = 1.0;        // verification stretch (≥ 1) applied to the TOPP-RA time
  double max_torque_ratio = 0;    // max |τ|/τ_b on the verification grid, after α
  double max_velocity_ratio = 0;  // max |q̇|/q̇_b on the verification grid, after α
  std::string message;       // why infeasible / why the optimiser fell back (empty when optimal)
  // A detour (robot cells only, detour_search.hpp): when no single path clears the cell, the arm
  // goes qa → via → qb, stopping at `via`. `slopes` is then the first leg's, `via_slopes` the
  // second leg's, and every time and measure above covers both legs. Empty when there is none.
  JointVec via;
  Slopes via_slopes;
  bool has_detour() const { return via.size() != 0; }
};

}  // namespace robotour
