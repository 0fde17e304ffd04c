#pragma once
// What a whole job (run_job, api/pipeline.cpp) and each long library call (plan_tour,
// solve_matrix, sequence) set up for their length, in one place: the thread pool and the command
// line's SIGINT/SIGTERM handling.
#include <tbb/global_control.h>

#include <cstddef>
#include <optional>

#include "engine/pipeline/signals.hpp"

namespace robotour::api {

class RunScope {
 public:
  // `threads` > 0: at most that many worker threads; 0: TBB's default, every core. `handle_signals`:
  // SIGINT and SIGTERM stop the work at its next check, the finished batches kept; a caller with
  // handlers of its own (a Python interpreter) gets them back when the scope ends.
  RunScope(int threads, bool handle_signals) {
    if (threads > 0) pool_.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    if (handle_signals) signals_.emplace();
  }

 private:
  std::optional<tbb::global_control> pool_;
  std::optional<InterruptGuard> signals_;
};

}  // namespace robotour::api
