#include "api/plan_settings.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <variant>

#include "engine/pipeline/signals.hpp"
#include "io/input_error.hpp"
#include "solvers/tour/ga/ga_fields.hpp"

namespace robotour::api {

void check_argument(const std::string& problem, const std::string& argument) {
  if (!problem.empty()) throw InputError("argument", argument, problem);
}

std::string argument_text(double value) { return fmt::format("{}", value); }
std::string argument_text(long long value) { return fmt::format("{}", value); }

namespace {

// A kind of field no branch of ga_field_value handles: the static_assert names it.
template <class T>
inline constexpr bool kUnhandledKind = false;

std::string value_text(const GaValue& value) {
  return std::visit([](auto v) { return fmt::format("{}", v); }, value);
}

// `value` as GA setting `field` holds it, by the job file's rule for sequence.<name>
// (io/job_file.cpp, parse_sequence): an integer key takes whole numbers only, each within the
// field's bounds; a number key takes any number within them; the seed any integer in [0, 2^64).
template <class Field>
typename Field::type ga_field_value(const Field& field, const GaValue& value) {
  using T = typename Field::type;
  const std::string text = value_text(value);
  const double* real = std::get_if<double>(&value);
  const bool whole = !real || (std::isfinite(*real) && std::trunc(*real) == *real);
  if constexpr (std::is_same_v<T, int>) {
    if (!whole) check_argument("expected an integer, found '" + text + "'", field.name);
    // Beyond long long's range (a huge count): its end, which the bounds then refuse.
    constexpr long long kMost = std::numeric_limits<long long>::max();
    constexpr long long kLeast = std::numeric_limits<long long>::min();
    long long v = 0;
    if (const auto* i = std::get_if<long long>(&value)) v = *i;
    else if (const auto* n = std::get_if<std::uint64_t>(&value)) v = *n > static_cast<std::uint64_t>(kMost) ? kMost : static_cast<long long>(*n);
    else v = *real >= 0x1p63 ? kMost : *real < -0x1p63 ? kLeast : static_cast<long long>(*real);
    check_argument(ga_setting_problem(field, v, text), field.name);
    return static_cast<int>(v);
  } else if constexpr (std::is_same_v<T, double>) {
    const double v = std::visit([](auto x) { return static_cast<double>(x); }, value);
    check_argument(ga_setting_problem(field, v, text), field.name);
    return v;
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    const std::string problem = "expected an integer in [0, 2^64), found " + text;
    if (const auto* n = std::get_if<std::uint64_t>(&value)) return *n;
    if (const auto* i = std::get_if<long long>(&value)) {
      if (*i < 0) check_argument(problem, field.name);
      return static_cast<std::uint64_t>(*i);
    }
    if (!whole || *real < 0 || *real >= 0x1p64) check_argument(problem, field.name);
    return static_cast<std::uint64_t>(*real);
  } else {
    static_assert(kUnhandledKind<T>, "ga_field_value: a GaSettings field of a new kind");
  }
}

}  // namespace

std::vector<std::string> PlanSettings::ga_keys() {
  std::vector<std::string> keys;
  for_each_ga_setting_field([&](const auto& field) {
    if (field.scope == GaSettingScope::job) keys.emplace_back(field.name);
  });
  return keys;
}

GaSettings ga_settings(const PlanSettings& s) {
  const std::vector<std::string> keys = PlanSettings::ga_keys();
  for (const auto& [key, value] : s.ga)
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      check_argument(fmt::format("unknown key '{}' (expected one of: {})", key, fmt::join(keys, ", ")), "ga");
  GaSettings ga;
  for_each_ga_setting_field([&](const auto& field) {
    if (field.scope != GaSettingScope::job) return;
    if (const auto it = s.ga.find(field.name); it != s.ga.end()) ga.*field.member = ga_field_value(field, it->second);
  });
  check_argument(migrants_problem(ga), s.ga.count("migrants") ? "migrants" : "population");
  if (s.handle_signals) ga.stop = &interrupt_flag();  // Ctrl-C ends the GA at its next epoch
  return ga;
}

MatrixMode matrix_mode(const std::string& name) {
  check_argument(matrix_mode_problem(name), "matrix");
  return matrix_mode_from_string(name);
}

}  // namespace robotour::api
