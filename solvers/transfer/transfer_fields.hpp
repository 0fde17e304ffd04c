#pragma once
// The field tables of TransferResult and TransferSettings: the one place that lists their members
// by name, unit and meaning. Everything that stores, hashes, prints or sends them iterates these
// tables instead of naming the members again: the transfer cache (io/transfer_columns.*,
// io/transfer_cache.cpp), results.h5 (engine/output/outputs.cpp), the cache key (io/cache_key.cpp), the
// job file's transfer section (io/job_file.cpp) and the JSON of `robotour transfer` / `inspect`
// (io/transfer_json.*).
//
// Each table is a std::tuple of typed descriptors, so generic code sees the member's real type:
//   for_each_transfer_field([&](const auto& f) {
//     using T = typename std::decay_t<decltype(f)>::type;   // double, int, Slopes, ...
//     use(f.name, result.*f.member);
//   });
// A member added to the struct but not to its table fails the static_asserts at the end of this
// file (aggregate_arity counts the members).
//
// Adding a TransferResult field: append it at the END of kTransferResultFields (the order is the
// cache checksum's order, so appending keeps the checksum of the existing fields), give it a kind
// the column/JSON writers know (double, int, JointVec, Slopes, TransferStatus, std::string) and
// bump kCacheSchema in io/transfer_cache.hpp (files of the old schema lack the new dataset: make
// the field optional to keep reading them).
#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <tuple>
#include <type_traits>

#include "solvers/transfer/aggregate_arity.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

// (ra, rb) Hermite end slopes, as TransferResult::slopes (2·dof values); a refined transfer on the
// richer path family appends its B-spline offsets ((2 + k)·dof values, hermite_path.hpp).
using TransferSlopes = Slopes;

// Every TransferStatus, in enum order (the cache stores the index into this list).
inline constexpr std::array<TransferStatus, 5> kAllTransferStatuses = {
    TransferStatus::optimal, TransferStatus::straight, TransferStatus::fallback, TransferStatus::infeasible,
    TransferStatus::degenerate};

// ---- TransferResult ----------------------------------------------------------------------------

template <class T>
struct TransferResultField {
  using type = T;
  const char* name;         // dataset / JSON key; never rename one (files are read by name)
  const char* unit;         // SI unit; "1" for ratios and counts, "" for names and text
  const char* description;  // one line, for the unit attributes of results.h5 and for docs
  T TransferResult::*member;
  // An optional field is empty in most records (written as NaN) and absent from files written
  // before it existed (read as empty).
  bool optional = false;
};

inline constexpr auto kTransferResultFields = std::make_tuple(
    TransferResultField<double>{"time", "s", "verified minimum motion time (alpha * T); inf when infeasible",
                                &TransferResult::time},
    TransferResultField<double>{"straight_time", "s", "verified time of the straight joint line",
                                &TransferResult::straight_time},
    TransferResultField<double>{"solve_seconds", "s", "wall time of the solve (not of a cache hit)",
                                &TransferResult::solve_seconds},
    TransferResultField<double>{"path_length", "m", "tool-tip path length in task space",
                                &TransferResult::path_length},
    TransferResultField<double>{"angular_travel", "rad", "sum over joints of the integral of |dq_j/ds|",
                                &TransferResult::angular_travel},
    TransferResultField<double>{"alpha", "1", "verification stretch (>= 1) applied to the TOPP-RA time",
                                &TransferResult::alpha},
    TransferResultField<double>{"max_torque_ratio", "1", "max |tau|/tau_b on the verification grid, after alpha",
                                &TransferResult::max_torque_ratio},
    TransferResultField<double>{"max_velocity_ratio", "1", "max |qd|/qd_b on the verification grid, after alpha",
                                &TransferResult::max_velocity_ratio},
    TransferResultField<TransferSlopes>{"slopes", "rad", "Hermite end slopes (ra1..ran, rb1..rbn), n = joints; a refined B-spline appends its offsets",
                                        &TransferResult::slopes},
    TransferResultField<TransferStatus>{"status", "", "optimal, straight, fallback, infeasible or degenerate",
                                        &TransferResult::status},
    TransferResultField<int>{"iterations", "1", "optimiser iterations, all starts", &TransferResult::iterations},
    TransferResultField<int>{"evaluations", "1", "TOPP-RA solves, all starts", &TransferResult::evaluations},
    TransferResultField<std::string>{"message", "", "why infeasible or why the optimiser fell back",
                                     &TransferResult::message},
    TransferResultField<JointVec>{"via", "rad", "the detour's stop between qa and qb (empty or NaN: no detour)",
                                  &TransferResult::via, true},
    TransferResultField<TransferSlopes>{"via_slopes", "rad", "the detour's second leg's Hermite end slopes",
                                        &TransferResult::via_slopes, true});

