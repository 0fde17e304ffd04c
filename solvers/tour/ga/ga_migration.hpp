#pragma once
// Where the islands of one GA run live and how they meet at each synchronised epoch boundary.
// solve_tour() evolves only the islands this process owns; between epochs it reports their new
// convergence entries and stop votes, learns everybody's, and passes migrants round the ring
// (island i → island i + 1 mod n). Because every decision is taken on the same gathered data and
// each island keeps its own RNG, the result does not depend on how the islands are spread.
// LocalIslandExchange keeps all islands in this process (the default); engine/mpi/ implements
// the same contract over MPI ranks. solvers/ knows nothing of MPI.
#include <vector>

#include "solvers/tour/ga/ga_island.hpp"

namespace robotour {

// Stop conditions seen by one process; the exchange ORs them over all processes.
struct EpochVotes {
  bool target_hit = false;  // an island holds a tour at least as good as GaSettings::target_cost
  bool time_up = false;     // GaSettings::time_limit reached
  bool stop = false;        // GaSettings::stop was raised (e.g. SIGINT)
};

// What this process tells the others at an epoch boundary, for its own islands in owned order.
struct EpochReport {
  std::vector<std::vector<double>> history;  // convergence entries added since the last boundary
  std::vector<double> best_costs;            // each island's best_cost() now
  EpochVotes votes;
};

// The same for all islands, 0 … n − 1, identical on every process.
struct EpochView {
  std::vector<std::vector<double>> history;
  std::vector<double> best_costs;
  EpochVotes votes;  // OR over processes
};

class IslandExchange {
 public:
  virtual ~IslandExchange() = default;
  // Islands this process evolves, ascending; over all processes a partition of 0 … n − 1.
  virtual std::vector<int> owned_islands(int n_islands) = 0;
  // Every process calls this at the same boundaries (it is collective).
  virtual EpochView gather(const EpochReport& mine) = 0;
  // Ring migration, collective: `emigrants[j]` leave owned island j; returns, per owned island,
  // the emigrants of its ring predecessor.
  virtual std::vector<std::vector<Genome>> migrate(const std::vector<std::vector<Genome>>& emigrants) = 0;
  // Collective: the owner of `island` passes its best cycle, every process gets it.
  virtual std::vector<int> share_cycle(int island, const std::vector<int>& cycle_if_owned) = 0;
};

// All islands in this process: gather and share are identities, migrate is the in-memory ring.
class LocalIslandExchange final : public IslandExchange {
 public:
  std::vector<int> owned_islands(int n_islands) override;
  EpochView gather(const EpochReport& mine) override;
  std::vector<std::vector<Genome>> migrate(const std::vector<std::vector<Genome>>& emigrants) override;
  std::vector<int> share_cycle(int island, const std::vector<int>& cycle_if_owned) override;
};

// The island → process assignment every exchange uses: contiguous blocks, the first
// (n mod processes) blocks one island larger, so that a run's layout is easy to state.
std::vector<int> islands_of_process(int n_islands, int processes, int process);
int process_of_island(int n_islands, int processes, int island);

}  // namespace robotour
