// Inverse kinematics: closed form on both presets (round trip, branch count against docs/robots.md /
// Corke's textbook formulas written out here), numerical IK on chains outside the elbow family,
// and the failure reasons.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "solvers/robot/ik.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/presets.hpp"

using namespace robotour;

// The joint count of the 3-joint arms (elbow3, puma560) used here.
constexpr int kArmDof = 3;

namespace {
constexpr double kPi = std::numbers::pi;

Vec3 random_config(const RobotModel& m, std::mt19937& rng) {
  Vec3 q;
  for (int i = 0; i < kArmDof; ++i) q[i] = std::uniform_real_distribution<double>(m.lower[i], m.upper[i])(rng);
  return q;
}

// Test-local limit check: some q + 2πk inside [lower, upper] for every joint.
bool within_limits(const RobotModel& m, const Vec3& q) {
  for (int i = 0; i < kArmDof; ++i) {
    bool ok = false;
    for (int k = -3; k <= 3 && !ok; ++k) ok = q[i] + 2 * kPi * k >= m.lower[i] && q[i] + 2 * kPi * k <= m.upper[i];
    if (!ok) return false;
  }
  return true;
}

bool same_angles(const Vec3& a, const Vec3& b, double tol) {
  for (int i = 0; i < kArmDof; ++i)
    if (std::abs(std::remainder(a[i] - b[i], 2 * kPi)) > tol) return false;
  return true;
}

// Textbook candidates (up to four), not yet checked against the chain or the limits.
std::vector<Vec3> elbow3_textbook(const Vec3& p) {  // docs/robots.md's closed form, inverted by hand
  std::vector<Vec3> out;
  const double rho = std::hypot(p.x(), p.y()), az = std::atan2(p.y(), p.x());
  for (const double sigma : {1.0, -1.0}) {
    const double r = sigma * rho, h = p.z() - 0.5;
    const double c3 = (r * r + h * h - 1.28) / 1.28;
    if (std::abs(c3) > 1) continue;
    for (const double e : {1.0, -1.0}) {
      const double q3 = e * std::acos(c3);
      const double q2 = std::atan2(h, r) - std::atan2(0.8 * std::sin(q3), 0.8 + 0.8 * std::cos(q3));
      out.emplace_back(sigma > 0 ? az : az + kPi, q2, q3);
    }
  }
  return out;
}

std::vector<Vec3> puma560_textbook(const Vec3& p) {  // Corke/Paul: arm left/right, elbow up/down
  std::vector<Vec3> out;
  const double a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318;
  const double rho = std::hypot(p.x(), p.y());
  if (rho < d3) return out;
  const double l3 = std::hypot(a3, d4), psi = std::atan2(d4, a3);
  for (const double arm : {1.0, -1.0}) {
    const double q1 = std::atan2(p.y(), p.x()) + (arm > 0 ? std::asin(d3 / rho) : kPi - std::asin(d3 / rho));
    const double v = p.x() * std::cos(q1) + p.y() * std::sin(q1);
    const double c = (v * v + p.z() * p.z() - a2 * a2 - l3 * l3) / (2 * a2 * l3);
    if (std::abs(c) > 1) continue;
    for (const double e : {1.0, -1.0}) {
      const double q3 = -psi + e * std::acos(c);
      const double q2 = std::atan2(p.z(), v) - std::atan2(l3 * std::sin(q3 + psi), a2 + l3 * std::cos(q3 + psi));
      out.emplace_back(q1, q2, q3);
    }
  }
  return out;
}

// How many distinct in-limit configurations reach p, counted from the textbook candidates.
int independent_count(const RobotModel& m, const std::vector<Vec3>& candidates, const Vec3& p) {
  std::vector<Vec3> kept;
  for (const Vec3& q : candidates) {
    if ((tip_position(m, q) - p).norm() > 1e-9 || !within_limits(m, q)) continue;
    bool dup = false;
    for (const Vec3& k : kept) dup = dup || same_angles(k, q, 1e-9);
    if (!dup) kept.push_back(q);
  }
  return static_cast<int>(kept.size());
}

// Everything solve_ik promises about one target.
void expect_valid_solutions(const RobotModel& m, const Vec3& p, const std::vector<IkSolution>& sols) {
  std::set<std::string> names;
  for (std::size_t k = 0; k < sols.size(); ++k) {
    const IkSolution& s = sols[k];
    EXPECT_LT((tip_position(m, s.q) - p).norm(), 1e-9) << m.name << " " << s.branch << " p = " << p.transpose();
    for (int i = 0; i < kArmDof; ++i) {
      EXPECT_GE(s.q[i], m.lower[i]) << s.branch;
      EXPECT_LE(s.q[i], m.upper[i]) << s.branch;
    }
    EXPECT_TRUE(names.insert(s.branch).second) << "duplicate branch " << s.branch;
    for (std::size_t j = 0; j < k; ++j) EXPECT_FALSE(same_angles(sols[j].q, s.q, 1e-9)) << "duplicate configuration";
  }
}

void round_trip(const RobotModel& m, unsigned seed, int points) {
  std::mt19937 rng(seed);
  for (int k = 0; k < points; ++k) {
    const Vec3 q = random_config(m, rng);
    const Vec3 p = tip_position(m, q);
    const auto sols = solve_ik(m, p);
    expect_valid_solutions(m, p, sols);
    bool found = false;
    for (const auto& s : sols) found = found || same_angles(s.q, q, 1e-6);
    EXPECT_TRUE(found) << m.name << ": the configuration that produced p is not among its solutions, q = " << q.transpose();
    // The order is fixed: front_up, front_down, back_up, back_down (those present).
    const auto& order = elbow_branch_names();
    std::size_t pos = 0;
    for (const auto& s : sols) {
      const auto it = std::find(order.begin() + pos, order.end(), s.branch);
      ASSERT_NE(it, order.end()) << "branch " << s.branch << " out of order or unknown";
      pos = static_cast<std::size_t>(it - order.begin()) + 1;
    }
  }
}

// elbow3 with its shoulder axis tilted out of the horizontal: no closed form applies.
RobotModel tilted_shoulder_arm() {
  RobotModel m = make_elbow3();
  m.name = "tilted";
  m.joints[1].rotation = Eigen::AngleAxisd(0.35, Vec3::UnitX()).toRotationMatrix();
  m.joints[1].origin = Vec3(0.1, 0.0, 0.5);
  return m;
}
}  // namespace

