#pragma once
// SIGINT/SIGTERM handling for long batch work: the first signal asks the running stage to stop
// taking new work, finish what it has, persist it and exit 4 (resumable); a second one aborts.
// Under mpirun SIGUSR1 does the same: mpirun forwards SIGUSR1 to every rank, whereas on SIGINT or
// SIGTERM it stops the whole job itself (SIGTERM to the ranks, SIGKILL a second later, exit 1).
#include <atomic>

namespace robotour {

class InterruptGuard {
 public:
  InterruptGuard();   // installs the handlers
  ~InterruptGuard();  // restores the previous ones
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

bool interrupt_requested();
// The flag itself, for solvers that poll it (GaSettings::stop).
const std::atomic<bool>& interrupt_flag();
// For tests and for stages that want to simulate an interruption.
void request_interrupt();
void clear_interrupt();
// Worker ranks: no "interrupt received" notice (rank 0 prints it).
void silence_interrupt_notice();

}  // namespace robotour
