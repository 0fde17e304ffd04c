#include "engine/mpi/mpi_island_exchange.hpp"

#include <fmt/format.h>

#include "engine/mpi/mpi_comm.hpp"
#include "engine/mpi/protocol.hpp"
#include "engine/mpi/wire.hpp"

namespace robotour::mpi {

MpiIslandExchange::MpiIslandExchange() : rank_(world_rank()), size_(world_size()) {}

std::vector<int> MpiIslandExchange::owned_islands(int n_islands) {
  n_islands_ = n_islands;
  owned_ = islands_of_process(n_islands, size_, rank_);
  return owned_;
}

EpochView MpiIslandExchange::gather(const EpochReport& mine) {
  wire::Writer w;
  for (std::size_t j = 0; j < owned_.size(); ++j) {
    w.pods(mine.history[j]);
    w.pod(mine.best_costs[j]);
  }
  w.pod(mine.votes);
  const wire::Bytes& out = w.bytes();
  int length = static_cast<int>(out.size());
  std::vector<int> lengths(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_), 0);
  MPI_Request request;
  check(MPI_Iallgather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, MPI_COMM_WORLD, &request), "MPI_Iallgather");
  wait(request);
  for (int p = 1; p < size_; ++p)
    offsets[static_cast<std::size_t>(p)] = offsets[static_cast<std::size_t>(p - 1)] + lengths[static_cast<std::size_t>(p - 1)];
  wire::Bytes all(static_cast<std::size_t>(offsets.back() + lengths.back()));
  check(MPI_Iallgatherv(out.data(), length, MPI_BYTE, all.data(), lengths.data(), offsets.data(), MPI_BYTE, MPI_COMM_WORLD,
                        &request),
        "MPI_Iallgatherv");
  wait(request);

  EpochView view;
  view.history.resize(static_cast<std::size_t>(n_islands_));
  view.best_costs.resize(static_cast<std::size_t>(n_islands_));
  for (int p = 0; p < size_; ++p) {
    const auto begin = all.begin() + offsets[static_cast<std::size_t>(p)];
    const wire::Bytes part(begin, begin + lengths[static_cast<std::size_t>(p)]);
    wire::Reader r(part);
    for (int i : islands_of_process(n_islands_, size_, p)) {
      view.history[static_cast<std::size_t>(i)] = r.pods<double>();
      view.best_costs[static_cast<std::size_t>(i)] = r.pod<double>();
    }
    const EpochVotes v = r.pod<EpochVotes>();
    view.votes.target_hit = view.votes.target_hit || v.target_hit;
    view.votes.time_up = view.votes.time_up || v.time_up;
    view.votes.stop = view.votes.stop || v.stop;
  }
  return view;
}

std::vector<std::vector<Genome>> MpiIslandExchange::migrate(const std::vector<std::vector<Genome>>& emigrants) {
  const int n = n_islands_;
  std::vector<std::vector<Genome>> incoming(owned_.size());
  std::vector<std::vector<Genome>> here(static_cast<std::size_t>(n));  // migrants that stay on this rank
  PendingSends sends;
  for (std::size_t j = 0; j < owned_.size(); ++j) {
    const int to = (owned_[j] + 1) % n;
    const int dest = process_of_island(n, size_, to);
    if (dest == rank_) {
      here[static_cast<std::size_t>(to)] = emigrants[j];
      continue;
    }
    wire::Writer w;
    wire::put(w, emigrants[j]);
    sends.start(w.take(), dest, kTagMigrants + to);
  }
  for (std::size_t j = 0; j < owned_.size(); ++j) {
    const int i = owned_[j];
    const int source = process_of_island(n, size_, (i + n - 1) % n);
    if (source == rank_) {
      incoming[j] = std::move(here[static_cast<std::size_t>(i)]);
      continue;
    }
    const wire::Bytes m = receive(probe_wait(source, kTagMigrants + i));
    wire::Reader r(m);
    incoming[j] = wire::get_genomes(r);
  }
  sends.finish();
  return incoming;
}

std::vector<int> MpiIslandExchange::share_cycle(int island, const std::vector<int>& cycle_if_owned) {
  const int owner = process_of_island(n_islands_, size_, island);
  std::int64_t length = owner == rank_ ? static_cast<std::int64_t>(cycle_if_owned.size()) : 0;
  MPI_Request request;
  check(MPI_Ibcast(&length, 1, MPI_INT64_T, owner, MPI_COMM_WORLD, &request), "MPI_Ibcast");
  wait(request);
  std::vector<int> cycle = owner == rank_ ? cycle_if_owned : std::vector<int>(static_cast<std::size_t>(length));
  check(MPI_Ibcast(cycle.data(), static_cast<int>(length), MPI_INT, owner, MPI_COMM_WORLD, &request), "MPI_Ibcast");
  wait(request);
  return cycle;
}

}  // namespace robotour::mpi
