#pragma once
// IslandExchange over MPI_COMM_WORLD: island blocks per rank (islands_of_process), the epoch
// report all-gathered, ring migrants sent point to point to the rank owning the next island, and
// the final best cycle broadcast by its owner. Every rank calls the collectives in the same
// order because every rank runs the same solve_tour on the same data.
#include "solvers/tour/ga/ga_migration.hpp"

namespace robotour::mpi {

class MpiIslandExchange final : public IslandExchange {
 public:
  MpiIslandExchange();
  std::vector<int> owned_islands(int n_islands) override;
  EpochView gather(const EpochReport& mine) override;
  std::vector<std::vector<Genome>> migrate(const std::vector<std::vector<Genome>>& emigrants) override;
  std::vector<int> share_cycle(int island, const std::vector<int>& cycle_if_owned) override;

 private:
  int rank_, size_;
  int n_islands_ = 0;
  std::vector<int> owned_;
};

}  // namespace robotour::mpi
