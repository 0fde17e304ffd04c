// ClusterSession under MPI: start-up, the worker ranks' order loop, and the end of the job.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <exception>
#include <iostream>

#include "engine/mpi/mpi_comm.hpp"
#include "engine/mpi/protocol.hpp"
#include "engine/mpi/stages.hpp"
#include "engine/pipeline/cluster.hpp"
#include "engine/pipeline/run_outcome.hpp"
#include "engine/pipeline/signals.hpp"

namespace robotour {

namespace {

bool g_active = false;       // MPI_Init_thread was called
int g_rank = 0, g_size = 1;
bool g_stage_broken = false;  // an exception left a distributed stage on rank 0

// Open MPI's mpirun sets OMPI_COMM_WORLD_SIZE; PMIx (srun --mpi=pmix, prterun) sets PMIX_RANK;
// other launchers (srun --mpi=pmi2, Hydra) set PMI_RANK. Without any of them this is a plain run
// and MPI is never started, so behaviour (and start-up time) is that of a build without MPI.
bool launched_by_mpi() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(var) != nullptr) return true;
  return false;
}

}  // namespace

ClusterSession::ClusterSession(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  int provided = 0;
  mpi::check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  g_active = true;
  // Errors come back as codes (thrown as MpiError with the call's name) instead of aborting.
  mpi::check(MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN), "MPI_Comm_set_errhandler");
  if (provided < MPI_THREAD_FUNNELED)
    throw mpi::MpiError("this MPI library does not support MPI_THREAD_FUNNELED, which robotour needs (TBB threads "
                        "run beside the main thread, and only the main thread calls MPI)");
  g_rank = mpi::world_rank();
  g_size = mpi::world_size();
  if (g_rank != 0) {
    spdlog::set_pattern(fmt::format("[rank {}] [%l] %v", g_rank));
    spdlog::set_level(spdlog::level::warn);  // progress and log lines come from rank 0
    silence_interrupt_notice();
  }
}

ClusterSession::~ClusterSession() {
  if (g_active) mpi::finalize();
}

int ClusterSession::serve() {
  InterruptGuard guard;  // an interrupt ends the current batch early; rank 0 decides what follows
  try {
    while (true) {
      const wire::Bytes order = mpi::receive(mpi::probe_wait(0, mpi::kTagCommand));
      wire::Reader r(order);
      switch (r.pod<mpi::Command>()) {
        case mpi::Command::quit:
          return kExitOk;
        case mpi::Command::matrix:
          mpi::serve_matrix(r);
          break;
        case mpi::Command::tour:
          mpi::serve_tour(r);
          break;
        default:
          throw wire::WireError("unknown order from rank 0");
      }
    }
  } catch (const std::exception& e) {
    std::cerr << fmt::format("robotour: rank {}: internal error: {}\n", g_rank, e.what());
    MPI_Abort(MPI_COMM_WORLD, kExitInternal);
    return kExitInternal;
  }
}

void ClusterSession::release(int exit_code) {
  if (!g_active || g_rank != 0 || g_size == 1) return;
  if (g_stage_broken) {
    std::cerr << "robotour: stopping every rank (rank 0 left a distributed stage on an error)\n";
    MPI_Abort(MPI_COMM_WORLD, exit_code == kExitOk ? kExitInternal : exit_code);
    return;
  }
  wire::Writer w;
  w.pod(mpi::Command::quit);
  mpi::broadcast_order(w.bytes());
}

int cluster_rank() { return g_rank; }
int cluster_size() { return g_size; }

namespace mpi {

void broadcast_order(const wire::Bytes& order) {
  PendingSends sends;
  for (int r = 1; r < g_size; ++r) sends.start(order, r, kTagCommand);
  sends.finish();
}

StageGuard::StageGuard() : uncaught_(std::uncaught_exceptions()) {}
StageGuard::~StageGuard() {
  if (std::uncaught_exceptions() > uncaught_) g_stage_broken = true;
}

}  // namespace mpi

}  // namespace robotour
