#pragma once
// The engine's log level (spdlog): `--log-level` of the pipeline commands, and the library API's
// set_log_level (here, below both).
#include <string>

namespace robotour {

// trace, debug, info, warn, error, critical or off; anything else is an InputError naming `option`.
void apply_log_level(const std::string& level, const std::string& option = "--log-level");

}  // namespace robotour
