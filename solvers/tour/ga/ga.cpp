// solve_tour: exact shortcut, reduction to cycles, island set-up, epochs with ring migration and
// the stopping rules, and the final exact decode in the original problem.
#include "solvers/tour/ga/ga.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>

#include "solvers/tour/baseline_tours.hpp"
#include "solvers/tour/cluster_neighbours.hpp"
#include "solvers/tour/ga/ga_cluster_island.hpp"
#include "solvers/tour/ga/ga_eax_island.hpp"
#include "solvers/tour/ga/ga_reduction.hpp"
#include "solvers/tour/ga/ga_symmetric_tsp.hpp"
#include "solvers/tour/held_karp.hpp"

namespace robotour {

namespace {

constexpr int kNeighbours = 10;
// Held–Karp is used instead of the GA when it costs fewer DP transitions than this.
constexpr double kExactWork = 2e7;

using Clock = std::chrono::steady_clock;

void check_settings(const GaSettings& s) {
  if (s.islands < 1 || s.population < 2 || s.generations < 0 || s.stall_generations < 1 ||
      s.migration_interval < 1 || s.migrants < 0 || s.children < 1 || !(s.time_limit >= 0.0) || !(s.target_gap >= 0.0))
    throw std::invalid_argument(
        "GA settings: need islands ≥ 1, population ≥ 2, generations ≥ 0, stall_generations ≥ 1, "
        "migration_interval ≥ 1, migrants ≥ 0, children ≥ 1, time_limit ≥ 0, target_gap ≥ 0");
}

// The cluster-level matrix of a problem with one node per cluster.
std::vector<double> cluster_matrix(const TourProblem& p) {
  const int m = p.n_clusters();
  std::vector<int> node_of(static_cast<std::size_t>(m));
  for (int v = 0; v < p.n_nodes(); ++v) node_of[static_cast<std::size_t>(p.cluster_of(v))] = v;
  std::vector<double> c(static_cast<std::size_t>(m) * static_cast<std::size_t>(m), 0.0);
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b)
      if (a != b)
        c[static_cast<std::size_t>(a) * static_cast<std::size_t>(m) + static_cast<std::size_t>(b)] =
            p.cost(node_of[static_cast<std::size_t>(a)], node_of[static_cast<std::size_t>(b)]);
  return c;
}

// The plain-TSP working problem of a problem with one node per cluster: its cluster matrix, or
// for sparse costs the sparse form (cluster-level neighbour lists, every cost read through at()).
SymmetricTsp plain_tsp(const TourProblem& p) {
  if (!p.sparse) return make_symmetric_tsp(cluster_matrix(p), p.n_clusters(), {kNeighbours});
  const int m = p.n_clusters();
  std::vector<int> node_of(static_cast<std::size_t>(m));
  for (int v = 0; v < p.n_nodes(); ++v) node_of[static_cast<std::size_t>(p.cluster_of(v))] = v;
  const int k = std::min(kNeighbours, m - 1);
  std::vector<int> neighbours = cluster_neighbour_lists(p, p.cluster_nodes(), k);
  const double largest = p.largest_finite();
  auto cost = [&p, node_of = std::move(node_of)](int a, int b) {
    return p.at(node_of[static_cast<std::size_t>(a)], node_of[static_cast<std::size_t>(b)]);
  };
  // Asymmetric costs (a robot with friction) take the doubled embedding, read the same way.
  if (!p.symmetric()) return make_sparse_doubled_tsp(m, neighbours, k, cost, cost, largest > 0.0 ? largest : 1.0);
  return make_sparse_symmetric_tsp(m, {}, std::move(neighbours), k, std::move(cost), largest > 0.0 ? largest : 1.0);
}

// Decodes an original-problem cluster order exactly; an open path that does not begin at the
// fixed start (possible only for infeasible reductions) is rotated to it first.
Tour exact_tour(const TourProblem& problem, std::vector<int> order) {
  if (!problem.closed && problem.start_cluster >= 0 && !order.empty() && order.front() != problem.start_cluster) {
    const auto it = std::find(order.begin(), order.end(), problem.start_cluster);
    std::rotate(order.begin(), it, order.end());
  }
  Tour t = decode_nodes(problem, order);
  rotate_to_canonical_start(problem, t);
  return t;
}

// The island model, for both GAs: evolves the islands this process owns (`islands[i]` is set
// for each owned i) in epochs with ring migration until a stopping rule fires, meeting the other
// processes' islands through `exchange` at every epoch boundary (LocalIslandExchange: all islands
// here). Records the convergence (costs + offset), the stop reason and the generations in
// result, and returns the best island's cycle, the same on every process. Every decision is taken
// on gathered data, so a run stopped by generations or stall does not depend on the thread count
// or on how the islands are spread.
std::vector<int> evolve_islands(std::vector<std::unique_ptr<Island>>& islands, const std::vector<int>& owned,
                                IslandExchange& exchange, const GaSettings& settings, double offset,
                                const std::function<double()>& elapsed, GaResult& result) {
  const int n_islands = static_cast<int>(islands.size());
  const int n_owned = static_cast<int>(owned.size());
  const auto island = [&](int j) -> Island& { return *islands[static_cast<std::size_t>(owned[static_cast<std::size_t>(j)])]; };
  const double target = settings.target_cost;
  const double target_tol = 1e-9 * std::max(1.0, std::abs(target));
  std::atomic<bool> target_hit{false};
  result.convergence.assign(static_cast<std::size_t>(n_islands), {});
  // Meets the other processes' islands at an epoch boundary: hands over the owned islands'
  // convergence entries from `from[j]` on, takes in everybody else's, and agrees on the votes.
  const auto meet = [&](const std::vector<std::size_t>& from) {
    EpochReport mine;
    for (int j = 0; j < n_owned; ++j) {
      const auto& h = result.convergence[static_cast<std::size_t>(owned[static_cast<std::size_t>(j)])];
      mine.history.emplace_back(h.begin() + static_cast<std::ptrdiff_t>(from[static_cast<std::size_t>(j)]), h.end());
      mine.best_costs.push_back(island(j).best_cost());
    }
    mine.votes = {target_hit.load(), elapsed() >= settings.time_limit,
                  settings.stop != nullptr && settings.stop->load(std::memory_order_relaxed)};
    EpochView view = exchange.gather(mine);
    for (int i = 0; i < n_islands; ++i)
      if (!std::binary_search(owned.begin(), owned.end(), i)) {
        auto& h = result.convergence[static_cast<std::size_t>(i)];
        h.insert(h.end(), view.history[static_cast<std::size_t>(i)].begin(), view.history[static_cast<std::size_t>(i)].end());
      }
    return view;
  };
  std::vector<std::size_t> history_from(static_cast<std::size_t>(n_owned), 0);
  const auto mark_history = [&] {
    for (int j = 0; j < n_owned; ++j)
      history_from[static_cast<std::size_t>(j)] = result.convergence[static_cast<std::size_t>(owned[static_cast<std::size_t>(j)])].size();
  };
  for (int j = 0; j < n_owned; ++j) {
    const double c = island(j).best_cost() + offset;
    result.convergence[static_cast<std::size_t>(owned[static_cast<std::size_t>(j)])].push_back(c);
    if (c <= target + target_tol) target_hit = true;
  }
  EpochView view = meet(history_from);

  double global_best = std::numeric_limits<double>::infinity();
  int last_improvement = 0;
  const double improve_tol = 1e-12 * std::max(1.0, std::abs(result.convergence[0][0]));
  const auto account = [&](int from_generation) {
    std::size_t longest = 0;
    for (const auto& c : result.convergence) longest = std::max(longest, c.size());
    for (std::size_t g = static_cast<std::size_t>(from_generation); g < longest; ++g) {
      double best = std::numeric_limits<double>::infinity();
      for (const auto& c : result.convergence) best = std::min(best, c[std::min(g, c.size() - 1)]);
      if (best < global_best - improve_tol) {
        global_best = best;
        last_improvement = static_cast<int>(g);
      }
    }
    return static_cast<int>(longest) - 1;
  };
  int generation = account(0);
  const auto record_epoch = [&] {
    const double seconds = elapsed();
    result.epoch_generations.push_back(generation);
    result.epoch_seconds.push_back(seconds);
    if (settings.on_epoch) settings.on_epoch(generation, seconds, global_best);
  };
  record_epoch();
  const bool gap_rule = settings.target_gap > 0.0 && settings.lower_bound > 0.0 && std::isfinite(settings.lower_bound);
  const double gap_cost = settings.lower_bound * (1.0 + settings.target_gap);
  while (true) {
    if (view.votes.target_hit) {
      result.stop_reason = "target";
      break;
    }
    if (gap_rule && global_best <= gap_cost) {  // global_best: from the gathered histories
      result.stop_reason = "target_gap";
      break;
    }
    if (generation >= settings.generations) {
      result.stop_reason = "generations";
      break;
    }
    if (generation - last_improvement >= settings.stall_generations) {
      result.stop_reason = "stall";
      break;
    }
    if (view.votes.time_up) {
      result.stop_reason = "time_limit";
      break;
    }
    if (view.votes.stop) {
      result.stop_reason = "interrupted";
      break;
    }
    const int epoch = std::min(settings.migration_interval, settings.generations - generation);
    mark_history();
    tbb::parallel_for(0, n_owned, [&](int j) {
      auto& history = result.convergence[static_cast<std::size_t>(owned[static_cast<std::size_t>(j)])];
      // The time limit is also checked between generations: one epoch of a large instance can
      // take far longer than the limit's resolution should be.
      for (int g = 0; g < epoch && !target_hit.load(std::memory_order_relaxed) && elapsed() < settings.time_limit; ++g) {
        island(j).evolve();
        history.push_back(island(j).best_cost() + offset);
        if (history.back() <= target + target_tol) target_hit = true;
      }
    });
    view = meet(history_from);
    generation = account(generation + 1);
    record_epoch();
    if (n_islands > 1 && settings.migrants > 0 && !view.votes.target_hit) {
      std::vector<std::vector<Genome>> outgoing(static_cast<std::size_t>(n_owned));
      for (int j = 0; j < n_owned; ++j) outgoing[static_cast<std::size_t>(j)] = island(j).best_genomes(settings.migrants);
      const std::vector<std::vector<Genome>> incoming = exchange.migrate(outgoing);
      for (int j = 0; j < n_owned; ++j) island(j).receive(incoming[static_cast<std::size_t>(j)]);
    }
  }
  result.generations = generation;

  // Migration may have changed the islands' bests since the last boundary: gather them once more.
  mark_history();
  view = meet(history_from);
  int best_island = 0;
  for (int i = 1; i < n_islands; ++i)
    if (view.best_costs[static_cast<std::size_t>(i)] < view.best_costs[static_cast<std::size_t>(best_island)]) best_island = i;
  const bool own_best = std::binary_search(owned.begin(), owned.end(), best_island);
  return exchange.share_cycle(best_island,
                              own_best ? islands[static_cast<std::size_t>(best_island)]->best_cycle() : std::vector<int>{});
}

using IslandFactory = std::function<std::unique_ptr<Island>(int island, const std::function<bool()>& time_up)>;

// The island model of both entry points: this process's islands (island i by make(i, time_up)),
// evolved to the stop rule; returns the best cycle (costs offset by `offset`, as reported).
std::vector<int> run_island_model(const GaSettings& settings, double offset, const std::function<double()>& elapsed,
                                  GaResult& result, const IslandFactory& make) {
  LocalIslandExchange in_process;
  IslandExchange& exchange = settings.exchange ? *settings.exchange : in_process;
  const std::vector<int> owned = exchange.owned_islands(settings.islands);
  const std::function<bool()> time_up = [&elapsed, limit = settings.time_limit] { return elapsed() >= limit; };
  std::vector<std::unique_ptr<Island>> islands(static_cast<std::size_t>(settings.islands));
  tbb::parallel_for(0, static_cast<int>(owned.size()), [&](int j) {  // built in parallel
    const int i = owned[static_cast<std::size_t>(j)];
    islands[static_cast<std::size_t>(i)] = make(i, time_up);
  });
  return evolve_islands(islands, owned, exchange, settings, offset, elapsed, result);
}

}  // namespace

