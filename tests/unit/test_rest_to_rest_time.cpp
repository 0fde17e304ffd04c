// rest_to_rest_time (solvers/robot/acceleration_bound.hpp): one joint's minimum time from rest to
// rest under a speed and an acceleration limit, in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "solvers/robot/acceleration_bound.hpp"

namespace robotour {
namespace {

// The closed forms of rest_to_rest_time: bang-bang up to d = v²/A, continuous there, and the
// velocity-limit time without an acceleration bound.
TEST(RestToRestTime, ClosedForms) {
  EXPECT_DOUBLE_EQ(rest_to_rest_time(0.5, 2.0, 8.0), 2.0 * std::sqrt(0.5 / 8.0));
  EXPECT_DOUBLE_EQ(rest_to_rest_time(3.0, 2.0, 8.0), 3.0 / 2.0 + 2.0 / 8.0);
  EXPECT_NEAR(rest_to_rest_time(0.5, 2.0, 8.0 * (1 + 1e-12)), rest_to_rest_time(0.5 * (1 + 1e-9), 2.0, 8.0), 1e-8);
  EXPECT_DOUBLE_EQ(rest_to_rest_time(3.0, 2.0, std::numeric_limits<double>::infinity()), 1.5);
  // Towards the goal at most 2, against it 8 rad/s²: V = 1.6 at t = 0.8, braking 0.2 s, 0.8 rad.
  EXPECT_NEAR(rest_to_rest_time(0.8, 5.0, 2.0, 8.0), 1.0, 1e-15);
  EXPECT_NEAR(rest_to_rest_time(0.8, 5.0, 8.0, 2.0), 1.0, 1e-15);
  // The same with a speed limit of 1: ramps 0.5 s and 0.125 s (0.3125 rad), the rest at 1 rad/s.
  EXPECT_NEAR(rest_to_rest_time(1.0, 1.0, 2.0, 8.0), 0.625 + 0.6875, 1e-15);
  for (double d : {0.01, 0.3, 3.0})
    EXPECT_DOUBLE_EQ(rest_to_rest_time(d, 2.0, 8.0, 8.0), rest_to_rest_time(d, 2.0, 8.0)) << d;
}

}  // namespace
}  // namespace robotour
