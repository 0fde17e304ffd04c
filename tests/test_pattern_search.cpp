// The derivative-free local optimiser on its own: smooth and kinked test functions, the extreme
// barrier, the box, budgets, continuation and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "solvers/robot/robot_model.hpp"
#include "solvers/transfer/pattern_search.hpp"

using namespace robotour;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Wraps a plain function of the point and counts the evaluations the search asked for.
class Function final : public SearchObjective {
 public:
  explicit Function(std::function<double(const SearchPoint&)> f) : f_(std::move(f)) {}
  double value(const SearchPoint& y, double) override {
    ++calls;
    return f_(y);
  }
  int calls = 0;

 private:
  std::function<double(const SearchPoint&)> f_;
};

// The six scaled slopes of a 3-joint arm.
constexpr int kSearchDimension = 6;
SearchPoint point(std::initializer_list<double> v) { return listed_values<SearchPoint>(v); }
const SearchPoint kOrigin = SearchPoint::Zero(kSearchDimension);
const SearchPoint kTarget = point({0.3, -0.2, 0.55, -0.7, 0.1, 0.45});

double distance_to_target(const SearchPoint& y) {
  double d = 0.0;
  for (int i = 0; i < kSearchDimension; ++i) d = std::max(d, std::abs(y[i] - kTarget[i]));
  return d;
}

// An ill-conditioned convex quadratic with a rotated valley.
double quadratic(const SearchPoint& y) {
  double f = 0.0;
  for (int i = 0; i < kSearchDimension; ++i) {
    const double d = y[i] - kTarget[i];
    f += (1.0 + 3.0 * i) * d * d;
  }
  const double coupled = (y[0] - kTarget[0]) + (y[1] - kTarget[1]);
  return f + 4.0 * coupled * coupled;
}

// Kinked like T*(u) where the active constraint changes: Σ w_i |y_i − t_i| plus a max of two
// planes that meet along a ridge not aligned with the axes.
double kinked(const SearchPoint& y) {
  double f = 0.0;
  for (int i = 0; i < kSearchDimension; ++i) f += (0.5 + 0.25 * i) * std::abs(y[i] - kTarget[i]);
  const double a = y[2] - kTarget[2], b = y[3] - kTarget[3];
  return f + std::max(a - b, b - a) * 0.5;
}

PatternSearchSettings tight() {
  PatternSearchSettings s;
  s.min_step = 1e-6;
  return s;
}

}  // namespace

TEST(PatternSearch, MinimisesAnIllConditionedQuadratic) {
  Function f(quadratic);
  PatternSearch search(f, tight());
  ASSERT_TRUE(search.start(kOrigin));
  search.run(20000);
  EXPECT_TRUE(search.converged());
  EXPECT_LT(distance_to_target(search.point()), 1e-4);
  EXPECT_LT(search.value(), 1e-8);
  EXPECT_EQ(search.evaluations(), f.calls);
}

TEST(PatternSearch, MinimisesAKinkedFunction) {
  Function f(kinked);
  PatternSearch search(f, tight());
  ASSERT_TRUE(search.start(point({-0.5, 0.5, -0.5, 0.5, -0.5, 0.5})));
  search.run(20000);
  EXPECT_TRUE(search.converged());
  EXPECT_LT(distance_to_target(search.point()), 1e-5);
  EXPECT_LT(search.value(), 1e-5);
}

TEST(PatternSearch, RotatedPollsEscapeADiagonalValleyThatStallsTheAxes) {
  // f = 2|y0 − y1| + 1.5|y0 + y1 − 1|: on the ridge y0 = y1 a move along either axis alone loses
  // more at the first kink than it gains at the second, so only a rotated direction (inside the
  // cone 2|d0 − d1| < 1.5|d0 + d1|) descends to the optimum y0 = y1 = 0.5.
  auto valley = [](const SearchPoint& y) { return 2.0 * std::abs(y[0] - y[1]) + 1.5 * std::abs(y[0] + y[1] - 1.0); };
  PatternSearchSettings coordinate = tight();
  coordinate.rotate_basis = false;
  Function fa(valley), fb(valley);
  PatternSearch axes(fa, coordinate), rotated(fb, tight());
  ASSERT_TRUE(axes.start(kOrigin));
  ASSERT_TRUE(rotated.start(kOrigin));
  axes.run(20000);
  rotated.run(20000);
  EXPECT_GT(axes.value(), 1.4);  // stuck at the start (f = 1.5)
  EXPECT_LT(rotated.value(), 1e-4);
}

TEST(PatternSearch, ExtremeBarrierKeepsTheSearchFeasible) {
  // The unconstrained optimum lies beyond the half-space y0 + y1 ≤ 0.1 (infeasible: +inf).
  int infeasible_seen = 0;
  Function f([&](const SearchPoint& y) {
    if (y[0] + y[1] > 0.1) {
      ++infeasible_seen;
      return kInf;
    }
    return quadratic(y);
  });
  PatternSearch search(f, tight());
  ASSERT_TRUE(search.start(kOrigin));
  search.run(20000);
  EXPECT_GT(infeasible_seen, 0);
  EXPECT_LE(search.point()[0] + search.point()[1], 0.1);
  EXPECT_LT(search.value(), quadratic(kOrigin));
  EXPECT_TRUE(std::isfinite(search.value()));
}

TEST(PatternSearch, StaysInsideTheBoxWithoutEvaluatingOutside) {
  bool outside = false;
  Function f([&](const SearchPoint& y) {
    for (double v : y) outside = outside || std::abs(v) > 1.0;
    double s = 0.0;
    for (int i = 0; i < kSearchDimension; ++i) s += (i % 2 ? 1.0 : -1.0) * y[i];  // optimum at a corner
    return s;
  });
  PatternSearch search(f, tight());
  ASSERT_TRUE(search.start(kOrigin));
  search.run(20000);
  EXPECT_FALSE(outside);
  EXPECT_NEAR(search.value(), -6.0, 1e-5);
}

TEST(PatternSearch, InfeasibleStartDoesNotMove) {
  Function f([](const SearchPoint&) { return kInf; });
  PatternSearch search(f, PatternSearchSettings{});
  EXPECT_FALSE(search.start(kOrigin));
  search.run(1000);
  EXPECT_EQ(search.evaluations(), 1);
  EXPECT_FALSE(search.feasible());
}

TEST(PatternSearch, BudgetStopsTheSearchAndAContinuationFinishesIt) {
  Function f(quadratic);
  PatternSearch search(f, tight());
  ASSERT_TRUE(search.start(kOrigin));
  search.run(40);
  EXPECT_FALSE(search.converged());
  EXPECT_LE(search.evaluations(), 1 + 40 + 1);  // a speculative step may finish its move
  const double early = search.value();
  search.run(20000);
  EXPECT_TRUE(search.converged());
  EXPECT_LT(search.value(), early);
  EXPECT_LT(distance_to_target(search.point()), 1e-4);
}

TEST(PatternSearch, IsDeterministic) {
  auto run = [] {
    Function f(kinked);
    PatternSearch search(f, PatternSearchSettings{});
    search.start(point({0.9, -0.9, 0.0, 0.2, -0.4, 0.6}));
    search.run(500);
    return std::make_pair(search.point(), search.evaluations());
  };
  const auto a = run(), b = run();
  EXPECT_EQ(a.first, b.first);  // bit for bit
  EXPECT_EQ(a.second, b.second);
}