GaResult solve_tour(const TourProblem& problem, const GaSettings& settings, const std::vector<Tour>& seeds) {
  const auto t0 = Clock::now();
  const std::function<double()> elapsed = [t0] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  problem.validate();
  check_settings(settings);
  for (const Tour& s : seeds) check_cluster_order(problem, s.order);
  const int m = problem.n_clusters();

  GaResult result;
  if (m <= 3 || (m <= settings.exact_max_clusters && m <= kHeldKarpMaxClusters && held_karp_work(problem) <= kExactWork)) {
    result.best = held_karp(problem);
    result.stop_reason = "exact";
    result.seconds = elapsed();
    result.convergence.assign(static_cast<std::size_t>(settings.islands), std::vector<double>{result.best.cost});
    result.epoch_generations = {0};
    result.epoch_seconds = {result.seconds};
    return result;
  }

  const ClosedReduction reduction = reduce_to_closed(problem);
  const TourProblem& reduced = reduction.closed;
  const bool plain = reduced.one_node_per_cluster();
  std::vector<std::vector<int>> seed_cycles;
  const int first = problem.start_cluster >= 0 ? problem.start_cluster : 0;
  seed_cycles.push_back(reduced_cycle(reduction, nearest_neighbour_order(problem, first)));
  for (const Tour& s : seeds) seed_cycles.push_back(reduced_cycle(reduction, s.order));

  SymmetricTsp tsp;
  if (plain) tsp = plain_tsp(reduced);

  // Costs inside the islands are in reduced units; the reported ones in the original's.
  const std::vector<int> best_cycle = run_island_model(
      settings, reduction.offset, elapsed, result, [&](int i, const std::function<bool()>& time_up) -> std::unique_ptr<Island> {
        // Island 0 holds the seeds; the others start from random local optima.
        const std::vector<std::vector<int>> none;
        const auto& own = i == 0 ? seed_cycles : none;
        if (plain) return std::make_unique<EaxIsland>(tsp, settings.population, settings.children, settings.seed, i, own, time_up);
        return std::make_unique<ClusterIsland>(reduced, settings.population, settings.children, settings.seed, i, own, time_up);
      });
  result.best = exact_tour(problem, original_order(reduction, problem, best_cycle));
  // Never worse than a supplied seed: compare with each seed's exact decode.
  for (const Tour& s : seeds) {
    Tour t = exact_tour(problem, s.order);
    if (t.cost < result.best.cost) result.best = std::move(t);
  }
  result.seconds = elapsed();
  return result;
}

}  // namespace robotour

