// The fold start (solvers/transfer/start_slopes.hpp, start 3): fast and folding out of the higher
// end, slow and unfolding into the lower one. It reaches the basin that eight starts of the other
// kinds (and the three starts before it) miss on the worst bench pairs (bench/log/transfer_solver.md,
// "Transfer solver: the worst pairs"), and it is built so that reversing the pair reverses it.
#include <gtest/gtest.h>

#include "solvers/robot/presets.hpp"
#include "solvers/transfer/transfer_solver.hpp"

using namespace robotour;

namespace {

// jobs/task25.yaml, points 7 and 17 (1-based): the worst pair without the fold start (1.76 % above
// the best known), a move with the shoulder going down on the work plane x = 1 m.
const Vec3 kHigh(-0.17363375408247705, 1.187744797603775, -1.6493696115602319);
const Vec3 kLow(-0.5260326440153525, 0.47124463088605956, -1.4543905534110835);
// Points 12 and 18: a sideways move (mostly the base joint), gravity's share of the work 0.02.
const Vec3 kSideA(0.20804549972660072, 1.020869491107681, -1.7361282234976472);
const Vec3 kSideB(-0.29804913964529883, 0.984715292856424, -1.7005396396774124);
// The best verified time any setting found for it (bench/data/transfer_best_known.tsv, Ipopt).
constexpr double kBestKnown = 0.45332063754980961;
// The worst-pair target: within 1 % of the best known.
constexpr double kWorstPairTarget = 0.01;

PlaneObstacle work_plane() {
  PlaneObstacle p;
  p.point = Vec3(1.0, 0.0, 0.0);
  p.normal = Vec3::UnitX();
  return p;
}

double solve(int starts, const Vec3& qa, const Vec3& qb) {
  TransferSettings s;
  s.starts = starts;
  TransferSolver solver(make_elbow3(), {work_plane()}, s);
  return solver.solve(qa, qb).time;
}

}  // namespace

TEST(FoldStart, ReachesTheFastBasinOfTransfer6sWorstPair) {
  const TransferSettings defaults;
  ASSERT_GT(defaults.starts, StartSlopes::kFoldStart);  // the default includes the fold start
  const double with_fold = solve(defaults.starts, kHigh, kLow);
  EXPECT_LE(with_fold, kBestKnown * (1.0 + kWorstPairTarget));
  EXPECT_EQ(solve(defaults.starts, kLow, kHigh), with_fold);
  // The starts before it (straight line and chords) stay in the wide basin, as eight starts without it did.
  EXPECT_GT(solve(StartSlopes::kFoldStart, kHigh, kLow), kBestKnown * (1.0 + kWorstPairTarget));
}

TEST(FoldStart, IsFastOutOfTheHighEndAndReversesWithThePair) {
  TransferSettings s;
  TransferSolver solver(make_elbow3(), {work_plane()}, s);
  ASSERT_EQ(static_cast<int>(solver.start_slopes(kHigh, kLow).size()), s.starts);
  const Slopes down = solver.start_slopes(kHigh, kLow)[StartSlopes::kFoldStart];
  const Slopes up = solver.start_slopes(kLow, kHigh)[StartSlopes::kFoldStart];
  // Leaving the high end: large slopes, the elbow (joint 3) folding further (q3 < 0 here, so
  // towards more negative); arriving at the low end: small ones, the elbow unfolding.
  EXPECT_GT(down.head(3).norm(), 2.0 * down.tail(3).norm());
  EXPECT_LT(down[2], 0.0);
  EXPECT_GT(down[5], 0.0);
  // The reverse pair's start is the reversed path: slopes (−rb, −ra).
  const Slopes reversed = HermitePath::reversed_slopes(down);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(up[i], reversed[i], 1e-12) << i;
}

TEST(FoldStart, IsSkippedForASidewaysMove) {
  TransferSettings s;
  TransferSolver solver(make_elbow3(), {work_plane()}, s);
  EXPECT_EQ(static_cast<int>(solver.start_slopes(kSideA, kSideB).size()), s.starts - 1);
  EXPECT_EQ(static_cast<int>(solver.start_slopes(kSideB, kSideA).size()), s.starts - 1);
  // Then the default is the starts before it, bit for bit.
  s.starts = StartSlopes::kFoldStart;
  TransferSolver before(make_elbow3(), {work_plane()}, s);
  EXPECT_EQ(solver.solve(kSideA, kSideB).time, before.solve(kSideA, kSideB).time);
}
