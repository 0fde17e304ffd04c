#pragma once
// The sequencer of docs/sequencer.md: an island-model memetic GA over cluster orders.
//  - Islands evolve in parallel on the TBB pool (the caller sets the thread count with
//    tbb::global_control) in epochs of `migration_interval` generations; between epochs the best
//    `migrants` of island i replace the worst of island i+1 (ring). Each island has its own RNG
//    seeded from (seed, island), so a run stopped by generations or stall is bit-identical for any
//    thread count, and for any spread of the islands over processes (GaSettings::exchange). The
//    time limit and the target are checked between generations (and the time limit at epoch
//    boundaries and between the fresh genomes of a (re)filled population, which at 10⁴
//    clusters alone can outlast the limit), so runs they stop depend on timing.
//  - Plain TSP (one node per cluster): edge assembly crossover (EAX) on the symmetric working
//    problem (asymmetric matrices through the 2n-node embedding), population made of 2-opt +
//    Or-opt local optima; a converged island keeps its best and restarts from fresh local optima.
//  - Generalised TSP: chromosome = cluster order, nodes decoded exactly by the layered DP; EAX
//    (on the parents' node choice) or order crossover, then local search on the chosen nodes and
//    re-decoding until neither improves; double-bridge mutation.
//  - Seeded with the nearest-neighbour tour and the supplied tours: the result is never worse
//    than a supplied seed. Tiny problems are solved exactly by Held–Karp (stop_reason "exact").
#include <string>
#include <vector>

#include "solvers/tour/cluster_decoder.hpp"
#include "solvers/tour/ga/ga_migration.hpp"
#include "solvers/tour/ga/ga_settings.hpp"
#include "solvers/tour/ga/ga_symmetric_tsp.hpp"
#include "solvers/tour/tour_problem.hpp"

namespace robotour {

struct GaResult {
  Tour best;
  std::string stop_reason;  // "generations" | "stall" | "time_limit" | "target" | "target_gap" | "exact" | "interrupted"
  int generations = 0;
  double seconds = 0.0;
  // [island][g]: island's best cost after g generations (g = 0: initial population). Exact for
  // tours without forbidden transfers (those count a large finite penalty here).
  std::vector<std::vector<double>> convergence;
  // At each epoch boundary (where every island's history is gathered and the stopping rules are
  // read): its generation and the wall-clock seconds since the GA started. With `convergence` it
  // gives the best cost over time, the gap-over-time figure of the report; only the seconds
  // depend on the machine.
  std::vector<int> epoch_generations;
  std::vector<double> epoch_seconds;
};

GaResult solve_tour(const TourProblem& problem, const GaSettings& settings, const std::vector<Tour>& seeds = {});

// The plain-TSP GA directly on a symmetric working problem, e.g. the planar form of a large
// instance that has no TourProblem matrix (ga_symmetric_tsp.hpp). Seeds are city tours. The
// result's order and nodes are the city tour from city 0; Held–Karp is never used.
GaResult solve_symmetric_tsp(const SymmetricTsp& tsp, const GaSettings& settings,
                             const std::vector<std::vector<int>>& seeds = {});

}  // namespace robotour
