#pragma once
// How a run ends: the exit codes of docs/cli.md and the errors the stages throw for them. Here, in
// the pipeline, because the stages, the writers and the cluster ranks end runs too; what reaches
// the command line or the library API is mapped to these codes by error_report.cpp.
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

// Who started a run, and so who resumes it after an interrupt: the command line's user reruns the
// command, a program (the library API, the Python module) the call. An interrupted run's message
// names it through rerun_what(), the one place the two wordings differ.
enum class Caller { command, call };

// "the same command" or "the same call": what an interrupted run's message tells its reader to rerun.
inline const char* rerun_what(Caller caller) { return caller == Caller::command ? "the same command" : "the same call"; }

}  // namespace robotour
