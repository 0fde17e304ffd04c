// The richer family of joint paths (solvers/path/hermite_path.hpp): the cubic B-spline with
// interior knots, which is the Hermite cubic to the bit with zero offsets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <utility>

#include "solvers/path/hermite_path.hpp"

using namespace robotour;

namespace {
const Vec3 kQa(0.1, -0.4, 0.7), kQb(-0.9, 0.5, -0.2);
const Slopes kSlopes = slope_values({0.3, -1.2, 2.0, -0.8, 0.4, 1.5});

// The cubic's parameters with k interior knots and the given offsets (k joint vectors).
Slopes spline_parameters(int k, std::initializer_list<double> offsets) {
  Slopes u = HermitePath::with_interior_knots(kSlopes, k);
  std::copy(offsets.begin(), offsets.end(), u.begin() + 6);
  return u;
}
}  // namespace

// Knot insertion: the B-spline with zero offsets is the cubic, with any k, at every s.
TEST(RicherPath, ZeroOffsetsAreTheCubicToTheBit) {
  const HermitePath cubic(kQa, kQb, kSlopes);
  for (int k = 1; k <= kMaxInteriorKnots; ++k) {
    const HermitePath same(kQa, kQb, HermitePath::with_interior_knots(kSlopes, k));
    EXPECT_EQ(same.interior_knots(), 0);
    for (double s = 0.0; s <= 1.0; s += 1.0 / 64) {
      EXPECT_EQ(same.position(s), cubic.position(s));
      EXPECT_EQ(same.second_derivative(s), cubic.second_derivative(s));
    }
  }
}

// With an offset so small that the spline's pieces carry the cubic's own values, the blossoms
// reproduce the cubic (no knot changes its shape), and the end conditions hold.
TEST(RicherPath, KnotInsertionReproducesTheCubic) {
  const HermitePath cubic(kQa, kQb, kSlopes);
  for (int k = 1; k <= kMaxInteriorKnots; ++k) {
    Slopes u = HermitePath::with_interior_knots(kSlopes, k);
    u[6] = 1e-300;  // a spline, numerically the cubic
    const HermitePath spline(kQa, kQb, u);
    ASSERT_EQ(spline.interior_knots(), k);
    for (double s = 0.0; s <= 1.0; s += 1.0 / 64) {
      EXPECT_LT((spline.position(s) - cubic.position(s)).norm(), 1e-13) << "k " << k << " s " << s;
      EXPECT_LT((spline.first_derivative(s) - cubic.first_derivative(s)).norm(), 1e-12);
      EXPECT_LT((spline.second_derivative(s) - cubic.second_derivative(s)).norm(), 1e-11);
    }
    EXPECT_EQ(spline.position(0.0), kQa);
  }
}

