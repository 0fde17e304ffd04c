#pragma once
// The settings of the GA sequencer (ga.hpp), with their defaults: the one place they are declared.
// The job file's `sequence:` section holds a GaSettings (io/job_file.hpp, SequenceConfig::ga), and
// the field table ga_fields.hpp lists every member for the parser, the echo of `validate` and the
// MPI wire. A new setting gets its default here and an entry in that table.
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>

namespace robotour {

class IslandExchange;  // ga_migration.hpp

struct GaSettings {
  int islands = 4;
  int population = 64;            // per island
  int generations = 2000;
  int stall_generations = 300;    // stop when the global best has not improved for this many
  int migration_interval = 50;
  int migrants = 2;
  double time_limit = 60;         // seconds, checked between generations
  std::uint64_t seed = 1;
  int children = 30;              // EAX children tried per pair of parents
  // Held–Karp instead of the GA up to this many clusters when its DP is cheap (≤ 2·10⁷
  // transitions); 0 = always run the GA (≤ 3 clusters are always solved exactly).
  int exact_max_clusters = 12;
  // Stop (stop_reason "target") as soon as an island holds a tour this good (benchmarks).
  double target_cost = -std::numeric_limits<double>::infinity();
  // Stop (stop_reason "target_gap") at the first epoch boundary where the best tour is within
  // this fraction of `lower_bound` (cost ≤ lower_bound · (1 + target_gap)); 0 = no target. It is
  // decided on the gathered global best at epoch boundaries, never on wall time, so it stops at
  // the same generation for any thread or rank count. `lower_bound` ≤ every tour's cost (in the
  // reported units; tour_lower_bound.hpp); the rule is off unless it is positive and finite.
  double target_gap = 0.0;
  // Rounds of a sparse job's min_time lower bound that solve exactly the estimated pairs its
  // 1-tree could take (priced_lower_bound, tour_lower_bound.hpp): each round is a full ascent and
  // up to a few transfers per point; 0 keeps the estimates, a far looser bound on plane jobs that
  // costs no transfer. On the 1,000-point plane job the tenth round still raised the bound by
  // 0.07 % (gap 0.63 %; bench/log/tsp.md, "Pricing the 1-tree's estimated pairs").
  int bound_rounds = 10;
  double lower_bound = -std::numeric_limits<double>::infinity();
  // Set by the caller (e.g. on SIGINT) to stop at the next epoch boundary: stop_reason "interrupted".
  const std::atomic<bool>* stop = nullptr;
  // Called after the initial populations and after every epoch with the generation, the seconds
  // since the start and the best cost so far (progress lines, gap-against-time benchmarks).
  std::function<void(int generation, double seconds, double best)> on_epoch;
  // Which islands this process evolves and how they meet other processes' at epoch boundaries
  // (engine/mpi/ spreads them over MPI ranks); nullptr: all islands here.
  IslandExchange* exchange = nullptr;
};

}  // namespace robotour
