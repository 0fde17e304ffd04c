#pragma once
// The job pipeline, a layer over the library API (api/pipeline.cpp): job file → plan → tours →
// sampled trajectory → outputs. load_job_plan reads the job into the API's values (a Robot, the
// task points, Obstacles, PlanSettings) and builds the plan from them as plan_tour does
// (api::points_plan): the one way from a job file to a plan, for the commands (run, matrix,
// sequence, validate, `transfer JOB`), the library (run_job, Obstacles::from_job), the tests and
// the benches. run_job then runs the planning stages (TourPlanner, engine/pipeline/tour_planner.hpp),
// prints between them, stops after the one its subcommand asks for, writes the outputs and
// returns the exit code. Here, not in engine/, because it is built on the API; the command line
// (engine/cli/) sits on top of both (docs/architecture.md).
#include <cstdint>
#include <optional>
#include <string>

#include "engine/pipeline/job_plan.hpp"
#include "engine/pipeline/progress.hpp"
#include "engine/pipeline/run_outcome.hpp"

namespace robotour {

// Command-line options that override the job file (docs/formats.md).
struct RunOverrides {
  std::optional<int> threads;
  std::optional<std::string> out_dir;
  std::optional<std::string> cache;     // a path, or "none"
  std::optional<std::uint64_t> seed;
  ProgressMode progress = ProgressMode::automatic;
};

// Parses and checks the job file, builds the robot model and applies the overrides.
// Throws InputError (bad file) or ModelError (bad robot). A task point beyond an obstacle plane
// by more than task.plane_tolerance is an InputError (exit 2) that names every such point, the
// plane and the distance: no transfer can start or end there, so neither validate nor run goes on.
JobPlan load_job_plan(const std::string& job_file, const RunOverrides& overrides = {});

enum class Stage { validate, matrix, sequence, run };

// What a run tells its caller beyond the exit code (the library API reads summary.json there).
struct JobOutcome {
  std::string out_dir;  // the job's output folder (written by `run` and `sequence`), as resolved
};

// Returns the process exit code (docs/cli.md); throws the errors run_cli maps to exit codes.
// `caller`: whom an interrupted run's messages tell to rerun.
int run_job(const std::string& job_file, Stage stage, const RunOverrides& overrides, Caller caller,
            JobOutcome* outcome = nullptr);

}  // namespace robotour
