#pragma once
// Writes a run's output directory: summary.json, trajectory.csv, results.h5 and the rendered
// report. Everything is written into a sibling staging directory first and swapped into place at
// the end, so an output directory is either complete or absent — never a half-written copy, and
// an earlier complete output survives a failed run untouched.
#include <string>

#include "engine/output/run_record.hpp"
#include "engine/pipeline/run_outcome.hpp"

namespace robotour {

// results.h5's schema (docs/formats.md): /2 added the matrix group's `layout` (dense | sparse)
// and the sparse layout, a dense /2 matrix is laid out exactly as in /1; /3 made the joint arrays
// dof wide; /4 added the /cell group, each tour's transfers and the baselines' motion.
inline constexpr const char* kResultsSchema = "robotour.results/4";
// The schemas `robotour report` re-renders, newest first: exactly those scripts/report.py reads
// (its SCHEMAS; tests/scripts/script_report_synthetic.sh checks that the two lists agree).
inline constexpr const char* kReportableResultsSchemas[] = {kResultsSchema, "robotour.results/3", "robotour.results/2",
                                                           "robotour.results/1"};

// Every output directory holds this file; only such a directory (or an empty one) is replaced.
inline constexpr const char* kOutputMarker = ".robotour-output";

// Creates the parent of `dir` if needed and checks it is writable; throws InputError otherwise.
void check_output_dir(const std::string& dir);

// Writes everything; `render_report` runs scripts/report.py on the staged directory. `caller`:
// whom an interrupt while writing tells to rerun.
void write_outputs(const std::string& dir, const RunRecord& run, bool render_report, Caller caller);

// A tour's transfers in order, from the run's matrix; the refined ones (with their grid) where
// the run refined its tours.
std::vector<TourLeg> tour_legs(const RunRecord& run, const MethodTour& tour);

// Sampled min_time tour: each transfer sampled at `rate` Hz, times offset to run back to back.
std::vector<TourSample> sample_tour(const RunRecord& run, const TransferSettings& settings, double rate);

// A baseline's motion at `rate` for the viewer; empty when the tour has an infeasible transfer.
TourMotion sample_baseline_motion(const RunRecord& run, const MethodTour& tour, const TransferSettings& settings,
                                  double rate);

// Runs /usr/bin/python3 scripts/report.py DIR; returns false (and logs why) if it could not.
bool render_report(const std::string& dir);

}  // namespace robotour
