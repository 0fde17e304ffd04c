#pragma once
// The batch pipeline, one plain function per stage:
//   job → configurations (IK) → transfer matrix (scheduler + cache) → tours (GA + baselines)
//   → sampled trajectory → outputs.
// run_job() wires the stages for the run / matrix / sequence / validate subcommands.
#include <string>
#include <vector>

#include "engine/configurations.hpp"
#include "engine/job_plan.hpp"
#include "engine/transfer_matrix.hpp"

namespace robotour {

// compute_configurations (IK for every point): engine/configurations.hpp.

enum class Stage { validate, matrix, sequence, run };

// What a run tells its caller beyond the exit code (the library API reads summary.json there).
struct JobOutcome {
  std::string out_dir;  // the job's output folder (written by `run` and `sequence`), as resolved
};

// Returns the process exit code (docs/cli.md); throws the errors run_cli maps to exit codes.
int run_job(const std::string& job_file, Stage stage, const RunOverrides& overrides, JobOutcome* outcome = nullptr);

}  // namespace robotour
