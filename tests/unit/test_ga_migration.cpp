// The island → process assignment every IslandExchange uses, and the in-process ring.
#include <gtest/gtest.h>

#include "solvers/tour/ga/ga_migration.hpp"

namespace robotour {
namespace {

TEST(GaMigration, ContiguousBlocksPartitionTheIslands) {
  for (int n = 1; n <= 9; ++n)
    for (int processes = 1; processes <= 5; ++processes) {
      std::vector<int> seen;
      for (int p = 0; p < processes; ++p) {
        const std::vector<int> own = islands_of_process(n, processes, p);
        EXPECT_LE(own.size(), static_cast<std::size_t>(n / processes + 1));
        EXPECT_GE(own.size(), static_cast<std::size_t>(n / processes));
        for (int i : own) {
          EXPECT_EQ(process_of_island(n, processes, i), p) << "n " << n << " processes " << processes;
          seen.push_back(i);
        }
      }
      ASSERT_EQ(static_cast<int>(seen.size()), n);
      for (int i = 0; i < n; ++i) EXPECT_EQ(seen[static_cast<std::size_t>(i)], i);  // ascending, each once
    }
}

TEST(GaMigration, LocalExchangeRingPassesEachIslandsEmigrantsToTheNext) {
  LocalIslandExchange ex;
  ASSERT_EQ(ex.owned_islands(3), (std::vector<int>{0, 1, 2}));
  const std::vector<std::vector<Genome>> out = {{{{0, 1}, 1.0}}, {{{1, 0}, 2.0}}, {{{0, 1}, 3.0}}};
  const auto in = ex.migrate(out);
  ASSERT_EQ(in.size(), 3u);
  EXPECT_EQ(in[0][0].cost, 3.0);
  EXPECT_EQ(in[1][0].cost, 1.0);
  EXPECT_EQ(in[2][0].cost, 2.0);
  EXPECT_EQ(ex.share_cycle(1, {2, 0, 1}), (std::vector<int>{2, 0, 1}));
}

}  // namespace
}  // namespace robotour
