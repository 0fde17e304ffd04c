// ClusterSession and the distributed stages in a build without MPI: one process, rank 0 of 1.
#include "engine/pipeline/cluster.hpp"
#include "engine/pipeline/pair_batch.hpp"

namespace robotour {

ClusterSession::ClusterSession(int&, char**&) {}
ClusterSession::~ClusterSession() = default;
int ClusterSession::serve() { return 0; }
void ClusterSession::release(int) {}

int cluster_rank() { return 0; }
int cluster_size() { return 1; }

bool solve_pairs_on_cluster(const RobotModel& model, const CellModel& cell,
                            const TransferSettings& settings, const std::vector<PairQuery>& queries,
                            const PairSolveOptions& options, const PairSink& sink) {
  return solve_pairs_locally(model, cell, settings, queries, options, sink);
}

GaResult solve_tour_on_cluster(const TourProblem& problem, const GaSettings& settings, const std::vector<Tour>& seeds,
                               int) {
  return solve_tour(problem, settings, seeds);
}

}  // namespace robotour
