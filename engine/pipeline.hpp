#pragma once
// The batch pipeline, one plain function per stage:
//   job → configurations (IK) → transfer matrix (scheduler + cache) → tours (GA + baselines)
//   → sampled trajectory → outputs.
// run_job() wires the stages for the run / matrix / sequence / validate subcommands.
#include <string>
#include <vector>

#include "engine/job_plan.hpp"
#include "engine/transfer_matrix.hpp"

namespace robotour {

// IK for every point, filtered by the job's branches and by the gravity load at rest. Throws
// InputError for an unreachable point and InfeasibleError when gravity alone at a point breaks a
// torque bound on every allowed branch.
std::vector<Configuration> compute_configurations(const JobPlan& plan);

enum class Stage { validate, matrix, sequence, run };

// Returns the process exit code (docs/cli.md); throws the errors run_cli maps to exit codes.
int run_job(const std::string& job_file, Stage stage, const RunOverrides& overrides);

}  // namespace robotour