TEST(Ik, ClosedFormDetected) {
  EXPECT_TRUE(has_closed_form_ik(make_elbow3()));
  EXPECT_TRUE(has_closed_form_ik(make_puma560()));
  EXPECT_TRUE(has_closed_form_ik(make_puma560(Vec3(0.4, 1.0, -2.0))));
  EXPECT_FALSE(has_closed_form_ik(tilted_shoulder_arm()));
}

TEST(Ik, Elbow3RoundTrip) { round_trip(make_elbow3(), 21, 1000); }
TEST(Ik, Puma560RoundTrip) { round_trip(make_puma560(), 22, 1000); }

TEST(Ik, BranchCountMatchesTextbookFormulas) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> box(-1.8, 1.8);
  for (const RobotModel& m : {make_elbow3(), make_puma560()}) {
    std::map<int, int> histogram;
    for (int k = 0; k < 2000; ++k) {
      const Vec3 p(box(rng), box(rng), box(rng) * 0.7 + (m.name == "elbow3" ? 0.5 : 0.0));
      const auto sols = solve_ik(m, p);
      const int expect = independent_count(m, m.name == "elbow3" ? elbow3_textbook(p) : puma560_textbook(p), p);
      EXPECT_EQ(static_cast<int>(sols.size()), expect) << m.name << " p = " << p.transpose();
      expect_valid_solutions(m, p, sols);
      ++histogram[expect];
    }
    // The sample must exercise every case: unreachable, limited by the joint ranges, all four.
    EXPECT_GT(histogram[0], 0) << m.name;
    EXPECT_GT(histogram[4], 0) << m.name;
    EXPECT_GT(histogram[1] + histogram[2] + histogram[3], 0) << m.name;
  }
}

TEST(Ik, WellInsideTheWorkspaceAllFourBranches) {
  // High above and close to the waist, both elbows fit the joint ranges facing the point and
  // reaching back over the column.
  const RobotModel m = make_elbow3();
  const Vec3 p(0.1732, 0.1, 1.8);
  const auto sols = solve_ik(m, p);
  ASSERT_EQ(sols.size(), 4u);
  EXPECT_EQ(sols[0].branch, "front_up");
  EXPECT_EQ(sols[1].branch, "front_down");
  EXPECT_EQ(sols[2].branch, "back_up");
  EXPECT_EQ(sols[3].branch, "back_down");
  const double azimuth = std::atan2(p.y(), p.x());
  const Vec3 shoulder(0.0, 0.0, 0.5);
  for (const IkSolution& s : sols) {
    const bool front = std::abs(std::remainder(s.q[0] - azimuth, 2 * kPi)) < kPi / 2;
    EXPECT_EQ(front, s.branch.rfind("front", 0) == 0) << s.branch;
    // up: the elbow lies above the shoulder–target line where it passes the elbow horizontally.
    RobotData d;
    forward_kinematics(m, d, s.q);
    const Vec3 elbow = d.world_origin[2];
    const Vec3 dir = Vec3(p.x(), p.y(), 0.0).normalized();
    const double along = (elbow - shoulder).dot(dir) / (p - shoulder).dot(dir);
    const double line_z = shoulder.z() + along * (p.z() - shoulder.z());
    EXPECT_EQ(elbow.z() > line_z, s.branch.find("_up") != std::string::npos) << s.branch;
  }
}

