#pragma once
// A tour's motion: its transfers in order, each sampled in time by the trajectory sampler and run
// back to back. One walk serves trajectory.csv and /trajectory (the min_time tour, every sampled
// quantity), the baselines' motion in results.h5 (positions and tip only, for the viewer) and
// `robotour export` (any tour, at any rate, from the transfers results.h5 stores per tour).
#include <cstdint>
#include <functional>
#include <vector>

#include "solvers/transfer/trajectory_sampler.hpp"

namespace robotour {

// One transfer of a tour: from qa to qb along the result's path (its slopes), in result.time.
struct TourLeg {
  JointVec qa, qb;
  TransferResult result;
  // The TOPP-RA grid of result's time law: 0 = the settings' grid (a matrix transfer); a refined
  // transfer's own grid otherwise (docs/tour_refinement.md).
  int grid = 0;
};

// Calls visit(leg index, sample) for every sample of every leg in order, sample.t counted from the
// tour's start: leg i's samples are offset by the times of legs 0..i−1. Each leg is sampled on its
// own grid (TourLeg::grid), the other settings as given. Consecutive legs share a
// time (the end of one and the start of the next, both at rest on the same configuration).
// Throws what sample_transfer throws (an infeasible leg is std::invalid_argument).
void for_each_tour_sample(const RobotModel& model, const std::vector<TourLeg>& legs, const TransferSettings& settings,
                          double rate_hz, const std::function<void(int, const TrajectorySample&)>& visit);

// Positions and tool tip of a sampled tour (what the viewer animates), flattened row by row.
struct TourMotion {
  std::vector<double> t;
  std::vector<std::int32_t> segment;
  std::vector<double> q;    // [samples, dof]
  std::vector<double> tip;  // [samples, 3]
};
TourMotion sample_motion(const RobotModel& model, const std::vector<TourLeg>& legs, const TransferSettings& settings,
                         double rate_hz);

}  // namespace robotour
