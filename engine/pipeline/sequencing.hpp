#pragma once
// The sequencing stage: the minimum-time tour (island GA over the time matrix) and the source
// paper's two baselines (minimum task-space distance, minimum joint-space angular travel), all
// three timed on the same verified transfer matrix.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/pipeline/transfer_matrix.hpp"
#include "solvers/robot/acceleration_bound.hpp"
#include "solvers/tour/ga/ga.hpp"
#include "solvers/tour/tour_lower_bound.hpp"
#include "solvers/tour/tour_gap.hpp"

namespace robotour {

struct MethodTour {
  std::string method;                  // min_time | min_distance | min_angle
  std::vector<int> order;              // 0-based point indices in visiting order
  std::vector<int> configs;            // 0-based configuration index at each position
  std::vector<double> transfer_times;  // closed: n transfers (last one returns to order[0]); open: n − 1
  std::vector<double> transfer_lengths;
  double total_time = 0, path_length = 0, angular_travel = 0;
};

struct TourOptions {
  bool closed = true;
  int start_point = -1;  // fixed first point, −1 = free
  // Joint speed limits (rad/s): the sparse clustered sequencer prices a pair it does not hold
  // from them (sparse_sequencing.hpp); empty: 1 rad/s per joint.
  Eigen::VectorXd velocity_limits;
  // The arm's certified acceleration bounds (solvers/robot/acceleration_bound.hpp): the sparse
  // sequencers' lower bound prices a pair it does not hold by the torque-aware transfer bound;
  // null: by the velocity-limit time alone. Never read by a GA, so tours do not depend on it.
  std::shared_ptr<const AccelerationMap> acceleration;
  // Exact transfer times for the sparse sequencers' lower bound: for each pair, its verified time
  // (solved or cached like a pair solved on demand, never put into the matrix the GA reads), or
  // NaN where none is known. The bound replaces the estimates of the pairs its 1-tree takes by
  // them (docs/lower_bounds.md, "Pricing the 1-tree's estimated pairs"); empty: estimates only.
  // Never read by a GA, so tours do not depend on it.
  std::function<std::vector<double>(const std::vector<ConfigPair>& pairs)> exact_times;
};

struct SequencingOutcome {
  MethodTour min_time, min_distance, min_angle;
  GaResult ga;  // the min_time GA run (convergence, stop reason, generations)
  TourGap gap;  // min_time's cost against the lower bound of the min_time problem
  double bound_seconds = 0;  // wall time of that bound (part of `seconds`)
  double seconds = 0;
};

// The lower bound of a min_time problem (whose costs are each pair's time or a value below it)
// and the GA settings that carry it for sequence.target_gap. The bound is computed before the
// GA, without random numbers and outside the GA's clock, so tours are the same with or without it.
struct BoundedGa {
  TourBound bound;
  double seconds = 0;
  GaSettings ga;
};
// `exact`: exact costs of the estimated pairs for the priced bound (tour_lower_bound.hpp).
BoundedGa bound_min_time(const TourProblem& bound_problem, const GaSettings& ga, const ExactCosts& exact = {});

// Adds `pairs` to a sparse matrix and solves them exactly (verified, cached) before returning;
// throws InterruptedError when interrupted. The sparse sequencer calls it for every transfer a
// tour needs outside the candidate set, so no reported number is an estimate.
using SolveOnDemand = std::function<void(TransferMatrix& matrix, const std::vector<ConfigPair>& pairs)>;

// A GA tour uses a pair outside a sparse matrix only when the held pairs admit no better tour;
// each on-demand round solves those pairs and reruns the GA from that tour. The reported tours
// are timed on solved pairs only in any case (a pair still missing counts +inf).
inline constexpr int kOnDemandRounds = 3;

// Throws InfeasibleError when no tour with finite time exists. Under mpirun the GA islands are
// spread over the ranks, each using `threads` TBB threads (0 = all its cores). A dense matrix is
// never changed; a sparse one grows by the pairs solved on demand (docs/sequencer.md).
SequencingOutcome sequence_tours(const std::vector<Vec3>& points, const std::vector<Configuration>& configs,
                                 TransferMatrix& matrix, const TourOptions& tour, const GaSettings& ga,
                                 int threads = 0, const SolveOnDemand& solve_on_demand = {});

// The pairs of a tour (nodes in visiting order) that `matrix` does not hold yet.
std::vector<ConfigPair> missing_tour_pairs(const TransferMatrix& matrix, const std::vector<int>& nodes, bool closed);

// The min_time GA's problem on a dense matrix: the held pairs' times as node costs (+inf for an
// infeasible pair or one the matrix does not hold), the tour's closure and start.
TourProblem time_tour_problem(const TransferMatrix& matrix, const std::vector<Configuration>& configs,
                              const TourOptions& tour);

// Times a fixed tour (order + configurations) on the matrix.
MethodTour evaluate_tour(const std::string& method, const std::vector<int>& order, const std::vector<int>& configs,
                         const TransferMatrix& matrix, bool closed);

}  // namespace robotour
