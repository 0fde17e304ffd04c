// The Hermite joint path: end conditions, basis, reversal, and its exact path measures. Its richer
// family with interior knots is test_richer_path.cpp's.
#include <gtest/gtest.h>

#include <cmath>

#include "solvers/path/hermite_path.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/presets.hpp"

using namespace robotour;

namespace {
const Vec3 kQa(0.1, -0.4, 0.7), kQb(-0.9, 0.5, -0.2);
const Slopes kSlopes = slope_values({0.3, -1.2, 2.0, -0.8, 0.4, 1.5});
}  // namespace

TEST(HermitePath, MatchesEndPointsAndSlopes) {
  const HermitePath p(kQa, kQb, kSlopes);
  EXPECT_LT((p.position(0.0) - kQa).norm(), 1e-15);
  EXPECT_LT((p.position(1.0) - kQb).norm(), 1e-14);
  EXPECT_LT((p.first_derivative(0.0) - Vec3(0.3, -1.2, 2.0)).norm(), 1e-15);
  EXPECT_LT((p.first_derivative(1.0) - Vec3(-0.8, 0.4, 1.5)).norm(), 1e-14);
}

TEST(HermitePath, PowerBasisEqualsHermiteBasis) {
  const HermitePath p(kQa, kQb, kSlopes);
  const Vec3 ra(kSlopes[0], kSlopes[1], kSlopes[2]), rb(kSlopes[3], kSlopes[4], kSlopes[5]);
  for (double s = 0.0; s <= 1.0; s += 0.0625) {
    const HermiteBasis b = hermite_basis(s);
    EXPECT_LT((p.position(s) - (b.h00 * kQa + b.h10 * ra + b.h01 * kQb + b.h11 * rb)).norm(), 1e-14);
  }
}

TEST(HermitePath, DerivativesMatchFiniteDifferences) {
  const HermitePath p(kQa, kQb, kSlopes);
  const double h = 1e-6;
  for (double s = 0.1; s < 1.0; s += 0.2) {
    const Vec3 d1 = (p.position(s + h) - p.position(s - h)) / (2 * h);
    const Vec3 d2 = (p.first_derivative(s + h) - p.first_derivative(s - h)) / (2 * h);
    EXPECT_LT((d1 - p.first_derivative(s)).norm(), 1e-8);
    EXPECT_LT((d2 - p.second_derivative(s)).norm(), 1e-7);
  }
}

TEST(HermitePath, StraightSlopesGiveTheJointLine) {
  const HermitePath p(kQa, kQb, HermitePath::straight_slopes(kQa, kQb));
  for (double s = 0.0; s <= 1.0; s += 0.125) {
    EXPECT_LT((p.position(s) - (kQa + s * (kQb - kQa))).norm(), 1e-14);
    EXPECT_LT(p.second_derivative(s).norm(), 1e-13);
  }
  EXPECT_NEAR(p.angular_travel(), (kQb - kQa).cwiseAbs().sum(), 1e-14);
}

TEST(HermitePath, ReversedSlopesRunThePathBackwards) {
  const HermitePath p(kQa, kQb, kSlopes);
  const HermitePath r(kQb, kQa, HermitePath::reversed_slopes(kSlopes));
  for (double s = 0.0; s <= 1.0; s += 0.1) EXPECT_LT((r.position(s) - p.position(1.0 - s)).norm(), 1e-14);
  EXPECT_NEAR(r.angular_travel(), p.angular_travel(), 1e-14);
}

TEST(HermitePath, AngularTravelAndRangeAreExact) {
  const HermitePath p(kQa, kQb, kSlopes);  // joints 2 and 3 overshoot and turn back
  const int n = 200000;
  double travel = 0.0;
  Vec3 lo = kQa, hi = kQa;
  for (int k = 1; k <= n; ++k) {
    const Vec3 q0 = p.position((k - 1.0) / n), q1 = p.position(static_cast<double>(k) / n);
    travel += (q1 - q0).cwiseAbs().sum();
    lo = lo.cwiseMin(q1);
    hi = hi.cwiseMax(q1);
  }
  EXPECT_GT(p.angular_travel(), (kQb - kQa).cwiseAbs().sum() + 0.1);  // the test path does turn back
  EXPECT_NEAR(p.angular_travel(), travel, 1e-9);
  JointVec elo, ehi;
  p.joint_range(elo, ehi);
  EXPECT_LT((elo - lo).norm(), 1e-9);
  EXPECT_LT((ehi - hi).norm(), 1e-9);
  EXPECT_TRUE((elo.array() <= lo.array()).all() && (ehi.array() >= hi.array()).all());
}

TEST(HermitePath, TipPathLengthOfAWaistTurnIsAnArc) {
  const RobotModel m = make_elbow3();
  const Vec3 qa(-0.4, 0.3, -0.8), qb(0.9, 0.3, -0.8);
  const HermitePath p(qa, qb, HermitePath::straight_slopes(qa, qb));
  const double radius = 0.8 * std::cos(0.3) + 0.8 * std::cos(0.3 - 0.8);
  EXPECT_NEAR(tip_path_length(m, p), radius * 1.3, 1e-12);
  // A curved path: Simpson agrees with a fine chord sum.
  const HermitePath c(qa, qb, kSlopes);
  double chords = 0.0;
  const int n = 20000;
  for (int k = 1; k <= n; ++k)
    chords += (tip_position(m, c.position(static_cast<double>(k) / n)) - tip_position(m, c.position((k - 1.0) / n))).norm();
  EXPECT_NEAR(tip_path_length(m, c, 512), chords, 1e-6);
}
