#include "engine/cli.hpp"

#include <CLI/CLI.hpp>
#include <exception>
#include <new>
#include <iostream>
#include <system_error>

#include "engine/commands.hpp"
#include "io/input_error.hpp"
#include "robotour/version.hpp"
#include "solvers/robot/robot_model.hpp"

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
  } catch (const InputError& e) {
    std::cerr << "robotour: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const ModelError& e) {
    std::cerr << "robotour: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const InfeasibleError& e) {
    std::cerr << "robotour: infeasible: " << e.what() << "\n";
    return kExitInfeasible;
  } catch (const InterruptedError& e) {
    std::cerr << "robotour: " << e.what() << "\n";
    return kExitInterrupted;
  } catch (const std::system_error& e) {
    // The environment, not a bug: a full disk, an I/O error, a permission (the message names the file).
    std::cerr << "robotour: error: " << e.what() << "\n";
    return kExitInternal;
  } catch (const std::bad_alloc&) {
    std::cerr << "robotour: out of memory (is a size in the job file, e.g. grid or trajectory_rate, far too large?)\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "robotour: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace robotour
