#pragma once
// What the session needs from the two distributed stages, and what they need from the session.
#include "engine/mpi/wire.hpp"

namespace robotour::mpi {

// Worker side of a Command::matrix / Command::tour order (payload already past the command byte).
void serve_matrix(wire::Reader& order);
void serve_tour(wire::Reader& order);

// Sends `order` to every other rank (kTagCommand).
void broadcast_order(const wire::Bytes& order);

// Marks rank 0 being inside a distributed stage: if an exception leaves the stage, the other
// ranks may be waiting for messages that never come, so the session aborts the job instead of
// telling them to quit.
class StageGuard {
 public:
  StageGuard();
  ~StageGuard();
  StageGuard(const StageGuard&) = delete;
  StageGuard& operator=(const StageGuard&) = delete;

 private:
  int uncaught_;
};

}  // namespace robotour::mpi
