// The lane arithmetic of the fused path kernel (solvers/robot/lane_math.hpp): its sincos against libm.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "solvers/robot/lane_math.hpp"

using namespace robotour;

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

// The lane sincos of the fused kernel against libm: every quadrant, both signs, multiples of π/2,
// tiny and large arguments, and the libm fallback beyond the reduction range (inf and NaN too).
TEST(LaneMath, SincosMatchesLibm) {
  std::mt19937 rng(8);
  std::vector<double> xs = {0.0, -0.0, 1e-300, -1e-20, kPi / 4, -kPi / 4, kPi / 2, kPi, 3 * kPi / 2, 2 * kPi,
                            99999.9, -99999.9, 1e5 + 1.0, 1e12, -3e7, INFINITY, -INFINITY, NAN};
  for (int k = -40; k <= 40; ++k) xs.push_back(k * kPi / 4 * (1.0 + 1e-15));
  std::uniform_real_distribution<double> wide(-400.0, 400.0), narrow(-4.0, 4.0);
  for (int k = 0; k < 20000; ++k) xs.push_back(k % 2 ? wide(rng) : narrow(rng));
  while (xs.size() % lanes::kLanes) xs.push_back(0.5);
  std::vector<double> s(xs.size()), c(xs.size());
  lanes::sincos_array(xs.data(), s.data(), c.data(), static_cast<int>(xs.size()));
  double worst = 0.0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double x = xs[i];
    if (!std::isfinite(x)) {
      EXPECT_TRUE(std::isnan(s[i]) && std::isnan(c[i])) << x;
      continue;
    }
    // Error in units of 2^-53 (the rounding of a value of size 1), so values near zero count too.
    worst = std::max({worst, std::abs(s[i] - std::sin(x)) * 0x1p53, std::abs(c[i] - std::cos(x)) * 0x1p53});
    EXPECT_LE(std::abs(s[i] - std::sin(x)), 0x1p-51) << x;
    EXPECT_LE(std::abs(c[i] - std::cos(x)), 0x1p-51) << x;
  }
  EXPECT_LT(worst, 4.0);
}
