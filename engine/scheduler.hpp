#pragma once
// Fans the pair subproblems out on the TBB pool: cached pairs are skipped, the rest are solved
// with one TransferSolver per worker thread (no allocation per pair), in batches; after each
// batch the single writer (the calling thread) appends the results to the cache, so an
// interruption loses at most the batch in flight. Under mpirun the batches go to all ranks
// (engine/cluster.hpp) and rank 0 stays the single writer.
#include <cstddef>
#include <vector>

#include "engine/progress.hpp"
#include "engine/transfer_matrix.hpp"

namespace robotour {

class TransferCache;

struct MatrixRunOptions {
  TransferCache* cache = nullptr;  // nullptr: no persistence (--cache none)
  ProgressMode progress = ProgressMode::automatic;
  std::size_t batch_size = 64;     // subproblems per durable batch (an interruption loses at most one)
  bool solve_missing = true;       // false (`sequence`): only look pairs up, never solve
  int threads = 0;                 // TBB threads of every other rank under mpirun (0 = all its cores)
};

struct MatrixOutcome {
  TransferMatrix matrix;
  MatrixStats stats;
  bool interrupted = false;
  double seconds = 0;
};

MatrixOutcome solve_transfer_matrix(const RobotModel& model, const std::vector<PlaneObstacle>& obstacles,
                                    const TransferSettings& settings, const std::vector<Configuration>& configs,
                                    const MatrixRunOptions& options);

}  // namespace robotour
