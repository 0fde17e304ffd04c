#pragma once
// Everything one run produced, gathered for the output writers (summary.json, trajectory.csv,
// results.h5) and the report. Plain data.
#include <string>
#include <vector>

#include "engine/output/tour_export.hpp"
#include "engine/output/tour_motion.hpp"
#include "engine/pipeline/refine_tour.hpp"
#include "engine/pipeline/sequencing.hpp"
#include "engine/pipeline/transfer_matrix.hpp"
#include "solvers/collision/cell_model.hpp"
#include "solvers/transfer/trajectory_sampler.hpp"

namespace robotour {

struct TourSample {
  int segment = 0;  // 0-based transfer index in the min_time tour
  TrajectorySample s;  // t is the time since the start of the tour
};

struct PhaseTimes {
  double ik_s = 0, matrix_s = 0, sequence_s = 0, total_s = 0;
  // Sparse only: choosing the candidates (part of matrix_s) and the on-demand transfers
  // (solved during sequencing, not counted in sequence_s).
  double candidates_s = 0, on_demand_s = 0;
};

struct RunRecord {
  std::string job, robot;
  RobotModel model;
  std::vector<Vec3> points;
  std::vector<Configuration> configs;
  CellModel cell;
  int dropped_for_collision = 0;  // configurations that collide at their task pose (robot cell)
  TransferMatrix matrix;
  MatrixStats stats;
  int candidates = 0;  // sparse: K (sequence.candidates); 0: dense
  SequencingOutcome tours;  // with tour refinement: the refined tours, timed on the refined transfers
  // Tour refinement (transfer.refine_grid; refinement.grid == 0: off, `refined` empty): the refined
  // transfers of the tours by matrix slot, and what the refinement did.
  RefinedTransfers refined;
  RefinementSummary refinement;
  bool closed = true;
  std::vector<TourSample> trajectory;
  double trajectory_rate = 500;
  // The baselines sampled like `trajectory` (positions and tip only); empty for a baseline tour
  // with an infeasible transfer.
  TourMotion min_distance_motion, min_angle_motion;
  TransferSettings transfer;  // the verification grid that export resamples with
  std::vector<ExportFormat> exports;  // output.export: the min_time tour, into <dir>/export/
  std::optional<double> export_rate;
  PhaseTimes timing;
  int threads = 1;
  std::uint64_t seed = 1;
};

}  // namespace robotour
