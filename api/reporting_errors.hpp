#pragma once
// Every API function runs its body through reporting_errors(): any exception leaves as Error
// with the command line's message and exit code (engine/pipeline/error_report.hpp).
#include <exception>

#include "engine/pipeline/error_report.hpp"
#include "robotour/robotour.hpp"

namespace robotour::api {

template <class F>
auto reporting_errors(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Error&) {
    throw;
  } catch (...) {
    const ErrorReport report = report_error(std::current_exception());
    throw Error(report.exit_code, report.line);
  }
}

}  // namespace robotour::api
