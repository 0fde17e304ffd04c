#pragma once
// How a run ends: the exit codes of docs/cli.md and the errors the stages throw for them. Here, in
// the pipeline, because the stages, the writers and the cluster ranks end runs too; the command
// line (engine/cli/) maps what reaches it to these codes (error_report.cpp).
#include <stdexcept>

namespace robotour {

enum ExitCode : int { kExitOk = 0, kExitInternal = 1, kExitBadInput = 2, kExitInfeasible = 3, kExitInterrupted = 4 };

// A task that cannot be done with the given robot (exit code 3), e.g. a point whose gravity
// load exceeds a torque bound, or a matrix with no feasible tour.
struct InfeasibleError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Work stopped by SIGINT/SIGTERM (exit code 4); finished work is kept and a rerun resumes.
struct InterruptedError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace robotour
