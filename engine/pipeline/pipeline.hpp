#pragma once
// The batch pipeline: job file → plan → tours → sampled trajectory → outputs. run_job() lives in
// api/pipeline.cpp, a layer over the library API: it reads the job into the API's values and
// builds the plan from them as plan_tour does (api::points_plan), runs the planning stages
// (configurations, dense or sparse matrix, sequencing: TourPlanner, engine/pipeline/tour_planner.hpp),
// prints between them, stops after the one its subcommand (run / matrix / sequence / validate)
// asks for, writes the outputs and returns the exit code.
#include <string>
#include <vector>

#include "engine/pipeline/configurations.hpp"
#include "engine/pipeline/job_plan.hpp"
#include "engine/pipeline/transfer_matrix.hpp"

namespace robotour {

// compute_configurations (IK for every point): engine/pipeline/configurations.hpp.

enum class Stage { validate, matrix, sequence, run };

// What a run tells its caller beyond the exit code (the library API reads summary.json there).
struct JobOutcome {
  std::string out_dir;  // the job's output folder (written by `run` and `sequence`), as resolved
};

// Returns the process exit code (docs/cli.md); throws the errors run_cli maps to exit codes.
int run_job(const std::string& job_file, Stage stage, const RunOverrides& overrides, JobOutcome* outcome = nullptr);

}  // namespace robotour
