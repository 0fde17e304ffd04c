// The sharp final grid (solvers/transfer/transfer_refiner.hpp): never above the matrix time,
// symmetric without friction, and its trajectory within the bounds at 20 kHz. The richer path it
// can also try is test_richer_path_refinement.cpp's.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "solvers/robot/dynamics.hpp"
#include "solvers/transfer/trajectory_sampler.hpp"
#include "solvers/transfer/transfer_refiner.hpp"
#include "solvers/transfer/transfer_solver.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/refinement_pairs.hpp"

namespace robotour {
namespace {

using test_support::kRefineGrid;
using test_support::for_each_pair_both_ways;
using test_support::kSampledBoundSlack;
using test_support::Pairs;

TEST(TransferRefinement, NeverAboveMatrixTimeAndSymmetric) {
  const Pairs p;
  TransferSolver solver(p.model, p.planes, p.settings);
  TransferRefiner refiner(p.model, p.planes, p.settings, kRefineGrid);
  int sharper = 0;
  for_each_pair_both_ways(p, solver, [&](std::size_t a, const JointVec& qa, const JointVec& qb, const TransferResult& ab,
                                         const TransferResult& ba) {
    const RefinedTransfer rab = refiner.refine(qa, qb, ab), rba = refiner.refine(qb, qa, ba);
    EXPECT_LE(rab.result.time, ab.time);
    EXPECT_LE(rba.result.time, ba.time);
    EXPECT_EQ(rab.result.time, rba.result.time) << "pair " << a;  // the same bits both ways
    EXPECT_EQ(rab.grid, rba.grid);
    EXPECT_TRUE(same_bits(rab.result.slopes, ab.slopes));  // the path is the matrix's
    if (rab.refined) {
      ++sharper;
      EXPECT_EQ(rab.grid, kRefineGrid);
      EXPECT_LE(rab.result.max_torque_ratio, 1.0 + kSampledBoundSlack);
      EXPECT_LE(rab.result.max_velocity_ratio, 1.0 + kSampledBoundSlack);
    } else {
      EXPECT_EQ(rab.grid, p.settings.grid);
      EXPECT_EQ(rab.result.time, ab.time);
    }
  });
  EXPECT_GT(sharper, 0) << "the finer grid never verified faster: the refinement does nothing";
}

// A refined transfer's time law is rebuilt by sample_transfer on its own grid: the samples end at
// the refined time and respect every bound with the full inverse dynamics.
TEST(TransferRefinement, RefinedTrajectoryPassesVerification) {
  const Pairs p;
  TransferSolver solver(p.model, p.planes, p.settings);
  TransferRefiner refiner(p.model, p.planes, p.settings, kRefineGrid);
  const TransferResult r = solver.solve(p.q[0], p.q[1]);
  const RefinedTransfer refined = refiner.refine(p.q[0], p.q[1], r);
  ASSERT_TRUE(refined.refined);
  const auto samples = sample_transfer(p.model, p.q[0], p.q[1], refined.result, settings_of(refined, p.settings), 20000.0);
  EXPECT_EQ(samples.back().t, refined.result.time);
  EXPECT_LT(samples.back().t, r.time);
  double worst_tau = 0.0, worst_vel = 0.0;
  for (const TrajectorySample& s : samples) {
    const JointVec tau = inverse_dynamics<double>(p.model, s.q, s.qd, s.qdd);
    worst_tau = std::max(worst_tau, tau.cwiseAbs().cwiseQuotient(p.model.torque_limits).maxCoeff());
    worst_vel = std::max(worst_vel, s.qd.cwiseAbs().cwiseQuotient(p.model.velocity_limits).maxCoeff());
  }
  EXPECT_LE(worst_tau, 1.0 + kSampledBoundSlack);
  EXPECT_LE(worst_vel, 1.0 + kSampledBoundSlack);
  // The coarse result's own trajectory cannot be sampled on the refined grid: the times differ.
  EXPECT_THROW(sample_transfer(p.model, p.q[0], p.q[1], r, settings_of(refined, p.settings), 500.0), std::logic_error);
}

TEST(TransferRefinement, GridMustBeFiner) {
  const Pairs p;
  EXPECT_THROW(TransferRefiner(p.model, p.planes, p.settings, p.settings.grid), std::invalid_argument);
}

// `robotour transfer JOB --from P --to P --refine-grid G --json` carries both times, and the
// refined time is the same both ways (jobs/task25.yaml has no friction).
TEST(TransferRefinementCli, JsonCarriesBothTimesAndIsSymmetric) {
  const std::string job = std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/task25.yaml";
  auto refined = [&](const std::string& from, const std::string& to) {
    const test_support::CliRun run =
        test_support::run_robotour("transfer " + job + " --from " + from + " --to " + to + " --refine-grid 200 --json");
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return nlohmann::json::parse(run.output);
  };
  const nlohmann::json ab = refined("3", "7"), ba = refined("7", "3");
  EXPECT_EQ(ab.at("refined").at("matrix_time").get<double>(), ab.at("time").get<double>());
  EXPECT_LE(ab.at("refined").at("time").get<double>(), ab.at("time").get<double>());
  EXPECT_EQ(ab.at("refined").at("grid").get<int>(), ab.at("refined").at("refined").get<bool>() ? 200 : 50);
  EXPECT_EQ(ab.at("refined").at("time").get<double>(), ba.at("refined").at("time").get<double>());
  const test_support::CliRun coarse = test_support::run_robotour("transfer " + job + " --from 3 --to 7 --refine-grid 50");
  EXPECT_EQ(coarse.exit_code, 2) << coarse.output;
  EXPECT_NE(coarse.output.find("--refine-grid"), std::string::npos) << coarse.output;
}

}  // namespace
}  // namespace robotour
