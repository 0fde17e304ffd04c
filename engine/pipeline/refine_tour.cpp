#include "engine/pipeline/refine_tour.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <set>
#include <utility>

#include "engine/output/run_record.hpp"
#include "engine/pipeline/cluster.hpp"
#include "engine/pipeline/job_plan.hpp"
#include "engine/pipeline/run_outcome.hpp"
#include "engine/pipeline/signals.hpp"
#include "io/cache_key.hpp"
#include "io/transfer_cache.hpp"
#include "solvers/path/hermite_path.hpp"

namespace robotour {

namespace {

// The transfers of a tour in visiting order, as (from, to) configurations.
std::vector<ConfigPair> tour_pairs(const std::vector<int>& nodes, bool closed) {
  std::vector<ConfigPair> pairs;
  const std::size_t n = nodes.size();
  const std::size_t transfers = closed ? n : (n ? n - 1 : 0);
  for (std::size_t i = 0; i < transfers; ++i) pairs.emplace_back(nodes[i], nodes[(i + 1) % n]);
  return pairs;
}

// The transfers to and from the kRefineNeighbours fastest (on the matrix) configurations of other
// points, for every configuration of `nodes`; a dense matrix (every pair held).
std::vector<ConfigPair> neighbour_pairs(const RunRecord& run, const std::vector<int>& nodes) {
  std::vector<ConfigPair> pairs;
  std::vector<std::pair<double, int>> by_time;
  for (const int a : nodes) {
    by_time.clear();
    for (int b = 0; b < run.matrix.size; ++b) {
      if (run.configs[a].point == run.configs[b].point) continue;
      const std::size_t slot = run.matrix.index(a, b);
      if (run.matrix.solved[slot] && is_feasible(run.matrix.results[slot].status))
        by_time.emplace_back(run.matrix.results[slot].time, b);
    }
    const std::size_t keep = std::min<std::size_t>(kRefineNeighbours, by_time.size());
    std::partial_sort(by_time.begin(), by_time.begin() + static_cast<std::ptrdiff_t>(keep), by_time.end());
    for (std::size_t i = 0; i < keep; ++i) {
      pairs.emplace_back(a, by_time[i].second);
      pairs.emplace_back(by_time[i].second, a);
    }
  }
  return pairs;
}

// A cached refined record is used only when it refines this very matrix result: the same path (or
// a richer path of the refinement's knots, hermite_path.hpp) and status, and a time not above it (a
// record from a damaged or foreign cache is redone instead).
bool refines(const TransferResult& cached, const TransferResult& base, int knots) {
  const bool same_path = cached.slopes.size() == base.slopes.size() && cached.slopes == base.slopes;
  const bool richer = knots > 0 && HermitePath::interior_knots_of(static_cast<int>(cached.slopes.size()),
                                                                  static_cast<int>(base.slopes.size()) / 2) == knots;
  return cached.status == base.status && (same_path || richer) && cached.via.size() == base.via.size() &&
         cached.via == base.via && cached.via_slopes.size() == base.via_slopes.size() &&
         cached.via_slopes == base.via_slopes && cached.time <= base.time;
}

// What a transfer is refined with: the sharp grid alone, or (on a job with refine_knots > 0) the
// richer path as well. The tours' own transfers take the richer path; the neighbours only the
// sharp grid: they are there for the re-sequencing GA to weigh, at ~0.2 ms each instead of the
// richer path's ~4.5 ms, and three quarters of the refined transfers are neighbours
// (bench/RESULTS.md, "Tour refinement in the engine"). A neighbour that a new tour takes up is
// refined with the richer path then.
enum class Refinement { sharp_grid, richer_path };

// Re-times transfers with TransferRefiners per thread (one for the sharp grid, one for the richer
// path), the cache in front of them.
class PairRefiner {
 public:
  PairRefiner(const RefineJob& job, const RunRecord& run, RefinedTransfers& refined, RefinementSummary& summary)
      : run_(run),
        refined_(refined),
        summary_(summary),
        settings_(job.plan.transfer),
        sharp_refiners_([&plan = job.plan] {
          return std::make_unique<TransferRefiner>(plan.model, plan.cell.planes, plan.transfer, plan.refine_grid,
                                                   plan.cell.collision, 0);
        }),
        rich_refiners_([&plan = job.plan] {
          return std::make_unique<TransferRefiner>(plan.model, plan.cell.planes, plan.transfer, plan.refine_grid,
                                                   plan.cell.collision, plan.refine_knots);
        }),
        grid_(job.plan.refine_grid),
        knots_(job.plan.cell.checks_collision() ? 0 : job.plan.refine_knots) {
    const CacheContext matrix = make_cell_cache_context(job.plan.model.name, job.plan.model.fingerprint(), job.plan.cell,
                                                        job.plan.transfer);
    // A sharp-grid record is the same record a job without the richer path stores, so it shares
    // that job's key; the richer path's records (the cubic kept where no richer path verified
    // faster) have their own. Without the richer path every record is under the job's key.
    rich_context_ = make_refined_cache_context(matrix, job.plan.refine_grid, job.plan.refine_knots);
    sharp_context_ = knots_ > 0 ? make_refined_cache_context(matrix, job.plan.refine_grid, 0) : rich_context_;
    cache_ = job.cache;
  }