inline constexpr std::size_t kTransferResultFieldCount = std::tuple_size_v<decltype(kTransferResultFields)>;

// Calls f(field) for every TransferResult field descriptor, in table order.
template <class F>
constexpr void for_each_transfer_field(F&& f) {
  std::apply([&](const auto&... field) { (f(field), ...); }, kTransferResultFields);
}

// ---- TransferSettings --------------------------------------------------------------------------

// `min`/`max` bound what a job file may set: integers min <= v <= max, reals min < v <= max
// (unused for bool and enum fields). The upper bounds keep a typo (grid: 1e9) from becoming an
// out-of-memory crash or a week-long run.
template <class T>
struct TransferSettingField {
  using type = T;
  const char* name;         // job-file key under `transfer:`, JSON key, cache-context label
  const char* description;
  T TransferSettings::*member;
  T min{};
  T max{};
};

inline constexpr auto kTransferSettingFields = std::make_tuple(
    TransferSettingField<int>{"grid", "TOPP-RA stages N on s in [0, 1]", &TransferSettings::grid, 2, 10000},
    TransferSettingField<bool>{"optimize_path", "optimise the Hermite end slopes (false: straight joint line)",
                               &TransferSettings::optimize_path},
    TransferSettingField<int>{"starts", "optimiser starts, the straight line first", &TransferSettings::starts, 1,
                              100},
    TransferSettingField<int>{"check_factor", "verification grid = check_factor x grid",
                              &TransferSettings::check_factor, 1, 1000},
    TransferSettingField<double>{"tolerance", "optimiser tolerance, relative on T", &TransferSettings::tolerance,
                                 0.0, std::numeric_limits<double>::infinity()},
    TransferSettingField<int>{"max_iterations", "optimiser iterations per start", &TransferSettings::max_iterations,
                              1, 100000},
    TransferSettingField<PathOptimizer>{"optimizer", "outer optimiser over the end slopes",
                                        &TransferSettings::optimizer},
    TransferSettingField<double>{"start_tolerance", "tolerance of each start on the coarse grid, relative on T",
                                 &TransferSettings::start_tolerance, 0.0, 1.0},
    TransferSettingField<double>{"same_basin_distance",
                                 "starts closer than this (box half-widths) to a polished one are not polished",
                                 &TransferSettings::same_basin_distance, 0.0, 2.0});

inline constexpr std::size_t kTransferSettingFieldCount = std::tuple_size_v<decltype(kTransferSettingFields)>;

template <class F>
constexpr void for_each_setting_field(F&& f) {
  std::apply([&](const auto&... field) { (f(field), ...); }, kTransferSettingFields);
}

// ---- completeness ------------------------------------------------------------------------------

static_assert(aggregate_arity<TransferResult>() == kTransferResultFieldCount,
              "a TransferResult member is missing from kTransferResultFields (or vice versa)");
static_assert(aggregate_arity<TransferSettings>() == kTransferSettingFieldCount,
              "a TransferSettings member is missing from kTransferSettingFields (or vice versa): every "
              "setting must reach the cache key");
static_assert(aggregate_arity<PlaneObstacle>() == 3,
              "a PlaneObstacle member was added: put it into make_cache_context (io/cache_key.cpp) and the "
              "obstacle perturbations of the CacheKey tests");

}  // namespace robotour
