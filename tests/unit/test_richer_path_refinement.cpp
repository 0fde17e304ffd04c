// The richer path of the sharp final grid (TransferRefiner with interior knots,
// solvers/transfer/transfer_refiner.hpp): never above the matrix time nor the cubic's sharp-grid
// time, the same bits both ways without friction, certified against the work plane, faster than
// the cubic somewhere, for three and six joints, and `robotour transfer JOB --refine-knots`.
#include <gtest/gtest.h>

#include <cstddef>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "solvers/path/hermite_path.hpp"
#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/transfer/path_geometry.hpp"
#include "solvers/transfer/trajectory_sampler.hpp"
#include "solvers/transfer/transfer_refiner.hpp"
#include "solvers/transfer/transfer_solver.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/refinement_pairs.hpp"

namespace robotour {
namespace {

using test_support::for_each_pair_both_ways;
using test_support::kRefineGrid;
using test_support::kSampledBoundSlack;
using test_support::Pairs;

constexpr int kKnots = 1;  // the richer family of the tests: one interior knot

// Never above the matrix time nor the sharp grid's time of the cubic; the same bits both ways
// without friction; the kept path's geometry certified against the work plane; and the richer
// path measurably faster than the cubic on at least one pair of the set.
namespace {
// The richer family's properties on one pair, both ways: never above the matrix time nor the
// sharp-grid cubic's, and the same time to the bit from either end (no friction).
void expect_never_worse_and_symmetric(const TransferResult& ab, const TransferResult& ba, const RefinedTransfer& cubic,
                                      const RefinedTransfer& rab, const RefinedTransfer& rba, std::size_t pair) {
  EXPECT_LE(rab.result.time, ab.time) << "pair " << pair;
  EXPECT_LE(rab.result.time, cubic.result.time) << "pair " << pair;
  EXPECT_LE(rba.result.time, ba.time) << "pair " << pair;
  EXPECT_EQ(rab.result.time, rba.result.time) << "pair " << pair;
}

// The refined transfer's trajectory, rebuilt from its parameters on its own grid and sampled at
// 20 kHz: it ends at qb at the certified time, within every torque and velocity bound.
void expect_sampled_within_bounds(const RobotModel& model, const JointVec& qa, const JointVec& qb,
                                  const RefinedTransfer& refined, const TransferSettings& settings, std::size_t pair) {
  const auto samples = sample_transfer(model, qa, qb, refined.result, settings_of(refined, settings), 20000.0);
  EXPECT_EQ(samples.back().t, refined.result.time) << "pair " << pair;
  EXPECT_LT((samples.back().q - qb).norm(), 1e-12) << "pair " << pair;
  double worst_tau = 0.0, worst_vel = 0.0;
  for (const TrajectorySample& s : samples) {
    const JointVec tau = inverse_dynamics<double>(model, s.q, s.qd, s.qdd);
    worst_tau = std::max(worst_tau, tau.cwiseAbs().cwiseQuotient(model.torque_limits).maxCoeff());
    worst_vel = std::max(worst_vel, s.qd.cwiseAbs().cwiseQuotient(model.velocity_limits).maxCoeff());
  }
  EXPECT_LE(worst_tau, 1.0 + kSampledBoundSlack) << "pair " << pair;
  EXPECT_LE(worst_vel, 1.0 + kSampledBoundSlack) << "pair " << pair;
}
}  // namespace

TEST(RicherPathRefinement, NeverWorseSymmetricCertifiedAndSometimesFaster) {
  const Pairs p;
  TransferSolver solver(p.model, p.planes, p.settings);
  TransferRefiner sharp(p.model, p.planes, p.settings, kRefineGrid);
  TransferRefiner rich(p.model, p.planes, p.settings, kRefineGrid, nullptr, kKnots);
  const PathGeometry geometry(p.model, p.planes);
  double best_gain = 0.0;
  for_each_pair_both_ways(p, solver, [&](std::size_t a, const JointVec& qa, const JointVec& qb, const TransferResult& ab,
                                         const TransferResult& ba) {
    const RefinedTransfer cubic = sharp.refine(qa, qb, ab);
    const RefinedTransfer rab = rich.refine(qa, qb, ab), rba = rich.refine(qb, qa, ba);
    expect_never_worse_and_symmetric(ab, ba, cubic, rab, rba, a);
    EXPECT_EQ(rab.interior_knots, rba.interior_knots);
    if (rab.interior_knots == 0) {
      EXPECT_TRUE(same_bits(rab.result.slopes, cubic.result.slopes));
      EXPECT_EQ(rab.result.time, cubic.result.time);
      return;
    }
    EXPECT_EQ(rab.interior_knots, kKnots);
    EXPECT_EQ(rab.grid, kRefineGrid);
    EXPECT_EQ(rab.result.slopes.size(), (2 + kKnots) * p.model.dof());
    EXPECT_TRUE(same_bits(HermitePath::reversed_parameters(rab.result.slopes, p.model.dof()), rba.result.slopes));
    const HermitePath path(qa, qb, rab.result.slopes);
    EXPECT_LE(geometry.certified_violation(path, kRefineGrid * p.settings.check_factor, nullptr), PathGeometry::kTolerance);
    EXPECT_LE(rab.result.max_torque_ratio, 1.0 + kSampledBoundSlack);
    EXPECT_LE(rab.result.max_velocity_ratio, 1.0 + kSampledBoundSlack);
    best_gain = std::max(best_gain, 1.0 - rab.result.time / cubic.result.time);
  });
  // "Measurably": well above the verification's rounding and the grid's share on these pairs.
  EXPECT_GT(best_gain, 1e-3) << "the richer path never beat the cubic by 0.1 %";
}

// The refined richer trajectory is rebuilt by sample_transfer on its own grid from the result's
// parameters: it ends at the refined time and respects every bound with the full inverse dynamics
// at 20 kHz, across the knot.
TEST(RicherPathRefinement, RefinedTrajectoryPassesVerification) {
  const Pairs p;
  TransferSolver solver(p.model, p.planes, p.settings);
  TransferRefiner rich(p.model, p.planes, p.settings, kRefineGrid, nullptr, kKnots);
  int checked = 0;
  for (std::size_t a = 0; a + 1 < p.q.size(); a += 2) {
    const TransferResult r = solver.solve(p.q[a], p.q[a + 1]);
    const RefinedTransfer refined = rich.refine(p.q[a], p.q[a + 1], r);
    if (refined.interior_knots == 0) continue;
    ++checked;
    expect_sampled_within_bounds(p.model, p.q[a], p.q[a + 1], refined, p.settings, a);
  }
  EXPECT_GT(checked, 0) << "no pair kept the richer path";
}

// `robotour transfer JOB --refine-grid 200 --refine-knots 1 --json`: the refined object names its
// interior knots and carries the B-spline's 9 parameters, the same time both ways, never above the
// sharp grid's; a grid the knots do not divide is refused.
TEST(RicherPathRefinementCli, JsonNamesTheKnotsAndIsSymmetric) {
  const std::string job = std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/task25.yaml";
  auto refined = [&](const std::string& from, const std::string& to, int knots) {
    const test_support::CliRun run = test_support::run_robotour("transfer " + job + " --from " + from + " --to " + to +
                                                                " --refine-grid 200 --refine-knots " +
                                                                std::to_string(knots) + " --json");
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return nlohmann::json::parse(run.output).at("refined");
  };
  const nlohmann::json ab = refined("3", "7", 1), ba = refined("7", "3", 1), cubic = refined("3", "7", 0);
  EXPECT_EQ(ab.at("interior_knots").get<int>(), 1);
  EXPECT_EQ(ab.at("slopes").size(), 9u);
  EXPECT_EQ(ab.at("time").get<double>(), ba.at("time").get<double>());
  EXPECT_LT(ab.at("time").get<double>(), cubic.at("time").get<double>());
  EXPECT_EQ(cubic.at("interior_knots").get<int>(), 0);
  const test_support::CliRun odd =
      test_support::run_robotour("transfer " + job + " --from 3 --to 7 --refine-grid 200 --refine-knots 2");
  EXPECT_EQ(odd.exit_code, 2) << odd.output;
  EXPECT_NE(odd.output.find("--refine-knots"), std::string::npos) << odd.output;
}

// Six joints: the same refinement for the six-axis PUMA (the richer path's 6·(2 + k) parameters
// with the exact gradient): never above the matrix time nor the cubic's sharp-grid time, the same
// bits both ways, faster than the cubic somewhere, and its trajectory within every bound at 20 kHz
// with the full inverse dynamics.
TEST(RicherPathRefinement, SixJointsNeverWorseSymmetricAndVerified) {
  const RobotModel model = make_puma560_6dof();
  const TransferSettings settings;
  constexpr int kSixAxisKnots = 2, kSixAxisGrid = 201;  // a multiple of kSixAxisKnots + 1
  TransferSolver solver(model, {}, settings);
  TransferRefiner sharp(model, {}, settings, kSixAxisGrid);
  TransferRefiner rich(model, {}, settings, kSixAxisGrid, nullptr, kSixAxisKnots);
  // Inside the arm's joint limits with a margin, away from the folded elbow (as
  // bench/run_six_joint_transfers.sh draws them).
  const JointVec lo = joint_values({-2.4, 0.2, -2.6, -1.5, -1.4, -3.0}), hi = joint_values({2.4, 1.6, -0.8, 2.5, 1.4, 3.0});
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto draw = [&] {
    JointVec q(6);
    for (int j = 0; j < 6; ++j) q[j] = lo[j] + unit(rng) * (hi[j] - lo[j]);
    return q;
  };
  double best_gain = 0.0;
  int checked = 0;
  for (int pair = 0; pair < 3; ++pair) {
    const JointVec qa = draw(), qb = draw();
    const TransferResult ab = solver.solve(qa, qb), ba = solver.solve(qb, qa);
    ASSERT_TRUE(is_feasible(ab.status)) << "pair " << pair;
    const RefinedTransfer cubic = sharp.refine(qa, qb, ab);
    const RefinedTransfer rab = rich.refine(qa, qb, ab), rba = rich.refine(qb, qa, ba);
    expect_never_worse_and_symmetric(ab, ba, cubic, rab, rba, pair);
    if (rab.interior_knots == 0) continue;
    EXPECT_EQ(rab.result.slopes.size(), (2 + kSixAxisKnots) * 6);
    best_gain = std::max(best_gain, 1.0 - rab.result.time / cubic.result.time);
    ++checked;
    expect_sampled_within_bounds(model, qa, qb, rab, settings, pair);
  }
  EXPECT_GT(checked, 0) << "no six-joint pair kept the richer path";
  EXPECT_GT(best_gain, 1e-3) << "the richer path never beat the six-joint cubic by 0.1 %";
}

// Restarting the richer path's SLSQP from its own result: never above one run's time (each run's
// point is verified and the fastest kept), never above the matrix time nor the cubic's, the same
// bits both ways, and faster than one run on at least one pair (the restart is what it is for).
TEST(RicherPathRefinement, RestartsNeverWorseSymmetricAndSometimesFaster) {
  const Pairs p;
  constexpr int kRestarts = 2;
  TransferSolver solver(p.model, p.planes, p.settings);
  TransferRefiner sharp(p.model, p.planes, p.settings, kRefineGrid);
  TransferRefiner once(p.model, p.planes, p.settings, kRefineGrid, nullptr, kKnots);
  TransferRefiner restarted(p.model, p.planes, p.settings, kRefineGrid, nullptr, kKnots, kRestarts);
  double best_gain = 0.0;
  for_each_pair_both_ways(p, solver, [&](std::size_t a, const JointVec& qa, const JointVec& qb, const TransferResult& ab,
                                         const TransferResult& ba) {
    const RefinedTransfer one = once.refine(qa, qb, ab);
    const RefinedTransfer rab = restarted.refine(qa, qb, ab), rba = restarted.refine(qb, qa, ba);
    expect_never_worse_and_symmetric(ab, ba, sharp.refine(qa, qb, ab), rab, rba, a);
    EXPECT_LE(rab.result.time, one.result.time) << "pair " << a;
    best_gain = std::max(best_gain, 1.0 - rab.result.time / one.result.time);
  });
  EXPECT_GT(best_gain, 1e-4) << "restarting never beat one run by 0.01 %";
  EXPECT_THROW(TransferRefiner(p.model, p.planes, p.settings, kRefineGrid, nullptr, kKnots, -1), std::invalid_argument);
}

// The continuation (1, 3, 7 knots, each family started from the last): its first family is the
// one-knot refiner's own run, so it is never above that to the bit, nor above the matrix time;
// the same bits both ways; measurably faster than one knot somewhere; and the trajectory rebuilt
// from its parameters on its grid respects every bound at 20 kHz.
TEST(RicherPathRefinement, ContinuationNeverAboveItsFirstFamilySymmetricAndVerified) {
  const Pairs p;
  constexpr int kFinest = 7;
  TransferSolver solver(p.model, p.planes, p.settings);
  TransferRefiner sharp(p.model, p.planes, p.settings, kRefineGrid);
  TransferRefiner one(p.model, p.planes, p.settings, kRefineGrid, nullptr, kKnots);
  TransferRefiner chain(p.model, p.planes, p.settings, kRefineGrid, nullptr, kFinest, 0, true);
  double best_gain = 0.0;
  int finest_kept = 0;
  for_each_pair_both_ways(p, solver, [&](std::size_t a, const JointVec& qa, const JointVec& qb, const TransferResult& ab,
                                         const TransferResult& ba) {
    const RefinedTransfer first = one.refine(qa, qb, ab);
    const RefinedTransfer rab = chain.refine(qa, qb, ab), rba = chain.refine(qb, qa, ba);
    expect_never_worse_and_symmetric(ab, ba, sharp.refine(qa, qb, ab), rab, rba, a);
    EXPECT_LE(rab.result.time, first.result.time) << "pair " << a;
    EXPECT_EQ(rab.interior_knots, rba.interior_knots);
    EXPECT_EQ(rab.result.slopes.size(), (2 + rab.interior_knots) * p.model.dof());
    best_gain = std::max(best_gain, 1.0 - rab.result.time / first.result.time);
    if (rab.interior_knots != kFinest) return;
    ++finest_kept;
    expect_sampled_within_bounds(p.model, qa, qb, rab, p.settings, a);
  });
  EXPECT_GT(finest_kept, 0) << "no pair kept the seven-knot path: the trajectory check proves nothing";
  EXPECT_GT(best_gain, 1e-3) << "the continuation never beat one knot by 0.1 %";
  EXPECT_THROW(TransferRefiner(p.model, p.planes, p.settings, kRefineGrid, nullptr, kFinest, 0, true, -1.0),
               std::invalid_argument);
}

// The continuation with its coarser families on their own grids (family_grids: one and three
// knots on 50 and 100 intervals, seven on the refine grid): never above the matrix time nor the
// sharp grid's, the same bits both ways, a different run from the continuation on the refine
// grid throughout (the option takes effect), and the seven-knot trajectory within every bound.
TEST(RicherPathRefinement, FamilyGridsNeverWorseSymmetricAndVerified) {
  const Pairs p;
  constexpr int kFinest = 7;
  TransferSolver solver(p.model, p.planes, p.settings);
  TransferRefiner sharp(p.model, p.planes, p.settings, kRefineGrid);
  TransferRefiner chain(p.model, p.planes, p.settings, kRefineGrid, nullptr, kFinest, 0, true);
  TransferRefiner light(p.model, p.planes, p.settings, kRefineGrid, nullptr, kFinest, 0, true, 0.0, true);
  int differs = 0, finest_kept = 0;
  for_each_pair_both_ways(p, solver, [&](std::size_t a, const JointVec& qa, const JointVec& qb, const TransferResult& ab,
                                         const TransferResult& ba) {
    const RefinedTransfer rab = light.refine(qa, qb, ab), rba = light.refine(qb, qa, ba);
    expect_never_worse_and_symmetric(ab, ba, sharp.refine(qa, qb, ab), rab, rba, a);
    EXPECT_EQ(rab.interior_knots, rba.interior_knots);
    if (chain.refine(qa, qb, ab).result.time != rab.result.time) ++differs;
    if (rab.interior_knots != kFinest) return;
    ++finest_kept;
    expect_sampled_within_bounds(p.model, qa, qb, rab, p.settings, a);
  });
  EXPECT_GT(differs, 0) << "family_grids changed no refined time: the coarser families did not run on their grids";
  EXPECT_GT(finest_kept, 0) << "no pair kept the seven-knot path: the trajectory check proves nothing";
}

TEST(RicherPathRefinement, KnotsMustBeGridNodesAndInRange) {
  const Pairs p;
  EXPECT_THROW(TransferRefiner(p.model, p.planes, p.settings, 200, nullptr, 2), std::invalid_argument);  // 200 % 3
  // Past what Slopes holds for three joints, on a grid the knots would divide.
  const int beyond = HermitePath::max_interior_knots(p.model.dof()) + 1;
  EXPECT_THROW(TransferRefiner(p.model, p.planes, p.settings, 20 * (beyond + 1), nullptr, beyond), std::invalid_argument);
  EXPECT_THROW(TransferRefiner(p.model, p.planes, p.settings, 200, nullptr, -1), std::invalid_argument);
  EXPECT_NO_THROW(TransferRefiner(p.model, p.planes, p.settings, 201, nullptr, 2));
}

}  // namespace
}  // namespace robotour
