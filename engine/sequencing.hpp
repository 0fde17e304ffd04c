#pragma once
// The sequencing stage: the minimum-time tour (island GA over the time matrix) and the source
// paper's two baselines (minimum task-space distance, minimum joint-space angular travel), all
// three timed on the same verified transfer matrix.
#include <string>
#include <vector>

#include "engine/transfer_matrix.hpp"
#include "solvers/tour/ga/ga.hpp"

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
};

struct SequencingOutcome {
  MethodTour min_time, min_distance, min_angle;
  GaResult ga;  // the min_time GA run (convergence, stop reason, generations)
  double seconds = 0;
};

// Throws InfeasibleError when no tour with finite time exists. Under mpirun the GA islands are
// spread over the ranks, each using `threads` TBB threads (0 = all its cores).
SequencingOutcome sequence_tours(const std::vector<Vec3>& points, const std::vector<Configuration>& configs,
                                 const TransferMatrix& matrix, const TourOptions& tour, const GaSettings& ga,
                                 int threads = 0);

// Times a fixed tour (order + configurations) on the matrix.
MethodTour evaluate_tour(const std::string& method, const std::vector<int>& order, const std::vector<int>& configs,
                         const TransferMatrix& matrix, bool closed);

}  // namespace robotour
