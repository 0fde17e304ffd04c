#include "api/plan_settings.hpp"

#include <fmt/format.h>

#include <type_traits>

#include "engine/signals.hpp"
#include "io/input_error.hpp"
#include "solvers/tour/ga/ga_fields.hpp"

namespace robotour::api {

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
  // The job file's bounds (io/job_file.cpp, parse_sequence), from the same table.
  for_each_ga_setting_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    if (field.scope != GaSettingScope::job) return;
    const T value = ga.*field.member;
    if constexpr (std::is_same_v<T, int>) {
      if (value < field.min || value > field.max)
        throw InputError("argument", field.name, fmt::format("expected {} to {}, got {}", field.min, field.max, value));
    } else if constexpr (std::is_same_v<T, double>) {
      if (field.min_inclusive ? !(value >= field.min) : !(value > field.min))
        throw InputError("argument", field.name,
                         fmt::format("expected a number {} {:g}, got {}", field.min_inclusive ? ">=" : ">", field.min, value));
      if (!(value <= field.max))
        throw InputError("argument", field.name,
                         fmt::format("expected {}, got {}", field.above_max ? field.above_max : fmt::format("a number <= {:g}", field.max),
                                     value));
    }  // std::uint64_t (the seed) takes its whole range
  });
  if (ga.migrants >= ga.population)
    throw InputError("argument", "migrants",
                     fmt::format("expected migrants < population, got migrants {} with population {}", ga.migrants,
                                 ga.population));
  if (s.handle_signals) ga.stop = &interrupt_flag();  // Ctrl-C ends the GA at its next epoch
  return ga;
}

MatrixMode matrix_mode(const std::string& name) {
  for (MatrixMode m : {MatrixMode::automatic, MatrixMode::dense, MatrixMode::sparse})
    if (name == to_string(m)) return m;
  throw InputError("argument", "matrix", "expected auto, dense or sparse, got '" + name + "'");
}

}  // namespace robotour::api
