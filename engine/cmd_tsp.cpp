// `robotour tsp FILE.tsp|FILE.atsp`: runs the sequencer on a TSPLIB instance (a direct check of
// the GA against published optima) and prints the tour length, the tour in 1-based TSPLIB node
// ids, the time, the generations and why the GA stopped; --json prints one JSON object instead.
#include <tbb/global_control.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "engine/cli.hpp"
#include "engine/cluster.hpp"
#include "engine/commands.hpp"
#include "io/tsplib.hpp"
#include "solvers/tour/ga/ga.hpp"

namespace robotour {

namespace {

struct TspOptions {
  std::string file;
  std::uint64_t seed = 1;
  int threads = 0;  // 0 = TBB's default (all cores)
  double time_limit = GaSettings{}.time_limit;
  bool json = false;
};

int run_tsp(const TspOptions& opt) {
  const TsplibInstance instance = read_tsplib_instance(opt.file);
  std::optional<tbb::global_control> threads;
  if (opt.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(opt.threads));
  GaSettings settings;
  settings.seed = opt.seed;
  settings.time_limit = opt.time_limit;
  const GaResult r = solve_tour_on_cluster(instance.problem, settings, {}, opt.threads);
  std::vector<int> tour_ids;
  for (int v : r.best.nodes) tour_ids.push_back(v + 1);
  if (opt.json) {
    nlohmann::json j;
    j["name"] = instance.name;
    j["type"] = instance.type;
    j["dimension"] = instance.problem.n_nodes();
    j["length"] = r.best.cost;
    j["tour"] = tour_ids;
    j["seconds"] = r.seconds;
    j["generations"] = r.generations;
    j["stop_reason"] = r.stop_reason;
    j["seed"] = opt.seed;
    std::cout << j.dump() << "\n";
    return kExitOk;
  }
  std::cout << "instance:    " << instance.name << " (" << instance.type << ", " << instance.problem.n_nodes() << " nodes)\n";
  std::cout << "length:      " << r.best.cost << "\n";
  std::cout << "tour:       ";
  for (int id : tour_ids) std::cout << ' ' << id;
  std::cout << "\nseconds:     " << r.seconds << "\n";
  std::cout << "generations: " << r.generations << "\n";
  std::cout << "stop reason: " << r.stop_reason << "\n";
  return kExitOk;
}

}  // namespace

void add_tsp_command(CLI::App& app, CommandAction& action) {
  auto opts = std::make_shared<TspOptions>();
  CLI::App* cmd = app.add_subcommand("tsp", "Solve a TSPLIB instance (.tsp/.atsp) with the sequencer");
  cmd->add_option("file", opts->file, "TSPLIB file")->required();
  cmd->add_option("--seed", opts->seed, "GA seed");
  cmd->add_option("--threads", opts->threads, "worker threads (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--time-limit", opts->time_limit, "GA time limit in seconds")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--json", opts->json, "print one JSON object");
  cmd->callback([opts, &action] { action = [opts] { return run_tsp(*opts); }; });
}

}  // namespace robotour
