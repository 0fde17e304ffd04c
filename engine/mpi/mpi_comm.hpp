#pragma once
// The few MPI calls robotour makes, checked (MPI_ERRORS_RETURN: a failed call throws MpiError
// naming the call instead of aborting) and waited for by polling with a short sleep, so that a
// rank waiting for others neither burns a core (ranks share nodes with TBB threads) nor misses an
// interrupt request.
#include <mpi.h>

#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace robotour::mpi {

using Bytes = std::vector<char>;

struct MpiError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws MpiError("<what>: <MPI's error string>") unless rc is MPI_SUCCESS.
void check(int rc, const char* what);

int world_rank();
int world_size();
void finalize();

// Sleeps a little longer each time it is called since the last reset: first spins (a message
// is usually just about to arrive), then sleeps up to kMaxPause.
class Backoff {
 public:
  static constexpr std::chrono::microseconds kMaxPause{1000};  // ≤ 1 ms added latency per wait
  void pause();
  void reset() { calls_ = 0; }

 private:
  int calls_ = 0;
};

// Blocks (polling) until the request completes.
void wait(MPI_Request& request);

// A message that has arrived (probed) and can be received.
struct Arrived {
  int source = 0, tag = 0;
  int bytes = 0;
};
std::optional<Arrived> probe_now(int source, int tag);
Arrived probe_wait(int source, int tag);
Bytes receive(const Arrived& message);

// Sends and waits for completion.
void send(const Bytes& bytes, int dest, int tag);

// Sends that complete in the background; the owner calls progress() now and then and finish()
// before the buffers may go. Keeps rank 0 from stalling on a worker that is busy solving.
class PendingSends {
 public:
  void start(Bytes bytes, int dest, int tag);
  void progress();  // frees completed sends
  void finish();    // waits for all
  ~PendingSends();

 private:
  struct Send {
    Bytes bytes;
    MPI_Request request;
  };
  std::vector<std::unique_ptr<Send>> sends_;
};

}  // namespace robotour::mpi
