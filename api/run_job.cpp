// run_job: a whole job, as `robotour run|matrix|sequence JOB` (api/pipeline.cpp).
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "api/api_internal.hpp"
#include "api/pipeline.hpp"
#include "engine/pipeline/log_level.hpp"
#include "engine/pipeline/run_outcome.hpp"
#include "io/input_error.hpp"

namespace robotour::api {

RunSummary run_job(const std::string& job_path, const RunOptions& options) {
  return reporting_errors([&] {
    Stage stage = Stage::run;
    if (options.stage == "run")
      stage = Stage::run;
    else if (options.stage == "matrix")
      stage = Stage::matrix;
    else if (options.stage == "sequence")
      stage = Stage::sequence;
    else
      throw InputError("argument", "stage", "expected run, matrix or sequence, got '" + options.stage + "'");
    RunOverrides overrides;
    overrides.threads = options.threads;
    overrides.out_dir = options.out;
    overrides.cache = options.cache;
    overrides.seed = options.seed;
    overrides.progress = options.progress ? ProgressMode::always : ProgressMode::never;
    JobOutcome outcome;
    const int code = robotour::run_job(job_path, stage, overrides, Caller::call, &outcome);
    // The engine printed why (an interrupted run says what it kept); the caller gets the code.
    if (code == kInterrupted)
      throw Error(code, fmt::format("robotour: interrupted; rerun {} to resume", rerun_what(Caller::call)));
    if (code != kOk) throw Error(code, "robotour: the job ended with exit code " + std::to_string(code));
    RunSummary summary;
    summary.out_dir = std::filesystem::absolute(outcome.out_dir).lexically_normal().string();
    if (stage != Stage::matrix) {
      const std::filesystem::path file = std::filesystem::path(summary.out_dir) / "summary.json";
      std::ifstream in(file);
      if (!in) throw InputError(file.string(), "", "the run wrote no summary.json");
      std::ostringstream text;
      text << in.rdbuf();
      summary.summary_json = text.str();
    }
    return summary;
  });
}

void set_log_level(const std::string& level) {
  reporting_errors([&] {
    apply_log_level(level, "log_level");
    return 0;
  });
}

}  // namespace robotour::api
