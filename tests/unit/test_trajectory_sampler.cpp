// The sampled trajectory of a solved transfer: timing, rest at both ends, consistency of q, q̇, q̈,
// and the bounds recomputed with the full inverse dynamics.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/transfer/trajectory_sampler.hpp"
#include "solvers/transfer/transfer_solver.hpp"

using namespace robotour;

namespace {

// The bound every trajectory sample must respect (ratios ≤ 1 + 1e-9): rounding only.
constexpr double kSampledBoundSlack = 1e-9;

struct Solved {
  RobotModel model = make_elbow3();
  TransferSettings settings;
  Vec3 qa{-0.50, 0.48, -1.48}, qb{0.46, 0.94, -1.52};
  TransferResult result;
  explicit Solved(bool optimise) {
    settings.optimize_path = optimise;
    settings.starts = 2;
    TransferSolver solver(model, {}, settings);
    result = solver.solve(qa, qb);
  }
};

void check_trajectory(const Solved& s, double rate) {
  const auto samples = sample_transfer(s.model, s.qa, s.qb, s.result, s.settings, rate);
  ASSERT_GE(samples.size(), 3u);
  EXPECT_EQ(samples.front().t, 0.0);
  EXPECT_EQ(samples.back().t, s.result.time);  // duration = reported time, exactly
  EXPECT_EQ(samples.front().q, s.qa);
  EXPECT_EQ(samples.back().q, s.qb);
  EXPECT_EQ(samples.front().qd, Vec3::Zero());
  EXPECT_EQ(samples.back().qd, Vec3::Zero());
  EXPECT_LT((samples.back().tip - tip_position(s.model, s.qb)).norm(), 1e-15);
  const double dt = 1.0 / rate;
  for (std::size_t i = 1; i + 1 < samples.size(); ++i) EXPECT_NEAR(samples[i].t, i * dt, 1e-12);
  EXPECT_GT(samples.back().t - samples[samples.size() - 2].t, 0.0);
  EXPECT_LE(samples.back().t - samples[samples.size() - 2].t, dt + 1e-12);
  double worst_tau = 0.0, worst_vel = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const TrajectorySample& p = samples[i];
    const Vec3 tau = inverse_dynamics<double>(s.model, p.q, p.qd, p.qdd);
    EXPECT_LT((tau - p.tau).norm(), 1e-9);
    worst_tau = std::max(worst_tau, tau.cwiseAbs().cwiseQuotient(s.model.torque_limits).maxCoeff());
    worst_vel = std::max(worst_vel, p.qd.cwiseAbs().cwiseQuotient(s.model.velocity_limits).maxCoeff());
    EXPECT_LT((p.tip - tip_position(s.model, p.q)).norm(), 1e-12);
    if (i > 0 && i + 2 < samples.size()) {  // q̇ is the derivative of q (central difference)
      const Vec3 fd = (samples[i + 1].q - samples[i - 1].q) / (2.0 * dt);
      EXPECT_LT((fd - p.qd).cwiseAbs().maxCoeff(), 0.02) << "t = " << p.t;
    }
  }
  // Between the verification nodes too (the interior peaks enter the verification).
  EXPECT_LE(worst_tau, 1.0 + kSampledBoundSlack);
  EXPECT_LE(worst_vel, 1.0 + kSampledBoundSlack);
  EXPECT_GT(std::max(worst_tau, worst_vel), 0.99);  // and the trajectory really is time-optimal
}

}  // namespace

TEST(TrajectorySampler, StraightTransfer) {
  const Solved s(false);
  ASSERT_EQ(s.result.status, TransferStatus::straight);
  check_trajectory(s, 500.0);
  check_trajectory(s, 137.0);
}

TEST(TrajectorySampler, OptimisedTransfer) {
  const Solved s(true);
  ASSERT_TRUE(is_feasible(s.result.status)) << s.result.message;
  check_trajectory(s, 500.0);
}

