// Table-driven JSON of transfer results and settings (see transfer_json.hpp).
#include "io/transfer_json.hpp"

#include <cmath>
#include <type_traits>

#include "solvers/transfer/transfer_fields.hpp"

namespace robotour {

namespace {

template <class>
inline constexpr bool kUnhandledKind = false;

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

nlohmann::json transfer_result_json(const TransferResult& r) {
  nlohmann::json j = nlohmann::json::object();
  for_each_transfer_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    const T& v = r.*field.member;
    if constexpr (std::is_same_v<T, double>) {
      j[field.name] = finite_or_null(v);
    } else if constexpr (std::is_same_v<T, TransferSlopes> || std::is_same_v<T, JointVec>) {
      nlohmann::json a = nlohmann::json::array();
      for (double x : v) a.push_back(finite_or_null(x));
      j[field.name] = a;
    } else if constexpr (std::is_same_v<T, TransferStatus>) {
      j[field.name] = to_string(v);
    } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::string>) {
      j[field.name] = v;
    } else {
      static_assert(kUnhandledKind<T>, "transfer_result_json: a TransferResult field of a new kind");
    }
  });
  return j;
}

nlohmann::json refined_transfer_json(const RefinedTransfer& t, double matrix_time) {
  nlohmann::json j = transfer_result_json(t.result);
  j["grid"] = t.grid;
  j["refined"] = t.refined;
  // The refined path's interior knots: 0 for the cubic (slopes then holds its 2·dof end slopes).
  j["interior_knots"] = t.interior_knots;
  j["matrix_time"] = finite_or_null(matrix_time);
  return j;
}

nlohmann::json transfer_settings_json(const TransferSettings& s) {
  nlohmann::json j = nlohmann::json::object();
  for_each_setting_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    const T& v = s.*field.member;
    if constexpr (std::is_enum_v<T>)
      j[field.name] = to_string(v);
    else
      j[field.name] = v;
  });
  return j;
}

}  // namespace robotour
