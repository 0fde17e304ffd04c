#pragma once
// The JSON object of a TourGap, one key per field of kTourGapFields (solvers/tour/tour_gap.hpp):
// summary.json's "gap" and the gap keys of `robotour tsp --json`. Non-finite numbers are null.
#include <nlohmann/json.hpp>

#include "solvers/tour/tour_gap.hpp"

namespace robotour {

nlohmann::json tour_gap_json(const TourGap& gap);

// "gap 0.123 % (lower bound 12.3456 s, 1-tree)", or why there is no gap; `unit` follows numbers.
std::string tour_gap_text(const TourGap& gap, const std::string& unit);

}  // namespace robotour
