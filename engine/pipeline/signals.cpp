#include "engine/pipeline/signals.hpp"

#include <atomic>
#include <csignal>
#include <unistd.h>

#include "engine/pipeline/cluster.hpp"

namespace robotour {

namespace {
std::atomic<bool> g_interrupted{false};
std::atomic<bool> g_quiet{false};
struct sigaction g_old_int, g_old_term, g_old_usr1;

void on_signal(int sig) {
  if (g_interrupted.exchange(true)) {  // second signal: the user really wants out
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  if (g_quiet.load()) return;
  static const char msg[] = "\nrobotour: interrupt received; finishing the current batch (signal again to abort)\n";
  [[maybe_unused]] auto n = write(STDERR_FILENO, msg, sizeof msg - 1);
}
}  // namespace

InterruptGuard::InterruptGuard() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
  if (cluster_size() > 1) sigaction(SIGUSR1, &sa, &g_old_usr1);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
  if (cluster_size() > 1) sigaction(SIGUSR1, &g_old_usr1, nullptr);
}

bool interrupt_requested() { return g_interrupted.load(std::memory_order_relaxed); }
const std::atomic<bool>& interrupt_flag() { return g_interrupted; }
void request_interrupt() { g_interrupted.store(true); }
void clear_interrupt() { g_interrupted.store(false); }
void silence_interrupt_notice() { g_quiet.store(true); }

}  // namespace robotour
