#pragma once
// The robotour command line (CLI11): subcommands and the exit codes of docs/cli.md
// (engine/pipeline/run_outcome.hpp).
#include "engine/pipeline/run_outcome.hpp"

namespace robotour {

int run_cli(int argc, char** argv);

}  // namespace robotour
