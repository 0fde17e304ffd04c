// Population bookkeeping shared by the plain and the clustered islands.
#include "solvers/tour/ga/ga_island.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace robotour {

int PopulationIsland::best_index() const {
  int best = 0;
  for (int i = 1; i < static_cast<int>(population_.size()); ++i)
    if (population_[static_cast<std::size_t>(i)].cost < population_[static_cast<std::size_t>(best)].cost) best = i;
  return best;
}

double PopulationIsland::best_cost() const { return population_[static_cast<std::size_t>(best_index())].cost; }

std::vector<Genome> PopulationIsland::best_genomes(int k) const {
  std::vector<int> idx(population_.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) {
    return population_[static_cast<std::size_t>(a)].cost < population_[static_cast<std::size_t>(b)].cost;
  });
  std::vector<Genome> out;
  for (int i = 0; i < k && i < static_cast<int>(idx.size()); ++i) out.push_back(population_[static_cast<std::size_t>(idx[static_cast<std::size_t>(i)])]);
  return out;
}

void PopulationIsland::receive(const std::vector<Genome>& migrants) {
  for (const Genome& m : migrants) {
    const bool present = std::any_of(population_.begin(), population_.end(), [&](const Genome& g) {
      return std::abs(g.cost - m.cost) <= epsilon_;
    });
    if (present) continue;
    int worst = 0;
    for (int i = 1; i < static_cast<int>(population_.size()); ++i)
      if (population_[static_cast<std::size_t>(i)].cost > population_[static_cast<std::size_t>(worst)].cost) worst = i;
    if (population_[static_cast<std::size_t>(worst)].cost > m.cost) population_[static_cast<std::size_t>(worst)] = m;
  }
}

}  // namespace robotour
