#pragma once
// The messages between rank 0 and the other ranks (MPI_COMM_WORLD, MPI_BYTE payloads laid out by
// engine/mpi/wire.hpp).
//   kTagCommand     0 → r   a Command byte, then its payload; r obeys, then waits for the next
//   kTagWorkRequest r → 0   "send me a batch" (a worker sends kPrefetch of these to start)
//   kTagBatch       0 → r   first, last (pair indices) and the pairs; first == last: no more work
//   kTagResults     r → 0   first, last, a done flag and result per pair; also asks for the next batch
//   kTagWorkerError r → 0   a message: the worker cannot take part (rank 0 stops the job)
//   kTagMigrants+i  r → r'  ring migrants for island i (GA)
#include <cstdint>

namespace robotour::mpi {

inline constexpr int kTagCommand = 1;
inline constexpr int kTagWorkRequest = 2;
inline constexpr int kTagBatch = 3;
inline constexpr int kTagResults = 4;
inline constexpr int kTagWorkerError = 5;
inline constexpr int kTagMigrants = 1000;  // + destination island (≤ 256 islands: far below MPI_TAG_UB ≥ 32767)

enum class Command : std::uint8_t { quit = 0, matrix = 1, tour = 2 };

// Batches a worker holds at once: one being solved and one waiting, so that it never idles
// while rank 0 is busy with its own share.
inline constexpr int kPrefetch = 2;

}  // namespace robotour::mpi