namespace robotour {

GaResult solve_symmetric_tsp(const SymmetricTsp& tsp, const GaSettings& settings, const std::vector<std::vector<int>>& seeds) {
  const auto t0 = Clock::now();
  const std::function<double()> elapsed = [t0] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  check_settings(settings);
  if (tsp.doubled) throw std::invalid_argument("solve_symmetric_tsp: the doubled embedding needs solve_tour");
  for (const auto& s : seeds) {
    std::vector<char> seen(static_cast<std::size_t>(tsp.n), 0);
    bool ok = static_cast<int>(s.size()) == tsp.n;
    for (int c : s) ok = ok && c >= 0 && c < tsp.n && !seen[static_cast<std::size_t>(c)]++;
    if (!ok) throw std::invalid_argument("solve_symmetric_tsp: a seed is not a permutation of the cities");
  }
  GaResult result;
  Tour& best = result.best;
  best.order = run_island_model(settings, tsp.offset, elapsed, result,
                                [&](int i, const std::function<bool()>& time_up) -> std::unique_ptr<Island> {
                                  const std::vector<std::vector<int>> none;
                                  return std::make_unique<EaxIsland>(tsp, settings.population, settings.children,
                                                                     settings.seed, i, i == 0 ? seeds : none, time_up);
                                });
  std::rotate(best.order.begin(), std::find(best.order.begin(), best.order.end(), 0), best.order.end());
  best.nodes = best.order;
  best.cost = tsp.tour_length(best.order) + tsp.offset;
  result.seconds = elapsed();
  return result;
}

}  // namespace robotour