// C2 at every knot, with real offsets; q''' jumps there.
TEST(RicherPath, SplineIsTwiceContinuouslyDifferentiableAtItsKnots) {
  const HermitePath p(kQa, kQb, spline_parameters(2, {0.4, -0.3, 0.2, -0.5, 0.6, 0.1}));
  ASSERT_EQ(p.interior_knots(), 2);
  EXPECT_DOUBLE_EQ(p.knots()[0], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(p.knots()[1], 2.0 / 3.0);
  EXPECT_LT((p.position(1.0) - kQb).norm(), 1e-13);
  EXPECT_LT((p.first_derivative(0.0) - Vec3(0.3, -1.2, 2.0)).norm(), 1e-13);
  EXPECT_LT((p.first_derivative(1.0) - Vec3(-0.8, 0.4, 1.5)).norm(), 1e-12);
  for (int i = 0; i < 2; ++i) {
    const double s = p.knots()[static_cast<std::size_t>(i)];
    EXPECT_LT((p.position_in(i, s) - p.position_in(i + 1, s)).norm(), 1e-13);
    EXPECT_LT((p.first_derivative_in(i, s) - p.first_derivative_in(i + 1, s)).norm(), 1e-12);
    EXPECT_LT((p.second_derivative_in(i, s) - p.second_derivative_in(i + 1, s)).norm(), 1e-11);
    const double h = 1e-4;  // the third derivative, one piece on each side
    const Vec3 left = (p.second_derivative_in(i, s) - p.second_derivative_in(i, s - h)) / h;
    const Vec3 right = (p.second_derivative_in(i + 1, s + h) - p.second_derivative_in(i + 1, s)) / h;
    EXPECT_GT((left - right).norm(), 1e-3) << "the offsets should bend the path at knot " << i;
  }
}

TEST(RicherPath, ReversedParametersRunThePathBackwards) {
  for (int k = 1; k <= kMaxInteriorKnots; ++k) {
    Slopes u = HermitePath::with_interior_knots(kSlopes, k);
    for (int i = 6; i < u.size(); ++i) u[i] = 0.1 * std::sin(3.0 * i);
    const HermitePath p(kQa, kQb, u);
    const Slopes r = HermitePath::reversed_parameters(u, 3);
    const HermitePath q(kQb, kQa, r);
    EXPECT_TRUE(same_bits(HermitePath::reversed_parameters(r, 3), u));
    for (double s = 0.0; s <= 1.0; s += 1.0 / 32) EXPECT_LT((p.position(s) - q.position(1.0 - s)).norm(), 1e-13);
  }
  EXPECT_TRUE(same_bits(HermitePath::reversed_parameters(kSlopes, 3), HermitePath::reversed_slopes(kSlopes)));
}

// path_weights: q(s) = a·qa + b·qb + Σ w_i u_i.
TEST(RicherPath, WeightsReproduceThePath) {
  const Slopes u = spline_parameters(3, {0.4, -0.3, 0.2, -0.5, 0.6, 0.1, 0.3, 0.0, -0.2});
  const HermitePath p(kQa, kQb, u);
  for (double s = 0.03; s < 1.0; s += 0.07) {
    const PathWeights w = path_weights(3, s);
    Vec3 q = w.a * kQa + w.b * kQb;
    for (int i = 0; i < 5; ++i) q += w.w[static_cast<std::size_t>(i)] * u.segment(3 * i, 3);
    EXPECT_LT((q - p.position(s)).norm(), 1e-13);
  }
}

// The exact range and travel of a spline against a dense sampling.
TEST(RicherPath, AngularTravelAndRangeAreExact) {
  const HermitePath p(kQa, kQb, spline_parameters(2, {1.4, -0.9, 0.7, -1.5, 1.1, 0.4}));
  JointVec lo, hi;
  p.joint_range(lo, hi);
  JointVec slo = kQa, shi = kQa;
  double travel = 0.0;
  Vec3 prev = kQa;
  constexpr int kSamples = 200000;
  for (int i = 1; i <= kSamples; ++i) {
    const Vec3 q = p.position(static_cast<double>(i) / kSamples);
    slo = slo.cwiseMin(q);
    shi = shi.cwiseMax(q);
    travel += (q - prev).cwiseAbs().sum();
    prev = q;
  }
  EXPECT_LT((lo - slo).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((hi - shi).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(p.angular_travel(), travel, 1e-8);
  EXPECT_THROW(HermitePath(kQa, kQb, Slopes::Zero(7)), std::invalid_argument);
}

// Slopes holds up to kMaxSlopes values: 9 interior knots for three joints, the job key's
// kMaxInteriorKnots for seven; a longer parameter vector is not a path.
TEST(RicherPath, MaxInteriorKnotsIsWhatSlopesHolds) {
  EXPECT_EQ(HermitePath::max_interior_knots(3), kMaxSlopes / 3 - 2);
  EXPECT_GE(HermitePath::max_interior_knots(kMaxDof), kMaxInteriorKnots);
  const int most = HermitePath::max_interior_knots(3);
  EXPECT_EQ(HermitePath::interior_knots_of((2 + most) * 3, 3), most);
  EXPECT_EQ(HermitePath::interior_knots_of((3 + most) * 3, 3), -1);
  EXPECT_THROW(HermitePath::with_interior_knots(kSlopes, most + 1), std::invalid_argument);
  EXPECT_EQ(HermitePath(kQa, kQb, HermitePath::with_interior_knots(kSlopes, most)).slopes().size(), (2 + most) * 3);
}

// with_knots re-expresses a spline with nested finer knots (3 → 7, 1 → 3 → 7) and the cubic with
// any: the same positions, slopes and curvatures, to rounding; the same path therefore times the
// same, which the refiner's continuation relies on.
TEST(RicherPath, WithKnotsIsTheSamePath) {
  const HermitePath coarse(kQa, kQb, spline_parameters(3, {0.4, -0.3, 0.2, -0.5, 0.6, 0.1, 0.3, 0.2, -0.4}));
  const HermitePath one(kQa, kQb, spline_parameters(1, {0.4, -0.3, 0.2}));
  const HermitePath cubic(kQa, kQb, kSlopes);
  const HermitePath three_of_one(kQa, kQb, HermitePath::with_knots(one, 3));
  for (const auto& [path, k] : {std::pair{&coarse, 7}, std::pair{&cubic, 5}, std::pair{&one, 3}, std::pair{&three_of_one, 7}}) {
    const HermitePath finer(kQa, kQb, HermitePath::with_knots(*path, k));
    ASSERT_EQ(finer.interior_knots(), k);
    for (double s = 0.0; s <= 1.0; s += 1.0 / 96) {
      EXPECT_LT((finer.position(s) - path->position(s)).norm(), 1e-12) << "k " << k << " s " << s;
      EXPECT_LT((finer.first_derivative(s) - path->first_derivative(s)).norm(), 1e-11);
      EXPECT_LT((finer.second_derivative(s) - path->second_derivative(s)).norm(), 1e-10);
    }
  }
  // Knots that do not nest (3 into 5) cannot carry the same path: the fit differs in curvature.
  const HermitePath unnested(kQa, kQb, HermitePath::with_knots(coarse, 5));
  double worst = 0.0;
  for (double s = 0.0; s <= 1.0; s += 1.0 / 96)
    worst = std::max(worst, (unnested.second_derivative(s) - coarse.second_derivative(s)).norm());
  EXPECT_GT(worst, 1e-3);
  EXPECT_THROW(HermitePath::with_knots(coarse, 2), std::invalid_argument);
}
