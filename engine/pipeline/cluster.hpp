#pragma once
// This process's place in a cluster run, and the two stages that use the other ranks.
//
// `mpirun -n R robotour run JOB.yaml` starts R copies of robotour. Rank 0 runs the command as
// usual: it reads the job and the cache, plans, writes every output and prints every line. The
// other ranks never parse the command line: they wait for rank 0's orders (a transfer matrix to
// help with, a GA to take islands of, or quit) and get everything they need in the messages, so
// they need no job file and no cache. Built without ROBOTOUR_MPI, or started without an MPI
// launcher, robotour is one process of one rank and these functions do the plain local work.
#include <functional>
#include <vector>

#include "engine/pipeline/progress.hpp"
#include "solvers/collision/cell_model.hpp"
#include "solvers/tour/ga/ga.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

// Starts MPI (MPI_THREAD_FUNNELED: only the main thread calls MPI, TBB's threads never do) when
// the process was started by an MPI launcher, and finalises it on destruction.
class ClusterSession {
 public:
  ClusterSession(int& argc, char**& argv);
  ~ClusterSession();
  ClusterSession(const ClusterSession&) = delete;
  ClusterSession& operator=(const ClusterSession&) = delete;

  // Ranks ≠ 0: follows rank 0's orders until it says quit; returns this process's exit code.
  int serve();
  // Rank 0, after its command: tells the other ranks to quit. If the command ended by an
  // exception while the other ranks were inside a distributed stage, the whole job is aborted
  // instead (MPI_Abort with the exit code), so that no rank waits forever.
  void release(int exit_code);
};

int cluster_rank();  // 0 without MPI
int cluster_size();  // 1 without MPI

// A directed pair subproblem: the two configurations.
struct PairQuery {
  JointVec qa, qb;
};

// Receives finished pairs on the calling thread: `indices` into the query list and their results.
using PairSink = std::function<void(const std::vector<std::size_t>& indices, const std::vector<TransferResult>& results)>;

struct PairSolveOptions {
  std::size_t batch_size = 64;  // pairs per batch handed to a rank (and per sink call)
  int threads = 0;              // TBB threads per rank (0 = all cores)
  Progress* progress = nullptr; // advanced for every finished pair of every rank
};

// Solves `queries` over all ranks (rank 0 included), batches handed out as ranks ask for work,
// and passes each finished batch to `sink` on rank 0. Stops handing out work once an interrupt
// is requested; returns true when every query was solved.
bool solve_pairs_on_cluster(const RobotModel& model, const CellModel& cell,
                            const TransferSettings& settings, const std::vector<PairQuery>& queries,
                            const PairSolveOptions& options, const PairSink& sink);

// solve_tour with the islands spread over all ranks (the result is identical to solve_tour's);
// `threads` as in PairSolveOptions. One rank: solve_tour itself.
GaResult solve_tour_on_cluster(const TourProblem& problem, const GaSettings& settings, const std::vector<Tour>& seeds,
                               int threads);

}  // namespace robotour
