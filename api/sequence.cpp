// sequence and read_tsplib: the sequencer on any cost matrix, as `robotour tsp` runs it.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "api/api_internal.hpp"
#include "api/run_scope.hpp"
#include "engine/pipeline/cluster.hpp"
#include "engine/pipeline/run_outcome.hpp"
#include "engine/pipeline/signals.hpp"
#include "io/input_error.hpp"
#include "io/tsplib.hpp"
#include "solvers/tour/ga/ga.hpp"

namespace robotour::api {

namespace {

SequenceResult solve(TourProblem problem, const SequenceOptions& options) {
  problem.cluster = options.clusters;
  problem.closed = options.closed;
  problem.start_cluster = options.start;
  try {
    problem.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError("argument", "cost", e.what());
  }
  if (options.threads < 0) throw InputError("argument", "threads", "expected 0 (all cores) or a positive count");
  GaSettings settings;  // the command line's defaults (engine/cli/cmd_tsp.cpp)
  settings.seed = options.seed;
  if (options.time_limit) {
    if (!(*options.time_limit >= 0)) throw InputError("argument", "time_limit", "expected a non-negative number of seconds");
    settings.time_limit = *options.time_limit;
  }
  if (options.generations) settings.generations = *options.generations;
  if (options.stall_generations) settings.stall_generations = *options.stall_generations;
  if (options.handle_signals) settings.stop = &interrupt_flag();
  if (options.progress)  // the lines of `robotour tsp --progress`
    settings.on_epoch = [](int generation, double seconds, double best) {
      std::fprintf(stderr, "sequence: generation %d  %.1f s  best %.17g\n", generation, seconds, best);
    };
  GaResult r;
  {
    const RunScope scope(options.threads, options.handle_signals);
    r = solve_tour_on_cluster(problem, settings, {}, options.threads);
  }
  if (options.handle_signals && interrupt_requested()) {
    clear_interrupt();
    throw InterruptedError("interrupted during sequencing; no tour is returned");
  }
  if (!std::isfinite(r.best.cost)) throw InfeasibleError("no tour with a finite cost exists (every tour uses a forbidden arc)");
  return {r.best.order, r.best.nodes, r.best.cost, r.stop_reason, r.generations, r.seconds};
}

}  // namespace

SequenceResult sequence(const Eigen::MatrixXd& cost, const SequenceOptions& options) {
  return reporting_errors([&] {
    TourProblem problem;
    problem.cost = cost;
    return solve(std::move(problem), options);
  });
}

SequenceResult sequence(int n, const std::vector<std::tuple<int, int, double>>& arcs, const SequenceOptions& options) {
  return reporting_errors([&] {
    if (n < 1) throw InputError("argument", "n", "expected at least one node");
    double largest = 0.0;
    std::map<std::pair<int, int>, double> listed;
    for (const auto& [a, b, c] : arcs) {
      if (a < 0 || a >= n || b < 0 || b >= n)
        throw InputError("argument", "arcs", fmt::format("arc ({}, {}) names a node outside 0..{}", a, b, n - 1));
      if (std::isnan(c)) throw InputError("argument", "arcs", fmt::format("arc ({}, {}) costs NaN", a, b));
      if (std::isfinite(c)) largest = std::max(largest, std::abs(c));
      listed.emplace(std::make_pair(a, b), c);
    }
    bool symmetric = true;  // every unlisted arc is forbidden both ways, so the listed ones decide
    for (const auto& [ab, c] : listed) {
      const auto back = listed.find({ab.second, ab.first});
      if (ab.first != ab.second && (back == listed.end() || back->second != c)) symmetric = false;
    }
    TourProblem problem;
    problem.sparse = std::make_shared<const SparseCosts>(make_sparse_costs(
        n, std::vector<ListedCost>(arcs.begin(), arcs.end()), {}, {}, largest, symmetric));
    return solve(std::move(problem), options);
  });
}

TsplibProblem read_tsplib(const std::string& path) {
  return reporting_errors([&] {
    TsplibInstance instance = read_tsplib_instance(path, TsplibMatrix::build);
    return TsplibProblem{instance.name, instance.type, instance.problem.cost, instance.problem.cluster};
  });
}

}  // namespace robotour::api
