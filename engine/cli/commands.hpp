#pragma once
// Each subcommand lives in its own engine/cli/cmd_<name>.cpp and registers itself with
// add_<name>_command(app, action): it declares its options on a CLI11 subcommand and, when that
// subcommand is parsed, stores the function to run in `action`. run_cli() then runs it and maps
// exceptions to exit codes (InputError → 2, InfeasibleError → 3, anything else → 1; the errors
// and codes of engine/pipeline/run_outcome.hpp).
#include <CLI/CLI.hpp>
#include <functional>

#include "engine/pipeline/run_outcome.hpp"

namespace robotour {

using CommandAction = std::function<int()>;

void add_run_commands(CLI::App& app, CommandAction& action);  // run, matrix, sequence, validate
void add_transfer_command(CLI::App& app, CommandAction& action);
void add_ik_command(CLI::App& app, CommandAction& action);
void add_tsp_command(CLI::App& app, CommandAction& action);
void add_inspect_command(CLI::App& app, CommandAction& action);
void add_report_command(CLI::App& app, CommandAction& action);
void add_export_command(CLI::App& app, CommandAction& action);

}  // namespace robotour
