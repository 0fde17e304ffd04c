#pragma once
// The command line's SIGINT/SIGTERM handling for the length of one library call, when asked: a
// caller with handlers of its own (a Python interpreter) gets them back afterwards.
#include <optional>

#include "engine/pipeline/signals.hpp"

namespace robotour::api {

class SignalScope {
 public:
  explicit SignalScope(bool install) {
    if (install) guard_.emplace();
  }

 private:
  std::optional<InterruptGuard> guard_;
};

}  // namespace robotour::api
