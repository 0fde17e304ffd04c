#pragma once
// The robotour command line (CLI11): subcommands and the exit codes of docs/cli.md.
namespace robotour {

enum ExitCode : int { kExitOk = 0, kExitInternal = 1, kExitBadInput = 2, kExitInfeasible = 3, kExitInterrupted = 4 };

int run_cli(int argc, char** argv);

}  // namespace robotour
