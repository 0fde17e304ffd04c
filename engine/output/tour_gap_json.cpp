#include "engine/output/tour_gap_json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <type_traits>

namespace robotour {

nlohmann::json tour_gap_json(const TourGap& gap) {
  nlohmann::json j = nlohmann::json::object();
  for_each_gap_field([&](const auto& f) {
    using T = typename std::decay_t<decltype(f)>::type;
    const T& v = gap.*f.member;
    if constexpr (std::is_same_v<T, double>) j[f.name] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    else j[f.name] = v;
  });
  return j;
}

std::string tour_gap_text(const TourGap& gap, const std::string& unit) {
  if (std::isnan(gap.gap))
    return std::isinf(gap.lower_bound) && gap.lower_bound > 0 ? "no finite tour exists (lower bound +inf)"
                                                              : "gap unknown (no positive lower bound: " + gap.bound_method + ")";
  std::string text = fmt::format("gap {:.3f} % (lower bound {:.6g}{}, {})", 100.0 * gap.gap, gap.lower_bound, unit,
                                 gap.bound_method);
  if (gap.candidate_bound != gap.lower_bound && !std::isnan(gap.candidate_gap))
    text += fmt::format(", {:.3f} % on the held pairs (bound {:.6g}{})", 100.0 * gap.candidate_gap, gap.candidate_bound, unit);
  return text;
}

}  // namespace robotour
