#include "engine/pipeline/pair_batch.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "engine/pipeline/signals.hpp"
#include "solvers/transfer/transfer_solver.hpp"

namespace robotour {

struct PairBatchSolver::Solvers {
  tbb::enumerable_thread_specific<std::unique_ptr<TransferSolver>> per_thread;
};

PairBatchSolver::PairBatchSolver(const RobotModel& model, const CellModel& cell,
                                 const TransferSettings& settings)
    : solvers_(new Solvers{tbb::enumerable_thread_specific<std::unique_ptr<TransferSolver>>(
          [&model, &cell, &settings] { return std::make_unique<TransferSolver>(model, cell.planes, settings, cell.collision); })}) {}

PairBatchSolver::~PairBatchSolver() = default;

void PairBatchSolver::solve(const std::vector<PairQuery>& queries, std::size_t first, std::size_t last,
                            std::vector<TransferResult>& results, std::vector<std::uint8_t>& done, Progress* progress) {
  results.assign(last - first, TransferResult{});
  done.assign(last - first, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(first, last, 1), [&](const tbb::blocked_range<std::size_t>& r) {
    TransferSolver& solver = *solvers_->per_thread.local();
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      if (interrupt_requested()) return;  // leave the rest of the batch for the resumed run
      results[i - first] = solver.solve(queries[i].qa, queries[i].qb);
      done[i - first] = 1;
      if (progress) progress->advance();
    }
  });
}

bool solve_pairs_locally(const RobotModel& model, const CellModel& cell,
                         const TransferSettings& settings, const std::vector<PairQuery>& queries,
                         const PairSolveOptions& options, const PairSink& sink) {
  PairBatchSolver solver(model, cell, settings);
  std::vector<TransferResult> results, finished;
  std::vector<std::uint8_t> done;
  std::vector<std::size_t> indices;
  for (std::size_t begin = 0; begin < queries.size(); begin += options.batch_size) {
    const std::size_t end = std::min(queries.size(), begin + options.batch_size);
    solver.solve(queries, begin, end, results, done, options.progress);
    indices.clear();
    finished.clear();
    for (std::size_t i = begin; i < end; ++i)
      if (done[i - begin]) {
        indices.push_back(i);
        finished.push_back(std::move(results[i - begin]));
      }
    if (!indices.empty()) sink(indices, finished);
    if (interrupt_requested()) return false;
  }
  return true;
}

}  // namespace robotour
