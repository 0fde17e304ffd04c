// The in-process island exchange and the island → process assignment.
#include "solvers/tour/ga/ga_migration.hpp"

#include <algorithm>
#include <numeric>

namespace robotour {

std::vector<int> islands_of_process(int n_islands, int processes, int process) {
  const int base = n_islands / processes, extra = n_islands % processes;
  const int first = process * base + std::min(process, extra);
  std::vector<int> out(static_cast<std::size_t>(base + (process < extra ? 1 : 0)));
  std::iota(out.begin(), out.end(), first);
  return out;
}

int process_of_island(int n_islands, int processes, int island) {
  for (int p = 0; p < processes; ++p) {
    const std::vector<int> own = islands_of_process(n_islands, processes, p);
    if (!own.empty() && island <= own.back()) return p;
  }
  return processes - 1;
}

std::vector<int> LocalIslandExchange::owned_islands(int n_islands) { return islands_of_process(n_islands, 1, 0); }

EpochView LocalIslandExchange::gather(const EpochReport& mine) { return {mine.history, mine.best_costs, mine.votes}; }

std::vector<std::vector<Genome>> LocalIslandExchange::migrate(const std::vector<std::vector<Genome>>& emigrants) {
  const std::size_t n = emigrants.size();
  std::vector<std::vector<Genome>> incoming(n);
  for (std::size_t i = 0; i < n; ++i) incoming[(i + 1) % n] = emigrants[i];
  return incoming;
}

std::vector<int> LocalIslandExchange::share_cycle(int, const std::vector<int>& cycle_if_owned) { return cycle_if_owned; }

}  // namespace robotour
