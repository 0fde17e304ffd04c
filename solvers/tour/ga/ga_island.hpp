#pragma once
// What the island model needs from one island, whatever its representation (plain EAX or
// clustered): evolve a generation, report and export its best genomes, take in migrants; and the
// population bookkeeping both kinds share.
#include <vector>

namespace robotour {

struct Genome {
  std::vector<int> tour;  // in the island's own representation
  double cost = 0.0;      // in the reduced closed problem's units
};

class Island {
 public:
  virtual ~Island() = default;
  virtual void evolve() = 0;
  virtual double best_cost() const = 0;
  // The `k` best genomes, best first.
  virtual std::vector<Genome> best_genomes(int k) const = 0;
  // Replaces the worst genomes by better migrants whose cost is not already present.
  virtual void receive(const std::vector<Genome>& migrants) = 0;
  // The best genome as a cycle of clusters of the reduced closed problem.
  virtual std::vector<int> best_cycle() const = 0;
};

// Shared population bookkeeping: best/worst lookup and migration by cost.
class PopulationIsland : public Island {
 public:
  double best_cost() const override;
  std::vector<Genome> best_genomes(int k) const override;
  void receive(const std::vector<Genome>& migrants) override;

 protected:
  explicit PopulationIsland(double epsilon) : epsilon_(epsilon) {}
  int best_index() const;
  std::vector<Genome> population_;
  double epsilon_;
};

}  // namespace robotour