  // Refines every transfer of `pairs` not refined yet as `how` asks (a transfer refined on the
  // sharp grid alone is refined again when the richer path is asked for); new records go to the
  // cache as one batch. The cache is asked in the pairs' order, the misses are refined in parallel
  // (each on its own, so the results do not depend on the threads) and kept in the pairs' order.
  void refine(const std::vector<ConfigPair>& pairs, Refinement how) {
    const bool rich = how == Refinement::richer_path && knots_ > 0;
    const CacheContext& context = rich ? rich_context_ : sharp_context_;
    struct Miss {
      std::size_t slot;
      ConfigPair pair;
      CacheKey key;
    };
    std::vector<Miss> misses;
    std::set<std::size_t> queued;
    for (const auto& [a, b] : pairs) {
      const std::size_t slot = run_.matrix.index(a, b);
      // A pair the matrix does not hold or did not solve has no path to re-time (its tour is +inf).
      if (slot == TransferMatrix::npos || !run_.matrix.solved[slot] || queued.count(slot)) continue;
      if (refined_.find(slot) && (!rich || rich_slots_.count(slot))) continue;
      const TransferResult& base = run_.matrix.results[slot];
      const CacheKey key = transfer_cache_key(context, run_.configs[a].q, run_.configs[b].q);
      const std::optional<TransferResult> hit = cache_ ? cache_->find(key) : std::nullopt;
      if (hit && refines(*hit, base, rich ? knots_ : 0)) {
        const bool faster = hit->time < base.time;  // the refiner keeps only a strictly faster law
        const int knots = HermitePath::interior_knots_of(static_cast<int>(hit->slopes.size()),
                                                         static_cast<int>(base.slopes.size()) / 2);
        keep(slot, RefinedTransfer{*hit, faster ? grid_ : settings_.grid, faster, knots}, rich, true);
        continue;
      }
      queued.insert(slot);
      misses.push_back({slot, {a, b}, key});
    }
    std::vector<RefinedTransfer> done(misses.size());
    auto& refiners = rich ? rich_refiners_ : sharp_refiners_;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, misses.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
      TransferRefiner& refiner = *refiners.local();
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        const auto [a, b] = misses[i].pair;
        done[i] = refiner.refine(run_.configs[a].q, run_.configs[b].q, run_.matrix.results[misses[i].slot]);
      }
    });
    std::vector<std::pair<CacheKey, TransferResult>> records;
    for (std::size_t i = 0; i < misses.size(); ++i) {
      records.emplace_back(misses[i].key, done[i].result);
      keep(misses[i].slot, std::move(done[i]), rich, false);
    }
    if (cache_ && !cache_->read_only() && !records.empty()) cache_->append_batch(records, context);
    // Counted per distinct transfer, by its latest record.
    summary_.transfers = refined_.by_slot.size();
    summary_.faster = static_cast<std::size_t>(std::count_if(refined_.by_slot.begin(), refined_.by_slot.end(),
                                                             [](const auto& e) { return e.second.refined; }));
    summary_.from_cache = cached_slots_.size();
  }

  // The time the tours use for a → b: the refined one where there is one.
  const TransferResult& result(std::size_t slot) const {
    const RefinedTransfer* r = refined_.find(slot);
    return r ? r->result : run_.matrix.results[slot];
  }

 private:
  void keep(std::size_t slot, RefinedTransfer t, bool rich, bool from_cache) {
    refined_.by_slot.insert_or_assign(slot, std::move(t));
    if (rich) rich_slots_.insert(slot);
    if (from_cache) cached_slots_.insert(slot);
    else cached_slots_.erase(slot);
  }

  const RunRecord& run_;
  RefinedTransfers& refined_;
  RefinementSummary& summary_;
  TransferSettings settings_;
  tbb::enumerable_thread_specific<std::unique_ptr<TransferRefiner>> sharp_refiners_, rich_refiners_;
  int grid_;   // transfer.refine_grid
  int knots_;  // the richer path's interior knots the refiners try (0 in a robot cell)
  CacheContext sharp_context_, rich_context_;
  TransferCache* cache_ = nullptr;
  std::set<std::size_t> rich_slots_;    // refined with the richer path (when knots_ > 0)
  std::set<std::size_t> cached_slots_;  // whose latest record came from the cache
};