TEST(TrajectorySampler, DegenerateAndInfeasibleResults) {
  const Solved s(false);
  TransferResult rest;
  rest.status = TransferStatus::degenerate;
  rest.time = 0.0;
  const auto one = sample_transfer(s.model, s.qa, s.qa, rest, s.settings, 500.0);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].q, s.qa);
  TransferResult bad;  // default: infeasible, time = +inf
  EXPECT_THROW(sample_transfer(s.model, s.qa, s.qb, bad, s.settings, 500.0), std::invalid_argument);
  EXPECT_THROW(sample_transfer(s.model, s.qa, s.qb, s.result, s.settings, 0.0), std::invalid_argument);
  TransferResult wrong = s.result;
  wrong.time *= 0.5;  // not the time of this path
  EXPECT_THROW(sample_transfer(s.model, s.qa, s.qb, wrong, s.settings, 500.0), std::logic_error);
}

// Every sample of a verified trajectory respects the bounds, also between the verification nodes
// where a torque or speed peaks (the verification once checked the nodes only, and trajectory.csv
// then had samples up to 1 + 2e-5 over a bound). Sampled at 20 kHz: ~20 samples per fine interval.
TEST(TrajectorySampler, BoundsHoldBetweenVerificationNodes) {
  constexpr double kDenseRate = 20000.0;
  constexpr double kProbedBelowBound = 1e-4;  // interior peaks this close to a bound are probed
  struct Case {
    RobotModel model;
    bool optimise;
  };
  const Case cases[] = {{make_elbow3(), false}, {make_elbow3(), true}, {make_puma560(), true},
                        {make_puma560_6dof(), false}, {make_puma560_6dof(), true}};
  std::mt19937 rng(2026);
  int checked = 0, at_bound = 0;
  for (const Case& c : cases) {
    TransferSettings settings;
    settings.optimize_path = c.optimise;
    settings.starts = 2;
    TransferSolver solver(c.model, {}, settings);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto random_config = [&] {
      JointVec q(c.model.dof());
      for (int j = 0; j < c.model.dof(); ++j) {
        const double lo = std::max(c.model.lower[j], -2.5), hi = std::min(c.model.upper[j], 2.5);
        q[j] = lo + (hi - lo) * unit(rng);
      }
      return q;
    };
    for (int pair = 0; pair < 8; ++pair) {
      const JointVec qa = random_config(), qb = random_config();
      const TransferResult r = solver.solve(qa, qb);
      if (!is_feasible(r.status)) continue;
      ++checked;
      double worst_tau = 0.0, worst_vel = 0.0;
      for (const TrajectorySample& p : sample_transfer(c.model, qa, qb, r, settings, kDenseRate)) {
        worst_tau = std::max(worst_tau, p.tau.cwiseAbs().cwiseQuotient(c.model.torque_limits).maxCoeff());
        worst_vel = std::max(worst_vel, p.qd.cwiseAbs().cwiseQuotient(c.model.velocity_limits).maxCoeff());
      }
      EXPECT_LE(worst_tau, 1.0 + kSampledBoundSlack) << c.model.name << " pair " << pair;
      EXPECT_LE(worst_vel, 1.0 + kSampledBoundSlack) << c.model.name << " pair " << pair;
      // Near a bound the reported ratios are the trajectory's own: no dense sample above them
      // (lower interior peaks are not probed, interior_peaks.hpp).
      if (worst_tau > 1.0 - kProbedBelowBound) {
        EXPECT_LE(worst_tau, r.max_torque_ratio + kSampledBoundSlack) << c.model.name << " pair " << pair;
      }
      if (worst_vel > 1.0 - kProbedBelowBound) {
        EXPECT_LE(worst_vel, r.max_velocity_ratio + kSampledBoundSlack) << c.model.name << " pair " << pair;
      }
      if (std::max(worst_tau, worst_vel) > 1.0 - 1e-6) ++at_bound;
    }
  }
  EXPECT_GE(checked, 30);
  EXPECT_GE(at_bound, checked / 2);  // the bounds really are reached
}
