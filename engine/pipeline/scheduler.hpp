#pragma once
// Fans the pair subproblems out on the TBB pool: cached pairs are skipped, the rest are solved
// with one TransferSolver per worker thread (no allocation per pair), in batches; after each
// batch the single writer (the calling thread) appends the results to the cache, so an
// interruption loses at most the batch in flight. Under mpirun the batches go to all ranks
// (engine/pipeline/cluster.hpp) and rank 0 stays the single writer.
#include <cstddef>
#include <vector>

#include "engine/pipeline/progress.hpp"
#include "engine/pipeline/transfer_matrix.hpp"
#include "solvers/collision/cell_model.hpp"

namespace robotour {

class TransferCache;

struct MatrixRunOptions {
  TransferCache* cache = nullptr;  // nullptr: no persistence (--cache none)
  ProgressMode progress = ProgressMode::automatic;
  std::size_t batch_size = 64;     // subproblems per durable batch (an interruption loses at most one)
  bool solve_missing = true;       // false (`sequence`): only look pairs up, never solve
  int threads = 0;                 // TBB threads of every other rank under mpirun (0 = all its cores)
  const char* label = "transfers"; // the progress line's name
};

struct MatrixOutcome {
  TransferMatrix matrix;
  MatrixStats stats;
  bool interrupted = false;
  double seconds = 0;
};

// The dense matrix: every directed pair between configurations of different points.
MatrixOutcome solve_transfer_matrix(const RobotModel& model, const CellModel& cell,
                                    const TransferSettings& settings, const std::vector<Configuration>& configs,
                                    const MatrixRunOptions& options);

// Fills every unsolved slot of `matrix` (either layout: the dense matrix, a sparse candidate set,
// or the pairs a tour added on demand) from the cache or by solving, in slot order. `stats`
// accumulates solved/from_cache; total, failed and missing are recounted over the whole matrix.
// Returns false when an interrupt stopped it (the finished batches are cached).
bool fill_transfer_matrix(const RobotModel& model, const CellModel& cell,
                          const TransferSettings& settings, const std::vector<Configuration>& configs,
                          const MatrixRunOptions& options, TransferMatrix& matrix, MatrixStats& stats);

}  // namespace robotour
