#pragma once
// The field table of GaSettings (ga_settings.hpp): the one place that lists its members by name,
// meaning and, for those a job file sets, the accepted range. Everything that reads, prints or
// sends the GA settings iterates this table instead of naming the members again: the job file's
// `sequence:` section and its echo by `validate` (io/job_file.cpp), the library's PlanSettings::ga
// and so plan_tour's Python keywords (api/plan_settings.cpp, api/pipeline.cpp) and the MPI wire
// (engine/mpi/wire.cpp). The job file holds a whole GaSettings (SequenceConfig::ga), so the
// defaults are GaSettings' member initialisers and nothing else.
//
// Generic code sees each member's real type, as with the transfer tables (transfer_fields.hpp):
//   for_each_ga_setting_field([&](const auto& f) {
//     using T = typename std::decay_t<decltype(f)>::type;   // int, double, std::uint64_t
//     use(f.name, settings.*f.member);
//   });
// A member added to GaSettings but to neither kGaSettingFields nor kGaProcessLocalMembers fails
// the static_assert at the end of this file (aggregate_arity counts the members, which a member
// hidden in padding cannot slip past).
//
// Adding a setting: its default in ga_settings.hpp, an entry here (scope job makes it the key
// `sequence.<name>`, echoed by `validate`, a key of PlanSettings::ga and a Python keyword of
// plan_tour, and needs a line in jobs/example_annotated.yaml and docs/formats.md). The order of the job keys is the order of the echo and of the "expected one
// of" list of an unknown key; the order of all entries is the order on the wire.
#include <cstdint>
#include <limits>
#include <tuple>
#include <type_traits>

#include "solvers/tour/ga/ga_settings.hpp"
#include "solvers/transfer/aggregate_arity.hpp"

namespace robotour {

// Who sets a GA setting: a job file (`sequence.<name>`), or only code (the engine computes it,
// benchmarks and tests set it). Settings of both scopes travel to the other ranks.
enum class GaSettingScope { job, code };

// The job file's bound on GA counts that need no tighter one: anything above is a typo, and the
// bound still fits an int (the job reader's bound on integers without their own).
inline constexpr int kGaCountBound = 1000000000;

// `min`/`max` bound what a job file may set (scope job only): integers min <= v <= max; reals
// min < v <= max, or min <= v <= max with `min_inclusive`. std::uint64_t takes its whole range.
template <class T>
struct GaSettingField {
  using type = T;
  const char* name;  // job-file key under `sequence:` (scope job; never rename one), label on the wire
  const char* description;
  T GaSettings::*member;
  GaSettingScope scope;
  T min{};
  T max{};
  bool min_inclusive = false;
  // Reals: what the job file's error for a value above `max` says is expected (nullptr: the bound).
  const char* above_max = nullptr;
};

inline constexpr auto kGaSettingFields = std::make_tuple(
    GaSettingField<int>{"islands", "islands evolved in parallel", &GaSettings::islands, GaSettingScope::job, 1, 256},
    GaSettingField<int>{"population", "individuals per island", &GaSettings::population, GaSettingScope::job, 2,
                        100000},
    GaSettingField<int>{"generations", "stop after this many generations", &GaSettings::generations,
                        GaSettingScope::job, 1, kGaCountBound},
    GaSettingField<int>{"stall_generations", "stop after this many generations without improvement",
                        &GaSettings::stall_generations, GaSettingScope::job, 1, kGaCountBound},
    GaSettingField<int>{"migration_interval", "generations between ring migrations (an epoch)",
                        &GaSettings::migration_interval, GaSettingScope::job, 1, kGaCountBound},
    GaSettingField<int>{"migrants", "best individuals sent per migration (fewer than the population)",
                        &GaSettings::migrants, GaSettingScope::job, 0, kGaCountBound},
    GaSettingField<double>{"time_limit", "stop after this many seconds, checked between generations",
                           &GaSettings::time_limit, GaSettingScope::job, 0.0,
                           std::numeric_limits<double>::infinity()},
    GaSettingField<std::uint64_t>{"seed", "RNG seed; each island derives its own from it", &GaSettings::seed,
                                  GaSettingScope::job},
    GaSettingField<int>{"children", "EAX children tried per pair of parents", &GaSettings::children,
                        GaSettingScope::code},
    GaSettingField<int>{"exact_max_clusters", "Held-Karp instead of the GA up to this many clusters, when cheap (0: always the GA)",
                        &GaSettings::exact_max_clusters, GaSettingScope::code},
    GaSettingField<double>{"target_cost", "stop once an island holds a tour this good (benchmarks)",
                           &GaSettings::target_cost, GaSettingScope::code},
    GaSettingField<double>{"target_gap", "stop once the best tour is within this fraction of lower_bound (0: off)",
                           &GaSettings::target_gap, GaSettingScope::job, 0.0, 1.0, true,
                           "a fraction in [0, 1] (0.005 = 0.5 %; 0 = no target)"},
    GaSettingField<int>{"bound_rounds",
                        "rounds of a sparse job's lower bound that solve the pairs its 1-tree could take (0: estimates only)",
                        &GaSettings::bound_rounds, GaSettingScope::job, 0, 1000},
    GaSettingField<double>{"lower_bound", "a bound below every tour's cost, for target_gap (from the engine)",
                           &GaSettings::lower_bound, GaSettingScope::code});

inline constexpr std::size_t kGaSettingFieldCount = std::tuple_size_v<decltype(kGaSettingFields)>;

// Calls f(field) for every GaSettings field descriptor, in table order.
template <class F>
constexpr void for_each_ga_setting_field(F&& f) {
  std::apply([&](const auto&... field) { (f(field), ...); }, kGaSettingFields);
}

// The members that point into this process (the stop flag, the progress callback, the island
// exchange): no setting, so not in the table, never sent to another rank and never in a job file.
inline constexpr auto kGaProcessLocalMembers =
    std::make_tuple(&GaSettings::stop, &GaSettings::on_epoch, &GaSettings::exchange);

static_assert(aggregate_arity<GaSettings>() ==
                  kGaSettingFieldCount + std::tuple_size_v<decltype(kGaProcessLocalMembers)>,
              "a GaSettings member is missing from kGaSettingFields (or from kGaProcessLocalMembers): every "
              "setting must reach the job file or the wire");

}  // namespace robotour
