// `robotour tsp FILE.tsp|FILE.atsp|FILE.gtsp`: runs the sequencer on a TSPLIB / GTSPLIB instance (a
// direct check of the GA against published optima) and prints the tour length, the tour in 1-based
// node ids, the time, the generations, why the GA stopped, and the tour's gap to a certified lower
// bound (docs/lower_bounds.md; --target-gap stops the GA at that gap); --json prints one JSON
// object instead, --tour-out writes the tour as a TSPLIB .tour file.
// Large coordinate instances run sparse (--mode sparse, or auto above kAutoSparseCities): no n²
// matrix, distances from the coordinates, local search and EAX on K-nearest candidate lists.
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "engine/cli/cli.hpp"
#include "engine/cli/commands.hpp"
#include "engine/output/tour_gap_json.hpp"
#include "engine/pipeline/cluster.hpp"
#include "io/input_error.hpp"
#include "io/tsplib.hpp"
#include "solvers/tour/ga/ga.hpp"
#include "solvers/tour/ga/ga_symmetric_tsp.hpp"
#include "solvers/tour/one_tree_bound.hpp"
#include "solvers/tour/tour_gap.hpp"

namespace robotour {

namespace {

// Above this many cities `auto` goes sparse: the dense path holds several n² double matrices
// (the problem, its working copy, the GA's), 640 MB at fnl4461, which would be ~3 GB at 10⁴.
constexpr int kAutoSparseCities = 5000;

struct TspOptions {
  std::string file;
  std::uint64_t seed = 1;
  int threads = 0;  // 0 = TBB's default (all cores)
  double time_limit = GaSettings{}.time_limit;
  bool json = false;
  std::optional<double> target;  // stop as soon as a tour this short is found (benchmarks)
  std::string mode = "auto";     // dense | sparse | auto
  // Candidate neighbours per city in sparse mode: the dense GA's neighbour-list length. (A job's
  // sequence.candidates, kDefaultCandidates, counts transfers solved per configuration instead.)
  int candidates = SymmetricTspOptions{}.neighbours;
  std::string tour_out;
  bool progress = false;
  int generations = GaSettings{}.generations;
  int stall_generations = GaSettings{}.stall_generations;
  double target_gap = 0.0;  // stop once the tour is within this fraction of the lower bound; 0 = off
};

// The lower bound of the instance, before the GA (it draws no random numbers and the GA's clock
// starts after it, so the tour is the same with or without it): the sparse planar form has no
// matrix, so its 1-trees are taken on its candidate lists and the value on every pair's distance.
TourBound instance_bound(const TsplibInstance& instance, const SymmetricTsp* planar) {
  if (!planar) return tour_lower_bound(instance.problem);
  BoundGraph g;
  g.n = planar->n;
  g.cost = [planar](int a, int b) { return planar->dist(a, b); };
  g.candidates.resize(static_cast<std::size_t>(g.n));
  for (int a = 0; a < g.n; ++a) g.candidates[static_cast<std::size_t>(a)].assign(planar->neighbours_of(a), planar->neighbours_of(a) + planar->k);
  const OneTreeBound b = held_karp_bound(g);
  TourBound out;
  out.value = b.value;
  out.method = "1-tree";
  out.iterations = b.iterations;
  out.nodes = g.n;
  return out;
}

// Writes the tour (1-based ids) as a TSPLIB .tour file, through a temporary file and a rename so
// that an earlier file is never left half-written.
void write_tour_file(const std::string& path, const std::string& name, const std::vector<int>& ids, double length) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw InputError(path, "", "cannot write the tour file");
    out << "NAME : " << name << ".tour\nCOMMENT : length " << length << " (robotour)\nTYPE : TOUR\nDIMENSION : "
        << ids.size() << "\nTOUR_SECTION\n";
    for (int id : ids) out << id << "\n";
    out << "-1\nEOF\n";
    if (!out.flush()) throw InputError(path, "", "cannot write the tour file");
  }
  std::filesystem::rename(tmp, path);
}

bool use_sparse(const TspOptions& opt, const TsplibInstance& inst) {
  const int n = static_cast<int>(inst.x.empty() ? inst.problem.n_nodes() : inst.x.size());
  const bool can = inst.type == "TSP" && inst.metric && monotone_in_euclidean(*inst.metric);
  if (opt.mode == "dense") return false;
  if (opt.mode == "sparse") {
    if (!can)
      throw InputError(opt.file, "--mode sparse",
                       "sparse mode needs a TYPE TSP instance without GTSP sets, with EUC_2D, CEIL_2D or ATT coordinates");
    return true;
  }
  return can && n > kAutoSparseCities;
}

