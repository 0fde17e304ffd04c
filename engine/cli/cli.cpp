#include "engine/cli/cli.hpp"

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "engine/cli/commands.hpp"
#include "engine/pipeline/error_report.hpp"
#include "robotour/version.hpp"

namespace robotour {

int run_cli(int argc, char** argv) {
  CLI::App app{"robotour: minimum-time tours for industrial robots (drilling, spot welding)"};
  app.set_version_flag("--version", std::string("robotour ") + kVersion);
  app.require_subcommand(1);
  CommandAction action;
  for (auto* add : {add_run_commands, add_transfer_command, add_ik_command, add_tsp_command, add_inspect_command,
                    add_report_command, add_export_command})
    add(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitBadInput;
  }
  if (!action) return kExitOk;
  try {
    return action();
  } catch (...) {
    const ErrorReport report = report_error(std::current_exception());
    std::cerr << report.line << "\n";
    return report.exit_code;
  }
}

}  // namespace robotour
