#pragma once
// Reduction of every sequencing variant to a closed tour without a fixed start (docs/sequencer.md: the
// usual dummy-node reduction), so the GA machinery only ever sees cycles.
//  - closed tours: unchanged (a fixed start only decides how the cycle is listed);
//  - open paths: one dummy cluster of one node, free transfers to and from it. A fixed start on a
//    symmetric matrix gives the dummy↔start edges a bonus −P large enough that every good cycle
//    uses one, which keeps the matrix symmetric; on an asymmetric matrix dummy→non-start is
//    forbidden instead.
#include <vector>

#include "solvers/tour/tour_problem.hpp"

namespace robotour {

struct ClosedReduction {
  TourProblem closed;      // closed, start_cluster = -1
  int dummy_cluster = -1;  // -1 when the original is already closed
  double offset = 0.0;     // original cost = closed cost + offset (for cycles that honour the start)
};

ClosedReduction reduce_to_closed(const TourProblem& original);

// Cluster order of the original problem read off a cycle of the reduced one: the dummy removed,
// the path read from the start (open tours), rotated to the canonical start (closed tours).
std::vector<int> original_order(const ClosedReduction& reduction, const TourProblem& original,
                                const std::vector<int>& cycle);

// The reduced cycle of an original cluster order (the dummy inserted in front for open tours).
std::vector<int> reduced_cycle(const ClosedReduction& reduction, const std::vector<int>& order);

}  // namespace robotour
