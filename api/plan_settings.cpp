#include "api/plan_settings.hpp"

#include <fmt/format.h>

#include <type_traits>

#include "engine/pipeline/signals.hpp"
#include "io/input_error.hpp"
#include "solvers/tour/ga/ga_fields.hpp"

namespace robotour::api {

void check_argument(const std::string& problem, const std::string& argument) {
  if (!problem.empty()) throw InputError("argument", argument, problem);
}

std::string argument_text(double value) { return fmt::format("{}", value); }
std::string argument_text(long long value) { return fmt::format("{}", value); }

GaSettings ga_settings(const PlanSettings& s) {
  GaSettings ga;
  ga.seed = s.seed;
  if (s.time_limit) ga.time_limit = *s.time_limit;
  if (s.generations) ga.generations = *s.generations;
  if (s.stall_generations) ga.stall_generations = *s.stall_generations;
  if (s.islands) ga.islands = *s.islands;
  if (s.population) ga.population = *s.population;
  if (s.migration_interval) ga.migration_interval = *s.migration_interval;
  if (s.migrants) ga.migrants = *s.migrants;
  if (s.target_gap) ga.target_gap = *s.target_gap;
  if (s.bound_rounds) ga.bound_rounds = *s.bound_rounds;
  // The job file's rules (io/job_file.cpp, parse_sequence), from the same table.
  for_each_ga_setting_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    if (field.scope != GaSettingScope::job) return;
    const T value = ga.*field.member;
    if constexpr (std::is_same_v<T, int>)
      check_argument(ga_setting_problem(field, value, argument_text(static_cast<long long>(value))), field.name);
    else if constexpr (std::is_same_v<T, double>)
      check_argument(ga_setting_problem(field, value, argument_text(value)), field.name);
    // std::uint64_t (the seed) takes its whole range
  });
  check_argument(migrants_problem(ga), s.migrants ? "migrants" : "population");
  if (s.handle_signals) ga.stop = &interrupt_flag();  // Ctrl-C ends the GA at its next epoch
  return ga;
}

MatrixMode matrix_mode(const std::string& name) {
  check_argument(matrix_mode_problem(name), "matrix");
  return matrix_mode_from_string(name);
}

}  // namespace robotour::api