int run_tsp(const TspOptions& opt) {
  TsplibInstance instance = read_tsplib_instance(opt.file, TsplibMatrix::skip);
  const bool sparse = use_sparse(opt, instance);
  const int n = static_cast<int>(instance.x.empty() ? instance.problem.n_nodes() : instance.x.size());
  if (sparse && (opt.candidates < 1 || opt.candidates >= n))
    throw InputError(opt.file, "--candidates", "K = " + std::to_string(opt.candidates) + " must be in 1.." +
                                                   std::to_string(n - 1) + " (fewer than the " + std::to_string(n) + " cities)");
  std::optional<tbb::global_control> threads;
  if (opt.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(opt.threads));
  GaSettings settings;
  settings.seed = opt.seed;
  settings.time_limit = opt.time_limit;
  settings.generations = opt.generations;
  settings.stall_generations = opt.stall_generations;
  if (opt.target) settings.target_cost = *opt.target;
  settings.target_gap = opt.target_gap;
  std::optional<SymmetricTsp> planar;
  if (sparse) planar = make_planar_symmetric_tsp(std::move(instance.x), std::move(instance.y), *instance.metric, opt.candidates);
  else build_planar_matrix(instance);
  const auto bound_start = std::chrono::steady_clock::now();
  const TourBound bound = instance_bound(instance, planar ? &*planar : nullptr);
  const double bound_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - bound_start).count();
  settings.lower_bound = bound.value;
  if (opt.progress)
    settings.on_epoch = [bound = bound.value](int generation, double seconds, double best) {
      std::fprintf(stderr, "tsp: generation %d  %.1f s  best %.17g  gap %.4f %%\n", generation, seconds, best,
                   100.0 * relative_gap(best, bound));
    };
  GaResult r = planar ? solve_symmetric_tsp(*planar, settings) : solve_tour_on_cluster(instance.problem, settings, {}, opt.threads);
  // Every distance is known exactly, so the bound on all tours is the candidate graph's too.
  const TourGap gap = make_tour_gap(r.best.cost, bound, bound.value);
  std::vector<int> tour_ids;
  for (int v : r.best.nodes) tour_ids.push_back(v + 1);
  if (!opt.tour_out.empty()) write_tour_file(opt.tour_out, instance.name, tour_ids, r.best.cost);
  if (opt.json) {
    nlohmann::json j;
    j["name"] = instance.name;
    j["type"] = instance.type;
    j["dimension"] = n;
    j["sets"] = instance.type == "GTSP" ? instance.problem.n_clusters() : n;
    j["mode"] = sparse ? "sparse" : "dense";
    if (sparse) j["candidates"] = opt.candidates;
    j["length"] = r.best.cost;
    j["tour"] = tour_ids;
    j["seconds"] = r.seconds;
    j["generations"] = r.generations;
    j["stop_reason"] = r.stop_reason;
    j["seed"] = opt.seed;
    j.update(tour_gap_json(gap));  // tour_cost, lower_bound, gap, bound_method, bound_iterations
    j["bound_seconds"] = bound_seconds;
    std::cout << j.dump() << "\n";
    return kExitOk;
  }
  std::cout << "instance:    " << instance.name << " (" << instance.type << ", " << n << " nodes";
  if (instance.type == "GTSP") std::cout << ", " << instance.problem.n_clusters() << " sets";
  std::cout << ")\n";
  std::cout << "mode:        " << (sparse ? "sparse, K = " + std::to_string(opt.candidates) : std::string("dense")) << "\n";
  std::cout << "length:      " << r.best.cost << "\n";
  std::cout << "tour:       ";
  for (int id : tour_ids) std::cout << ' ' << id;
  std::cout << "\nseconds:     " << r.seconds << "\n";
  std::cout << "generations: " << r.generations << "\n";
  std::cout << "stop reason: " << r.stop_reason << "\n";
  std::cout << "bound:       " << gap.lower_bound << " (" << gap.bound_method << ", " << gap.bound_iterations
            << " iterations, " << bound_seconds << " s)\n";
  std::cout << "gap:         " << (std::isnan(gap.gap) ? std::string("unknown") : std::to_string(100.0 * gap.gap) + " %")
            << "\n";
  return kExitOk;
}

}  // namespace

void add_tsp_command(CLI::App& app, CommandAction& action) {
  auto opts = std::make_shared<TspOptions>();
  CLI::App* cmd = app.add_subcommand("tsp", "Solve a TSPLIB / GTSPLIB instance (.tsp/.atsp/.gtsp) with the sequencer");
  cmd->add_option("file", opts->file, "TSPLIB file")->required();
  cmd->add_option("--seed", opts->seed, "GA seed");
  cmd->add_option("--threads", opts->threads, "worker threads (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--time-limit", opts->time_limit, "GA time limit in seconds")->check(CLI::NonNegativeNumber);
  cmd->add_option("--generations", opts->generations, "GA generation limit")->check(CLI::Range(0, 100000000));
  cmd->add_option("--stall-generations", opts->stall_generations, "stop after this many generations without improvement")
      ->check(CLI::Range(1, 100000000));
  cmd->add_option("--target", opts->target, "stop as soon as a tour of at most this length is found");
  cmd->add_option("--target-gap", opts->target_gap,
                  "stop once the tour is within this fraction of the lower bound (0.001 = 0.1 %; 0 = no target)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--mode", opts->mode, "dense (n² matrix), sparse (candidate lists) or auto (sparse above " +
                                            std::to_string(kAutoSparseCities) + " coordinate cities)")
      ->check(CLI::IsMember({"dense", "sparse", "auto"}));
  cmd->add_option("--candidates", opts->candidates, "sparse mode: candidate neighbours per city (K)");
  cmd->add_option("--tour-out", opts->tour_out, "write the best tour as a TSPLIB .tour file");
  cmd->add_flag("--json", opts->json, "print one JSON object");
  cmd->add_flag("--progress", opts->progress, "print the best length after every epoch to stderr");
  cmd->callback([opts, &action] { action = [opts] { return run_tsp(*opts); }; });
}

}  // namespace robotour
