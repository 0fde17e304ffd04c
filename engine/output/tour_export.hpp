#pragma once
// `robotour export` and the job's output.export (docs/exports.md): reads a run's results.h5 (the
// robot model from /cell, each tour's transfers, the verification grid), samples the chosen tour
// again with the trajectory sampler at the export's rate — the verified profile itself, not an
// interpolation of trajectory.csv — and writes it for a controller.
#include <optional>
#include <string>

namespace robotour {

enum class ExportFormat { ros2, urscript, csv };
// "ros2" | "urscript" | "csv"; std::invalid_argument otherwise.
ExportFormat export_format_from_string(const std::string& name);

struct ExportRequest {
  ExportFormat format = ExportFormat::csv;
  std::string tour = "min_time";  // min_time | min_distance | min_angle
  std::optional<double> rate_hz;  // default: kUrScriptRate for urscript, the run's trajectory rate otherwise
  std::string out;                // default: OUTDIR/export/<tour>.ros2.yaml | <tour>.script | <tour>_<rate>hz.csv
};

// The UR e-Series controller's servo rate (CB3: 125 Hz, `--rate 125`).
inline constexpr double kUrScriptRate = 500;

struct RunRecord;

// The same export of a run held in memory (the library's Plan), through the same sampling and
// writers: the file equals what `robotour export` writes from that run's results.h5. Its
// messages name `where` ("argument") and the arguments format and rate; request.out is required.
std::string export_run_tour(const RunRecord& run, const ExportRequest& request, const std::string& where);

// Writes the export and returns the path written. Throws InputError (a missing or earlier results.h5,
// an unknown tour, a robot of the wrong joint count for the format) and InfeasibleError (a
// baseline tour that uses an infeasible transfer).
std::string export_tour(const std::string& outdir, const ExportRequest& request);

}  // namespace robotour
