#include "engine/mpi/mpi_comm.hpp"

#include <fmt/format.h>

#include <thread>

namespace robotour::mpi {

void check(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int len = 0;
  MPI_Error_string(rc, text, &len);
  throw MpiError(fmt::format("{}: {}", what, std::string(text, static_cast<std::size_t>(len))));
}

// Ipopt's sequential MUMPS (libdmumps_seq, libmumps_common_seq) exports stand-ins for MPI_Init,
// MPI_Comm_rank, MPI_Finalize and MPI_Wtime, and it is loaded before libmpi, so those four names
// would bind to the stand-ins (every rank would be rank 0). Their PMPI_ twins, which every MPI
// library provides, reach the real MPI. The other MPI names are not shadowed.
int world_rank() {
  int r = 0;
  check(PMPI_Comm_rank(MPI_COMM_WORLD, &r), "MPI_Comm_rank");
  return r;
}

void finalize() { PMPI_Finalize(); }

int world_size() {
  int s = 1;
  check(MPI_Comm_size(MPI_COMM_WORLD, &s), "MPI_Comm_size");
  return s;
}

void Backoff::pause() {
  // Spinning this many times (each poll is an MPI call of a microsecond or so) before sleeping.
  constexpr int kSpins = 64;
  if (++calls_ <= kSpins) return;
  const auto sleep = std::min<std::chrono::microseconds>(kMaxPause, std::chrono::microseconds(10 * (calls_ - kSpins)));
  std::this_thread::sleep_for(sleep);
}

void wait(MPI_Request& request) {
  Backoff backoff;
  int done = 0;
  while (true) {
    check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done) return;
    backoff.pause();
  }
}

std::optional<Arrived> probe_now(int source, int tag) {
  int flag = 0;
  MPI_Status status;
  check(MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
  if (!flag) return std::nullopt;
  Arrived a;
  a.source = status.MPI_SOURCE;
  a.tag = status.MPI_TAG;
  check(MPI_Get_count(&status, MPI_BYTE, &a.bytes), "MPI_Get_count");
  return a;
}

Arrived probe_wait(int source, int tag) {
  Backoff backoff;
  while (true) {
    if (const auto a = probe_now(source, tag)) return *a;
    backoff.pause();
  }
}

Bytes receive(const Arrived& message) {
  Bytes bytes(static_cast<std::size_t>(message.bytes));
  // Only the main thread talks MPI (MPI_THREAD_FUNNELED), so the probed message is still the
  // first one from that source with that tag.
  check(MPI_Recv(bytes.data(), message.bytes, MPI_BYTE, message.source, message.tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv");
  return bytes;
}

void send(const Bytes& bytes, int dest, int tag) {
  MPI_Request request;
  check(MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD, &request), "MPI_Isend");
  wait(request);
}

void PendingSends::start(Bytes bytes, int dest, int tag) {
  sends_.push_back(std::make_unique<Send>(Send{std::move(bytes), MPI_REQUEST_NULL}));
  Send& s = *sends_.back();
  check(MPI_Isend(s.bytes.data(), static_cast<int>(s.bytes.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD, &s.request),
        "MPI_Isend");
}

void PendingSends::progress() {
  std::size_t kept = 0;
  for (auto& s : sends_) {
    int done = 0;
    check(MPI_Test(&s->request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (!done) sends_[kept++] = std::move(s);
  }
  sends_.resize(kept);
}

void PendingSends::finish() {
  for (auto& s : sends_) wait(s->request);
  sends_.clear();
}

PendingSends::~PendingSends() {
  // Sends are still outstanding only when an error unwinds, and the job is then aborted: the
  // buffers are deliberately leaked rather than freed under a send that may still read them.
  for (auto& s : sends_) static_cast<void>(s.release());
}

}  // namespace robotour::mpi
