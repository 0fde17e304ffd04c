#pragma once
// Tour refinement (docs/tour_refinement.md): after sequencing, the tours' transfers are re-timed on
// the sharp grid (TransferRefiner: the same certified path, TOPP-RA on a finer grid, verified as
// every candidate is), the min_time tour is re-sequenced on the matrix with those refined times in
// place of their matrix entries, and the two steps repeat until the tour no longer changes. A
// refined time is never above its matrix time, and a round keeps a new tour only when it is
// faster on the refined times, so the refined min_time tour is never slower than the matrix one.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "engine/pipeline/run_outcome.hpp"
#include "engine/pipeline/sequencing.hpp"
#include "engine/pipeline/transfer_matrix.hpp"
#include "solvers/transfer/transfer_refiner.hpp"

namespace robotour {

struct JobPlan;
struct RunRecord;
class TransferCache;

// Re-sequencing rounds at most. Every kept round is strictly faster and adds refined pairs, so the
// loop ends on its own; the cap bounds its cost (one GA run per round) for the rare tour that
// keeps changing by a few refined microseconds: on task25/task100 the tour settles in one or two
// rounds (bench/RESULTS.md, "Tour refinement in the engine"), and the whole refinement gains
// ~0.2 %.
inline constexpr int kRefineRounds = 4;

// Besides its own transfers, each configuration of the min_time tour has its transfers to and from
// this many configurations refined, the fastest on the matrix: the pairs a local search over the
// tour (2-opt, Or-opt) joins it by. The re-sequencing GA then weighs a refined tour against
// refined alternatives, not against matrix times that the sharp grid would lower too. The same
// number as the sparse matrix's default candidate successors (sequence.candidates), for the same
// reason: a good tour joins each point to one of its few nearest. Refining a pair costs ~0.2 ms
// (bench/RESULTS.md, "Free-path reference and sharp grid"), so the neighbours cost far less than
// one re-sequencing GA run.
inline constexpr int kRefineNeighbours = 8;

// The refined transfers of a run by matrix slot: every transfer of the three reported tours and,
// on a dense matrix, the neighbours of the min_time tour's configurations.
struct RefinedTransfers {
  std::map<std::size_t, RefinedTransfer> by_slot;
  const RefinedTransfer* find(std::size_t slot) const {
    const auto it = by_slot.find(slot);
    return it == by_slot.end() ? nullptr : &it->second;
  }
};

struct RefinementSummary {
  int grid = 0;                       // transfer.refine_grid; 0: refinement off
  double matrix_time[3] = {0, 0, 0};  // min_time, min_distance, min_angle on the matrix times, before
  int rounds = 0;                     // re-sequencing GA runs
  bool converged = false;             // the tour stopped changing within kRefineRounds
  bool resequenced = false;           // false: a sparse matrix, whose tours are re-timed only
  int tour_changes = 0;               // rounds that kept a different, faster min_time tour
  std::size_t transfers = 0;          // distinct transfers re-timed (all tours and the neighbours)
  std::size_t faster = 0;             // of which the fine grid verified faster
  std::size_t from_cache = 0;         // of which the cache held the refined record
  double seconds = 0;                 // wall time of the refinement, re-sequencing included
};

// Inputs besides the run: everything is read from the job plan.
struct RefineJob {
  const JobPlan& plan;
  const TourOptions& tour;  // as sequenced (the home start included)
  TransferCache* cache;     // refined records are looked up here and, unless read-only, stored
  Caller caller;            // whom an interrupted refinement's message tells to rerun
};

// Refines run.tours in place (all three re-timed; min_time re-sequenced on a dense matrix), fills
// run.refined and run.refinement. run.matrix is left as it is: the matrix transfers.
void refine_run_tours(const RefineJob& job, RunRecord& run);

// One line for the console: the matrix and the refined min_time tour, rounds and cost.
std::string describe(const RefinementSummary& r, double refined_time);

}  // namespace robotour
