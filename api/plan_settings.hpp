#pragma once
// PlanSettings' GA and matrix keys as the engine holds them, checked by the job file's rules.
#include <string>

#include "io/job_file.hpp"
#include "robotour/robotour.hpp"
#include "solvers/tour/ga/ga_settings.hpp"

namespace robotour::api {

// An InputError (exit 2) naming `argument` when a value has a problem (io/job_file.hpp, "One
// rule per value": the job file's words, the job file's rule).
void check_argument(const std::string& problem, const std::string& argument);

// A number as a message prints it: the shortest text that reads back as the same value.
std::string argument_text(double value);
std::string argument_text(long long value);

// GaSettings' defaults with what `s` sets, every job-file key within the bounds of its field
// table entry (solvers/tour/ga/ga_fields.hpp); with s.handle_signals, SIGINT stops the GA.
GaSettings ga_settings(const PlanSettings& s);

// auto, dense or sparse.
MatrixMode matrix_mode(const std::string& name);

}  // namespace robotour::api
