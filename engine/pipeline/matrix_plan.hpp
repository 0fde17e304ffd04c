#pragma once
// Dense or sparse, decided before any transfer is solved (docs/sequencer.md): the job's
// sequence.matrix resolved by size, the work it implies (what `validate` prints) and the memory
// guard. A job whose matrix and sequencer would need more than kMemoryGuardBytes is bad input
// (exit 2) with the way out named, never an out-of-memory kill hours into the run.
#include <cstddef>
#include <string>
#include <vector>

#include "engine/pipeline/job_plan.hpp"

namespace robotour {

// 3 GiB: the 10,000-point target is ≤ 4 GiB peak, and the machine's other users need the rest.
inline constexpr std::size_t kMemoryGuardBytes = std::size_t{3} << 30;

struct MatrixPlan {
  bool sparse = false;
  std::string reason;           // why this mode, for `validate`
  std::size_t directed_pairs = 0;  // dense: all; sparse: the bound before pricing
  std::size_t estimates = 0;       // sparse: pairs priced by the estimate (bound)
  std::size_t bytes = 0;           // estimated peak of the matrix and the sequencer
};

// Throws InputError naming sequence.matrix when the job is beyond the memory guard.
MatrixPlan plan_matrix(const JobPlan& plan, const std::vector<Configuration>& configs, const TourOptions& tour);

// One line for `validate` and the log.
std::string describe(const MatrixPlan& m, const JobPlan& plan);

}  // namespace robotour
