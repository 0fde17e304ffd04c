#pragma once
// One rank's share of the transfer matrix: batches of pair subproblems solved on this process's
// TBB pool with one TransferSolver (and its workspaces) per worker thread, created on first use.
// Used by the single-process scheduler, by rank 0 for its own share and by the worker ranks.
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/pipeline/cluster.hpp"

namespace robotour {

class PairBatchSolver {
 public:
  // Keeps references: model, obstacles and settings must outlive the solver.
  PairBatchSolver(const RobotModel& model, const CellModel& cell, const TransferSettings& settings);
  ~PairBatchSolver();
  PairBatchSolver(const PairBatchSolver&) = delete;
  PairBatchSolver& operator=(const PairBatchSolver&) = delete;

  // Solves queries[first, last) in parallel into results/done (resized to last − first). Once an
  // interrupt is requested the remaining pairs are skipped (done = 0) and left for a resumed run.
  void solve(const std::vector<PairQuery>& queries, std::size_t first, std::size_t last,
             std::vector<TransferResult>& results, std::vector<std::uint8_t>& done, Progress* progress);

 private:
  struct Solvers;
  std::unique_ptr<Solvers> solvers_;
};

// The single-process matrix loop: consecutive batches of options.batch_size, each passed to
// `sink` (finished pairs only) before the next starts, so an interruption loses at most one.
// Returns false when an interrupt stopped it.
bool solve_pairs_locally(const RobotModel& model, const CellModel& cell,
                         const TransferSettings& settings, const std::vector<PairQuery>& queries,
                         const PairSolveOptions& options, const PairSink& sink);

}  // namespace robotour
