// robotour command-line entry point: all wiring lives in engine/cli/cli.cpp. Under mpirun, rank 0
// runs the command and the other ranks serve it (engine/pipeline/cluster.hpp).
#include <exception>
#include <iostream>

#include "engine/cli/cli.hpp"
#include "engine/pipeline/cluster.hpp"

int main(int argc, char** argv) {
  try {
    robotour::ClusterSession session(argc, argv);
    if (robotour::cluster_rank() != 0) return session.serve();
    const int rc = robotour::run_cli(argc, argv);
    session.release(rc);
    return rc;
  } catch (const std::exception& e) {  // MPI failed to start or to end
    std::cerr << "robotour: internal error: " << e.what() << "\n";
    return robotour::kExitInternal;
  }
}