// The tour timed on the refined transfers (lengths and angular travel are the paths', unchanged).
MethodTour retimed(const MethodTour& t, const RunRecord& run, const PairRefiner& refiner) {
  MethodTour out = evaluate_tour(t.method, t.order, t.configs, run.matrix, run.closed);
  out.total_time = 0;
  const std::vector<ConfigPair> pairs = tour_pairs(t.configs, run.closed);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const std::size_t slot = run.matrix.index(pairs[i].first, pairs[i].second);
    out.transfer_times[i] = slot == TransferMatrix::npos ? out.transfer_times[i] : refiner.result(slot).time;
    out.total_time += out.transfer_times[i];
  }
  return out;
}

Tour seed_of(const MethodTour& t, const TourProblem& problem) {
  Tour s{t.order, t.configs, 0.0};
  s.cost = tour_cost(problem, s.nodes);
  return s;
}

}  // namespace

void refine_run_tours(const RefineJob& job, RunRecord& run) {
  const auto start = std::chrono::steady_clock::now();
  RefinementSummary& summary = run.refinement;
  summary = RefinementSummary{};
  summary.grid = job.plan.refine_grid;
  MethodTour* tours[3] = {&run.tours.min_time, &run.tours.min_distance, &run.tours.min_angle};
  for (int i = 0; i < 3; ++i) summary.matrix_time[i] = tours[i]->total_time;
  PairRefiner refiner(job, run, run.refined, summary);
  for (MethodTour* t : tours) {
    refiner.refine(tour_pairs(t->configs, run.closed), Refinement::richer_path);
    *t = retimed(*t, run, refiner);
  }

  // The sparse sequencers price pairs they do not hold from estimates and solve them on demand;
  // their tours are re-timed above, not re-sequenced.
  summary.resequenced = !run.matrix.is_sparse();
  if (summary.resequenced) {
    TourProblem problem = time_tour_problem(run.matrix, run.configs, job.tour);
    refiner.refine(neighbour_pairs(run, run.tours.min_time.configs), Refinement::sharp_grid);
    for (int round = 0; round < kRefineRounds; ++round) {
      for (const auto& [slot, t] : run.refined.by_slot) {
        const auto [a, b] = run.matrix.pair_of(slot);
        problem.cost(a, b) = t.result.time;
      }
      // Seeded with the current tour (the GA never returns worse than a seed) and the baselines.
      const std::vector<Tour> seeds = {seed_of(run.tours.min_time, problem), seed_of(run.tours.min_distance, problem),
                                       seed_of(run.tours.min_angle, problem)};
      const GaResult ga = solve_tour_on_cluster(problem, job.plan.ga, seeds, job.plan.threads);
      ++summary.rounds;
      if (interrupt_requested())
        throw InterruptedError(fmt::format(
            "interrupted during the tour refinement; no output was written. Rerun {}.", rerun_what(job.caller)));
      if (!(ga.best.cost < seeds.front().cost)) {
        summary.converged = true;
        break;
      }
      ++summary.tour_changes;
      refiner.refine(tour_pairs(ga.best.nodes, run.closed), Refinement::richer_path);
      refiner.refine(neighbour_pairs(run, ga.best.nodes), Refinement::sharp_grid);
      run.tours.min_time =
          retimed(evaluate_tour("min_time", ga.best.order, ga.best.nodes, run.matrix, run.closed), run, refiner);
    }
  }
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  spdlog::info("refinement: {} transfers re-timed on grid {} ({} faster, {} from cache), {} round(s), {:.3f} s",
               summary.transfers, summary.grid, summary.faster, summary.from_cache, summary.rounds, summary.seconds);
}

std::string describe(const RefinementSummary& r, double refined_time) {
  const double matrix_time = r.matrix_time[0];
  return fmt::format(
      "refinement (grid {}): min_time {:.4f} s on the matrix, {:.4f} s refined ({:.3f} % faster); {} transfer(s) "
      "re-timed, {} faster, {} from cache; {} ({:.2f} s)\n",
      r.grid, matrix_time, refined_time, matrix_time > 0 ? 100.0 * (matrix_time - refined_time) / matrix_time : 0.0,
      r.transfers, r.faster, r.from_cache,
      !r.resequenced ? std::string("sparse matrix: re-timed, not re-sequenced")
      : r.converged
          ? fmt::format("the tour settled after {} re-sequencing round(s), {} change(s)", r.rounds, r.tour_changes)
          : fmt::format("stopped at the cap of {} re-sequencing rounds, {} change(s)", kRefineRounds, r.tour_changes),
      r.seconds);
}

}  // namespace robotour
