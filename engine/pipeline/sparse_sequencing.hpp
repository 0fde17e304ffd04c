#pragma once
// The sequencing stage on a sparse transfer matrix without any n² storage (docs/sequencer.md):
// one configuration per point, a closed tour and a model without friction, so that every held
// pair's time is the same both ways and the plain-TSP GA (EAX, 2-opt, Or-opt on neighbour lists)
// runs on the sparse symmetric form. The baselines are computed on their own sparse forms
// (distance and angular travel from coordinates, neighbour lists from k-d trees); every transfer
// any of the three tours needs outside the candidate set is solved on demand before it is timed.
// Other sparse jobs without friction (ik: all, open tours, fixed starts) go to
// sequence_sparse_clustered: the clustered GA on sparse node costs (solvers/tour/sparse_costs.hpp),
// again with no n² storage. Only friction (asymmetric times) still needs the node matrix.
#include <vector>

#include "engine/pipeline/sequencing.hpp"

namespace robotour {

// True when sequence_sparse_plain can sequence this job: one configuration per point (listed in
// point order), a closed tour, and every held pair solved with the same time both ways.
bool sparse_plain_applies(const std::vector<Configuration>& configs, const TourOptions& tour, const TransferMatrix& matrix);

SequencingOutcome sequence_sparse_plain(const std::vector<Vec3>& points, const std::vector<Configuration>& configs,
                                        TransferMatrix& matrix, const TourOptions& tour, const GaSettings& ga,
                                        const SolveOnDemand& solve_on_demand);

// Several configurations per point, open tours and fixed starts on the sparse matrix: the
// baselines and the min_time tour by the clustered GA on sparse node costs, every pair a tour
// needs outside the matrix solved on demand before it is timed.
SequencingOutcome sequence_sparse_clustered(const std::vector<Vec3>& points, const std::vector<Configuration>& configs,
                                            TransferMatrix& matrix, const TourOptions& tour, const GaSettings& ga,
                                            const SolveOnDemand& solve_on_demand);

}  // namespace robotour
