#pragma once
// What the command line prints and returns for an exception escaping a command (docs/cli.md), in
// one place so that the library API (include/robotour/robotour.hpp) reports every error with the
// same message and exit code as the command line. Here, with how a run ends (run_outcome.hpp),
// because both the command line and the library, which it is built on, use it.
#include <exception>
#include <string>

namespace robotour {

struct ErrorReport {
  int exit_code = 1;
  std::string line;  // the whole line the command line prints to stderr, "robotour: error: ..."
};

// The report of `error` (an exception thrown by a command).
ErrorReport report_error(const std::exception_ptr& error);

}  // namespace robotour
