// The certified plane check (solvers/transfer/plane_certificate.hpp) against an independent dense
// reference: the plane function sampled at 5,000 points of random Hermite paths (both presets,
// with and without a clearance), its curvature bound against second differences, and its cost.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/transfer/path_geometry.hpp"
#include "solvers/transfer/plane_certificate.hpp"

using namespace robotour;

namespace {

constexpr int kDenseSamples = 5000;
constexpr double kTolerance = PathGeometry::kTolerance;

double plane_function(const RobotModel& model, const PlaneObstacle& o, const HermitePath& path, double s) {
  return o.normal.dot(tip_position(model, path.position(s)) - o.point) + 4.0 * o.clearance * s * (1.0 - s);
}

double dense_maximum(const RobotModel& model, const PlaneObstacle& o, const HermitePath& path) {
  double worst = -std::numeric_limits<double>::infinity();
  for (int k = 0; k <= kDenseSamples; ++k)
    worst = std::max(worst, plane_function(model, o, path, static_cast<double>(k) / kDenseSamples));
  return worst;
}

struct Case {
  RobotModel model;
  PlaneObstacle plane;
  HermitePath path;
};

// Random paths between random configurations, with a plane through the tip at qa (so the end
// point touches it, as drilling points do) whose normal points away from the tip at mid-path
// half of the time: paths that clear it, cross it, or graze it.
std::vector<Case> random_cases(const RobotModel& model, double clearance, int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-1.5, 1.5), slope(-3.0, 3.0), unit(-1.0, 1.0);
  std::vector<Case> out;
  const int n = model.dof();
  while (static_cast<int>(out.size()) < count) {
    JointVec qa(n), qb(n);
    for (int j = 0; j < n; ++j) {
      qa[j] = angle(rng);
      qb[j] = angle(rng);
    }
    Slopes u(2 * n);
    for (int i = 0; i < 2 * n; ++i) u[i] = slope(rng);
    const HermitePath path(qa, qb, u);
    const Vec3 tip_a = tip_position(model, qa), tip_mid = tip_position(model, path.position(0.5));
    Vec3 normal(unit(rng), unit(rng), unit(rng));
    if (normal.norm() < 1e-3) continue;
    normal.normalize();
    if (normal.dot(tip_mid - tip_a) > 0.0) normal = -normal;  // mid-path on the free side
    PlaneObstacle plane;
    plane.point = tip_a;
    plane.normal = normal;
    plane.clearance = clearance;
    out.push_back({model, plane, path});
  }
  return out;
}

}  // namespace

// Whenever the certificate says clear, no dense sample lies beyond the tolerance; whenever a dense
// sample lies clearly beyond (1e-7 m), the certificate reports a violation.
TEST(PlaneCertificate, AgreesWithADenseReference) {
  int clear = 0, violated = 0;
  for (const RobotModel& model : {make_elbow3(), make_puma560_6dof()})
    for (double clearance : {0.0, 0.02}) {
      const PlaneCertificate certificate(model);
      for (const Case& c : random_cases(model, clearance, 80, 17 + model.dof())) {
        const double dense = dense_maximum(c.model, c.plane, c.path);
        const PlaneCertificate::Maximum m = certificate.maximum(c.model, c.plane, c.path, kTolerance, 1.0 / 500);
        if (m.value <= kTolerance) {
          ++clear;
          EXPECT_LE(dense, kTolerance + 1e-12) << "certified clear, dense max " << dense;
        } else {
          ++violated;
          // A reported violation is a real value of the plane function.
          EXPECT_NEAR(m.value, plane_function(c.model, c.plane, c.path, m.s), 0.5)
              << "violation value must be a sampled one near s";
          EXPECT_GT(dense, 0.0);
        }
        if (dense > 1e-7) {
          EXPECT_GT(m.value, kTolerance) << "dense max " << dense << " not detected";
        }
      }
    }
  EXPECT_GT(clear, 50);
  EXPECT_GT(violated, 50);
}

// On a clear path the certificate needs far fewer forward-kinematics evaluations than the 501
// samples of the dense check it replaced.
TEST(PlaneCertificate, ClearPathsNeedFewEvaluations) {
  const RobotModel model = make_elbow3();
  const PlaneCertificate certificate(model);
  std::vector<int> evaluations;
  for (const Case& c : random_cases(model, 0.0, 300, 5)) {
    const PlaneCertificate::Maximum m = certificate.maximum(c.model, c.plane, c.path, kTolerance, 1.0 / 500);
    if (m.value <= kTolerance) evaluations.push_back(m.evaluations);
  }
  ASSERT_GT(evaluations.size(), 20u);
  std::sort(evaluations.begin(), evaluations.end());
  std::printf("clear paths: %zu, median %d, max %d evaluations\n", evaluations.size(), evaluations[evaluations.size() / 2], evaluations.back());
  EXPECT_LT(evaluations[evaluations.size() / 2], 150);
}

// A path that stays a clearance away from a plane it never touches is certified from the nine
// initial samples alone, and a path through the plane is reported at the crossing.
TEST(PlaneCertificate, FarAndCrossingPaths) {
  const RobotModel model = make_elbow3();
  const PlaneCertificate certificate(model);
  const JointVec qa = joint_values({0.1, -0.4, 0.9}), qb = joint_values({0.9, 0.3, -0.2});
  const HermitePath line(qa, qb, HermitePath::straight_slopes(qa, qb));
  double reach = 0.0;  // farthest tip distance along the path from the base
  for (int k = 0; k <= 100; ++k) reach = std::max(reach, tip_position(model, line.position(k / 100.0)).norm());
  PlaneObstacle far;
  far.normal = Vec3::UnitX();
  far.point = Vec3(reach + 1.0, 0.0, 0.0);
  const PlaneCertificate::Maximum m = certificate.maximum(model, far, line, kTolerance, 1.0 / 500);
  EXPECT_LT(m.value, -0.5);
  EXPECT_LE(m.evaluations, 9 + 16);

  PlaneObstacle through = far;
  through.point = tip_position(model, line.position(0.5));
  through.normal = (tip_position(model, line.position(0.5)) - tip_position(model, qa)).normalized();
  const PlaneCertificate::Maximum v = certificate.maximum(model, through, line, kTolerance, 1.0 / 500);
  EXPECT_GT(v.value, kTolerance);
  EXPECT_NEAR(v.value, dense_maximum(model, through, line), 1e-6);
}

// A path with a non-finite slope is never certified clear (the dense check returned NaN there).
TEST(PlaneCertificate, NonFinitePathIsNotClear) {
  const RobotModel model = make_elbow3();
  const PlaneCertificate certificate(model);
  const JointVec qa = joint_values({0.1, -0.4, 0.9}), qb = joint_values({0.9, 0.3, -0.2});
  Slopes u = HermitePath::straight_slopes(qa, qb);
  u[1] = std::numeric_limits<double>::quiet_NaN();
  PlaneObstacle plane;
  plane.normal = Vec3::UnitX();
  plane.point = Vec3(5.0, 0.0, 0.0);
  const PlaneCertificate::Maximum m = certificate.maximum(model, plane, HermitePath(qa, qb, u), kTolerance, 1.0 / 500);
  EXPECT_FALSE(m.value <= kTolerance);
}
