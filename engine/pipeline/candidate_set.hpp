#pragma once
// The candidate pairs of the sparse matrix (docs/sequencer.md): the pool from k-d trees in joint
// and task space (solvers/tour/transfer_candidates.hpp), priced by a coarse straight-line TOPP-RA
// time (no path optimisation, a kEstimateGrid-stage grid, a light verification, and no obstacle:
// the straight line through a work plane would make every estimate +inf), the K best per
// configuration kept and closed under reversal. The estimates only rank; they are never reported.
#include <cstddef>
#include <vector>

#include "engine/pipeline/progress.hpp"
#include "engine/pipeline/transfer_matrix.hpp"
#include "solvers/collision/cell_model.hpp"

namespace robotour {

// TOPP-RA stages of the estimate: with 12 the K = 8 candidates hold every leg of task100's dense
// tour, and pricing the pool costs ~1/60 of the exact candidate solves (bench/log/large_jobs.md,
// "sparse matrix").
inline constexpr int kEstimateGrid = 12;
// Joint-space neighbours priced per configuration, per candidate kept: 3·K lets the estimate
// outrank neighbours that are near in scaled joint space but slow under the torque bounds.
inline constexpr int kPreselectPerCandidate = 3;
// Nearest task points whose best configuration always joins the candidates.
inline constexpr int kTaskNeighbours = 4;

struct CandidateSet {
  std::vector<ConfigPair> pairs;  // sorted, unique, closed under reversal
  std::size_t estimated = 0;      // pairs priced by the estimate
  double seconds = 0;
  bool interrupted = false;       // an interrupt stopped the estimates (pairs is then empty)
};

// The settings of the estimate: the job's transfer settings, straight line only, coarse grid.
TransferSettings estimate_settings(const TransferSettings& exact);

// `obstacles` are not used by the estimate (see above); the parameter keeps the call like the
// exact solves'.
CandidateSet choose_candidates(const RobotModel& model, const CellModel& cell,
                               const TransferSettings& exact, const std::vector<Configuration>& configs,
                               const std::vector<Vec3>& points, int successors, ProgressMode progress);

// The most directed pairs choose_candidates can return for this many configurations (what
// `validate` prints before anything is priced): every pooled pair kept, in both directions.
std::size_t candidate_pairs_bound(std::size_t configs, int successors);

}  // namespace robotour
