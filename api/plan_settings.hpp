#pragma once
// PlanSettings' GA and matrix keys as the engine holds them, checked as a job file checks them.
#include <string>

#include "io/job_file.hpp"
#include "robotour/robotour.hpp"
#include "solvers/tour/ga/ga_settings.hpp"

namespace robotour::api {

// GaSettings' defaults with what `s` sets, every job-file key within the bounds of its field
// table entry (solvers/tour/ga/ga_fields.hpp); with s.handle_signals, SIGINT stops the GA.
GaSettings ga_settings(const PlanSettings& s);

// auto, dense or sparse.
MatrixMode matrix_mode(const std::string& name);

}  // namespace robotour::api
