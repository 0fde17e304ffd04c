#pragma once
// The batch pipeline: job file → plan → tours → sampled trajectory → outputs. The planning
// stages (configurations, dense or sparse matrix, sequencing) are TourPlanner's
// (engine/tour_planner.hpp), the same the library's plan_tour runs; run_job() reads the job,
// prints between the stages, stops after the one its subcommand (run / matrix / sequence /
// validate) asks for, writes the outputs and returns the exit code.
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
