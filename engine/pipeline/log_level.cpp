#include "engine/pipeline/log_level.hpp"

#include <spdlog/spdlog.h>

#include "io/input_error.hpp"

namespace robotour {

void apply_log_level(const std::string& level, const std::string& option) {
  const auto l = spdlog::level::from_str(level);
  if (l == spdlog::level::off && level != "off")
    throw InputError("", option, "expected trace, debug, info, warn, error, critical or off, got '" + level + "'");
  spdlog::set_level(l);
}

}  // namespace robotour
