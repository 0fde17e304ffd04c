// `robotour run | matrix | sequence | validate JOB.yaml`: the batch pipeline subcommands.
#include <memory>

#include "api/pipeline.hpp"
#include "engine/cli/commands.hpp"
#include "engine/pipeline/log_level.hpp"

namespace robotour {

namespace {

struct RunCommandOptions {
  std::string job;
  int threads = 0;
  std::string out, cache, progress = "auto", log_level = "info";
  std::uint64_t seed = 0;
  bool seed_given = false;
};

void add_pipeline_command(CLI::App& app, CommandAction& action, const std::string& name, const std::string& help,
                          Stage stage) {
  auto opts = std::make_shared<RunCommandOptions>();
  CLI::App* sub = app.add_subcommand(name, help);
  sub->add_option("JOB", opts->job, "Job file (YAML)")->required();
  if (stage != Stage::validate) {
    sub->add_option("--threads", opts->threads, "Worker threads (default: all cores)")->check(CLI::Range(1, 1024));
    sub->add_option("--out", opts->out, "Output directory (default: output.dir of the job)");
    sub->add_option("--cache", opts->cache, "Transfer cache file, or 'none' (default: output.cache of the job)");
    sub->add_option("--seed", opts->seed, "GA seed (default: sequence.seed of the job)")->check(CLI::NonNegativeNumber);
    sub->add_option("--progress", opts->progress, "Progress display")->check(CLI::IsMember({"auto", "always", "never"}));
  }
  sub->add_option("--log-level", opts->log_level, "trace, debug, info, warn, error, critical or off");
  sub->callback([opts, stage, sub, &action] {
    opts->seed_given = stage != Stage::validate && sub->count("--seed") > 0;
    action = [opts, stage] {
      apply_log_level(opts->log_level);
      RunOverrides o;
      if (opts->threads > 0) o.threads = opts->threads;
      if (!opts->out.empty()) o.out_dir = opts->out;
      if (!opts->cache.empty()) o.cache = opts->cache;
      if (opts->seed_given) o.seed = opts->seed;
      o.progress = parse_progress_mode(opts->progress);
      return run_job(opts->job, stage, o, Caller::command);
    };
  });
}

}  // namespace

void add_run_commands(CLI::App& app, CommandAction& action) {
  add_pipeline_command(app, action, "run", "IK, transfer matrix, tours and all outputs for a job", Stage::run);
  add_pipeline_command(app, action, "matrix", "IK and transfer matrix only (fills the cache)", Stage::matrix);
  add_pipeline_command(app, action, "sequence", "Tours and outputs from a complete cached matrix", Stage::sequence);
  add_pipeline_command(app, action, "validate", "Parse and check a job, IK reachability; no solving", Stage::validate);
}

}  // namespace robotour
