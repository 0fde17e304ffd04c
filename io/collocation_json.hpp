#pragma once
// The free-path reference of `robotour transfer --method collocation` as a JSON object
// (docs/collocation.md): its time, cost, settings and the figures of its forward check.
#include <nlohmann/json.hpp>

#include "solvers/transfer/collocation/collocation_types.hpp"

namespace robotour {

// {"time": ..., "gap_of_hermite": ..., "converged": ..., "check": {...}, ...}; `hermite_time`
// is the verified Hermite time of the same pair.
nlohmann::json collocation_json(const CollocationResult& c, const CollocationSettings& s, double hermite_time);

}  // namespace robotour