TEST(Ik, BundledDrillingPointsReachableFrontUp) {  // docs/problem.md: the 8 points on the plane x = 1 m
  const double yz[8][2] = {{-0.55, 0.20}, {-0.05, 0.15}, {0.50, 0.25}, {-0.60, 0.75},
                           {0.55, 0.70}, {0.05, 0.65}, {-0.30, 1.10}, {0.35, 1.05}};
  for (const auto& p : yz) {
    const auto sols = solve_ik(make_elbow3(), Vec3(1.0, p[0], p[1]));
    ASSERT_FALSE(sols.empty());
    EXPECT_EQ(sols[0].branch, "front_up");
  }
}

TEST(Ik, NumericalIkOnTiltedShoulder) {
  const RobotModel m = tilted_shoulder_arm();
  std::mt19937 rng(24);
  for (int k = 0; k < 60; ++k) {
    const Vec3 q = random_config(m, rng);
    const Vec3 p = tip_position(m, q);
    const auto sols = solve_ik(m, p);
    expect_valid_solutions(m, p, sols);
    bool found = false;
    for (const auto& s : sols) found = found || same_angles(s.q, q, 1e-6);
    EXPECT_TRUE(found) << "q = " << q.transpose();
  }
  EXPECT_TRUE(solve_ik(m, Vec3(3.0, 0.0, 0.5)).empty());
  EXPECT_NE(ik_failure_reason(m, Vec3(3.0, 0.0, 0.5)).find("out of reach"), std::string::npos);
}

TEST(Ik, NumericalIkNamesAgreeWithClosedForm) {
  // A waist tilted by 1e-7 rad leaves the elbow family (numerical path) but not the geometry.
  const RobotModel exact = make_elbow3();
  RobotModel tilted = exact;
  tilted.joints[0].rotation = Eigen::AngleAxisd(1e-7, Vec3::UnitX()).toRotationMatrix();
  ASSERT_FALSE(has_closed_form_ik(tilted));
  const Vec3 p(0.5, 0.3, 0.4);
  const auto closed = solve_ik(exact, p), numerical = solve_ik(tilted, p);
  ASSERT_EQ(closed.size(), numerical.size());
  for (std::size_t k = 0; k < closed.size(); ++k) {
    EXPECT_EQ(closed[k].branch, numerical[k].branch);
    EXPECT_TRUE(same_angles(closed[k].q, numerical[k].q, 1e-5));
  }
}

TEST(Ik, FailureReasons) {
  const RobotModel elbow3 = make_elbow3(), puma = make_puma560();
  EXPECT_EQ(ik_failure_reason(elbow3, Vec3(1.0, 0.0, 0.5)), "");
  EXPECT_TRUE(solve_ik(elbow3, Vec3(2.0, 0.0, 0.5)).empty());
  EXPECT_NE(ik_failure_reason(elbow3, Vec3(2.0, 0.0, 0.5)).find("out of reach"), std::string::npos);
  // The PUMA's shoulder offset d3 leaves a 0.15 m cylinder around the waist axis it cannot enter.
  EXPECT_TRUE(solve_ik(puma, Vec3(0.05, 0.0, 0.3)).empty());
  EXPECT_NE(ik_failure_reason(puma, Vec3(0.05, 0.0, 0.3)).find("inner hole"), std::string::npos);
  // An arm with unequal links cannot fold its tip onto the shoulder.
  RobotModel short_forearm = elbow3;
  short_forearm.tip = Vec3(0.4, 0.0, 0.0);
  EXPECT_TRUE(solve_ik(short_forearm, Vec3(0.1, 0.0, 0.55)).empty());
  EXPECT_NE(ik_failure_reason(short_forearm, Vec3(0.1, 0.0, 0.55)).find("inner hole"), std::string::npos);
  // Reachable geometrically, but the waist may only turn ±10°.
  RobotModel narrow = elbow3;
  narrow.lower[0] = -10 * kPi / 180;
  narrow.upper[0] = 10 * kPi / 180;
  EXPECT_TRUE(solve_ik(narrow, Vec3(0.0, 1.0, 0.5)).empty());
  const std::string why = ik_failure_reason(narrow, Vec3(0.0, 1.0, 0.5));
  EXPECT_NE(why.find("joint limits"), std::string::npos) << why;
  EXPECT_NE(why.find("waist"), std::string::npos) << why;
}
