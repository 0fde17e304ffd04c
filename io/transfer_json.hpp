#pragma once
// TransferResult and TransferSettings as JSON objects, one key per field of their field tables
// (solvers/transfer/transfer_fields.hpp). JSON has no infinity: a non-finite number is null.
#include <nlohmann/json.hpp>

#include "solvers/transfer/transfer_refiner.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

// {"time": ..., "straight_time": ..., ..., "slopes": [6], "status": "optimal", "message": "..."}
nlohmann::json transfer_result_json(const TransferResult& r);
// A refined transfer: transfer_result_json of its result, its "grid", "refined" (whether the fine
// grid was kept) and "matrix_time" (the time of the result it refines).
nlohmann::json refined_transfer_json(const RefinedTransfer& t, double matrix_time);
// {"grid": 50, "optimize_path": true, ..., "optimizer": "pattern"}
nlohmann::json transfer_settings_json(const TransferSettings& s);

}  // namespace robotour
