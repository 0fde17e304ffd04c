#pragma once
// The field tables of a run's timings and pair counts: the one place that lists them by name, unit
// and meaning. summary.json's "timing" and "pairs" objects and results.h5's /timing and /pairs
// attributes (engine/output/outputs.cpp) iterate these tables, so a figure added here is written to both
// files, under the same name in the same group.
//
// A figure lives in one part of the RunRecord (PhaseTimes, MatrixStats, or the sequencing's own
// record for the lower bound's time); the descriptor names that part and the member in it:
//   for_each_pair_count_field([&](const auto& f) {
//     using T = typename std::decay_t<decltype(f)>::type;   // double, std::size_t
//     use(f.name, run_stat(run, f));
//   });
// A PhaseTimes or MatrixStats member in neither its table nor kPairCountsWrittenElsewhere fails
// the static_asserts at the end of this file (aggregate_arity counts the members).
//
// Adding a figure: its member, an entry here, and its line in docs/formats.md (summary.json's
// `timing` or `pairs` row; results.h5 has the same attributes).
#include <cstddef>
#include <tuple>
#include <type_traits>

#include "engine/output/run_record.hpp"
#include "solvers/transfer/aggregate_arity.hpp"

namespace robotour {

template <class Part, class T>
struct RunStatField {
  using part_type = Part;
  using type = T;
  const char* name;  // JSON key and HDF5 attribute; never rename one (report.py reads them by name)
  const char* unit;  // "s" for wall times, "1" for counts
  const char* description;
  Part RunRecord::*part;  // the part of the run that holds it
  T Part::*member;
};

// The wall times of the run's phases (summary.json "timing", results.h5 /timing), in seconds.
inline constexpr auto kTimingFields = std::make_tuple(
    RunStatField<PhaseTimes, double>{"ik_s", "s", "IK of every point", &RunRecord::timing, &PhaseTimes::ik_s},
    RunStatField<PhaseTimes, double>{"matrix_s", "s", "the transfer matrix (candidates_s included)",
                                     &RunRecord::timing, &PhaseTimes::matrix_s},
    RunStatField<PhaseTimes, double>{"sequence_s", "s", "sequencing (bound_s included, on_demand_s not)",
                                     &RunRecord::timing, &PhaseTimes::sequence_s},
    RunStatField<PhaseTimes, double>{"candidates_s", "s", "choosing the sparse candidates (0 when dense)",
                                     &RunRecord::timing, &PhaseTimes::candidates_s},
    RunStatField<PhaseTimes, double>{"on_demand_s", "s",
                                     "transfers solved because a tour needed them outside the candidate set "
                                     "(0 when dense)",
                                     &RunRecord::timing, &PhaseTimes::on_demand_s},
    RunStatField<SequencingOutcome, double>{"bound_s", "s", "the lower bound of the min_time problem",
                                            &RunRecord::tours, &SequencingOutcome::bound_seconds},
    RunStatField<PhaseTimes, double>{"total_s", "s",
                                     "IK, matrix, sequencing, refinement and trajectory sampling (not writing the "
                                     "files or rendering the report)",
                                     &RunRecord::timing, &PhaseTimes::total_s});

// The directed pairs between different points and what became of them (summary.json "pairs",
// results.h5 /pairs).
inline constexpr auto kPairCountFields = std::make_tuple(
    RunStatField<MatrixStats, std::size_t>{"total", "1", "directed pairs between different points (sparse: held)",
                                           &RunRecord::stats, &MatrixStats::total},
    RunStatField<MatrixStats, std::size_t>{"solved", "1", "solved by this run, infeasible ones included",
                                           &RunRecord::stats, &MatrixStats::solved},
    RunStatField<MatrixStats, std::size_t>{"from_cache", "1", "taken from the cache", &RunRecord::stats,
                                           &MatrixStats::from_cache},
    RunStatField<MatrixStats, std::size_t>{"failed", "1", "infeasible", &RunRecord::stats, &MatrixStats::failed},
    RunStatField<MatrixStats, std::size_t>{"on_demand", "1",
                                           "sparse: solved because a tour needed them outside the candidate set",
                                           &RunRecord::stats, &MatrixStats::on_demand});

// MatrixStats members that are no pair count of the run's files: detours are the robot cell's
// (summary.json "collision", transfers_with_detour), and missing pairs never reach the outputs
// (a run with missing pairs stops before writing them).
inline constexpr auto kPairCountsWrittenElsewhere = std::make_tuple(&MatrixStats::detours, &MatrixStats::missing);

// The value of a figure in a run.
template <class Field>
typename Field::type run_stat(const RunRecord& run, const Field& f) {
  return (run.*f.part).*f.member;
}

// Calls f(field) for every timing / pair count descriptor, in table order (the order results.h5
// creates the attributes in).
template <class F>
constexpr void for_each_timing_field(F&& f) {
  std::apply([&](const auto&... field) { (f(field), ...); }, kTimingFields);
}
template <class F>
constexpr void for_each_pair_count_field(F&& f) {
  std::apply([&](const auto&... field) { (f(field), ...); }, kPairCountFields);
}

// How many fields of a table come from the part `Part`.
template <class Part, class Table>
constexpr std::size_t fields_from() {
  return std::apply(
      [](const auto&... field) {
        return (std::size_t{0} + ... +
                std::size_t{std::is_same_v<typename std::decay_t<decltype(field)>::part_type, Part>});
      },
      Table{});
}

static_assert(aggregate_arity<PhaseTimes>() == fields_from<PhaseTimes, decltype(kTimingFields)>(),
              "a PhaseTimes member is missing from kTimingFields: every phase time must reach the outputs");
static_assert(aggregate_arity<MatrixStats>() == fields_from<MatrixStats, decltype(kPairCountFields)>() +
                                                    std::tuple_size_v<decltype(kPairCountsWrittenElsewhere)>,
              "a MatrixStats member is missing from kPairCountFields (or from kPairCountsWrittenElsewhere)");

}  // namespace robotour
