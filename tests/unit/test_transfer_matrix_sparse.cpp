// The sparse (CSR) TransferMatrix (engine/pipeline/transfer_matrix.hpp): lookups, growth by
// on-demand pairs that keeps the solved results, the dense layout's same answers, and an on-demand
// pair whose reverse is already solved.
#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#include "engine/pipeline/scheduler.hpp"
#include "engine/pipeline/transfer_matrix.hpp"
#include "solvers/robot/presets.hpp"

using namespace robotour;

TEST(TransferMatrixSparse, LookupAndGrowthKeepResults) {
  TransferMatrix m = TransferMatrix::sparse(5, {{0, 3}, {3, 0}, {1, 2}, {0, 1}, {0, 3}});
  ASSERT_TRUE(m.is_sparse());
  EXPECT_EQ(m.slots(), 4u);
  EXPECT_TRUE(m.contains(0, 1));
  EXPECT_FALSE(m.contains(1, 0));
  EXPECT_EQ(m.index(4, 0), TransferMatrix::npos);
  for (std::size_t s = 0; s < m.slots(); ++s) {
    const auto [a, b] = m.pair_of(s);
    EXPECT_EQ(m.index(a, b), s);
    m.results[s].time = 10 * a + b;
    m.solved[s] = 1;
  }
  EXPECT_EQ(m.add_pairs({{4, 0}, {0, 1}, {2, 4}}), 2u);
  EXPECT_EQ(m.slots(), 6u);
  for (const auto& [a, b] : std::vector<ConfigPair>{{0, 1}, {0, 3}, {1, 2}, {3, 0}}) {
    EXPECT_EQ(m.at(a, b).time, 10 * a + b);
    EXPECT_EQ(m.on_demand[m.index(a, b)], 0);
  }
  EXPECT_EQ(m.solved[m.index(4, 0)], 0);
  EXPECT_EQ(m.on_demand[m.index(4, 0)], 1);
  EXPECT_EQ(m.on_demand[m.index(2, 4)], 1);
  // The dense layout answers the same questions.
  const TransferMatrix d(3);
  EXPECT_FALSE(d.is_sparse());
  EXPECT_EQ(d.index(2, 1), 7u);
  EXPECT_EQ(d.pair_of(7), (ConfigPair{2, 1}));
}

// Regression (1,000-point plane task): a tour needed a → b on demand whose reverse b → a was
// already a solved candidate. The scheduler left a → b for "its pair" b → a, which was never
// pending, so a → b stayed unsolved and `run` ended with exit 2.
TEST(TransferMatrixSparse, OnDemandPairWhoseReverseIsSolvedGetsSolved) {
  const std::vector<Configuration> configs = {
      {0, "front_up", Vec3(0.1, -0.4, 0.9)}, {1, "front_up", Vec3(0.9, 0.3, -0.2)}, {2, "front_up", Vec3(0.4, 0.1, 0.3)}};
  TransferSettings settings;
  settings.grid = 20;
  settings.starts = 1;
  MatrixRunOptions options;
  options.progress = ProgressMode::never;
  options.threads = 1;
  TransferMatrix m = TransferMatrix::sparse(3, {{0, 2}, {1, 2}});
  MatrixStats stats;
  ASSERT_TRUE(fill_transfer_matrix(make_elbow3(), {}, settings, configs, options, m, stats));
  EXPECT_EQ(stats.missing, 0u);
  m.add_pairs({{2, 0}});  // 2 → 0 after 0 → 2 is solved: a > b is the order the old code skipped
  ASSERT_TRUE(fill_transfer_matrix(make_elbow3(), {}, settings, configs, options, m, stats));
  EXPECT_EQ(stats.missing, 0u);
  ASSERT_TRUE(m.solved[m.index(2, 0)]);
  EXPECT_EQ(m.at(2, 0).time, m.at(0, 2).time);  // frictionless: the mirror of the solved reverse
}
