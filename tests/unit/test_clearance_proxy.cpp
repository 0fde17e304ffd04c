// The optimisers' cheap model of the cell (clearance_proxy.hpp, obstacle_field.hpp), on the
// example cell: the obstacle field against the panel's and the clamp's closed forms (independent
// of the mesh and of FCL), and the proxy's margin against FCL's exact closest pair. The proxy
// certifies nothing; these bounds say how well it steers the optimisers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "api/pipeline.hpp"
#include "solvers/collision/clearance_proxy.hpp"
#include "solvers/collision/collision_model.hpp"
#include "tests/support/cell_ur5_geometry.hpp"

using namespace robotour;

namespace {

const JobPlan& example_plan() {
  static const JobPlan plan = load_job_plan(cell_ur5::kJob, {});
  return plan;
}

// The distance to the example cell's obstacles from their closed forms.
double exact_obstacle_distance(const Cell& cell, const Vec3& x) {
  const CellObstacle& clamp = cell.obstacles[1];
  return std::min(cell_ur5::panel_distance(x), cell_ur5::box_distance(std::get<Box>(clamp.shape), clamp.pose, x));
}

JointVec random_configuration(const RobotModel& m, std::mt19937_64& rng) {
  JointVec q(m.dof());
  for (int j = 0; j < m.dof(); ++j)
    q[j] = std::uniform_real_distribution<double>(std::max(m.lower[j], -M_PI), std::min(m.upper[j], M_PI))(rng);
  return q;
}

}  // namespace

TEST(ClearanceProxyField, MatchesThePanelsAndTheClampsClosedFormsWhereTheArmsSpheresAre) {
  const CollisionModel& model = *example_plan().cell.collision;
  const ObstacleField& field = model.clearance_proxy().field();
  const Cell& cell = model.cell();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(-0.1, 1.0), y(-0.5, 0.5), z(-0.35, 0.15);
  int checked = 0;
  double worst = 0.0;
  for (int k = 0; k < 200000 && checked < 2000; ++k) {
    const Vec3 p(x(rng), y(rng), z(rng));
    const double exact = exact_obstacle_distance(cell, p);
    // Where a row is near its bound: a sphere's centre 2.5 cm or more from the obstacles, and
    // within the field's reach less a node's spacing.
    if (exact < 0.025 || exact > ObstacleField::kReach - ObstacleField::kSpacing) continue;
    ++checked;
    worst = std::max(worst, std::abs(field.distance(p) - exact));
  }
  EXPECT_EQ(checked, 2000);
  // The largest errors lie where the nearest obstacle changes (a crease of the distance, between
  // the panel and the clamp or around the panel's edges): there the interpolation cuts the
  // corner by up to about a quarter of the spacing. Elsewhere it is far closer.
  EXPECT_LT(worst, 0.3 * ObstacleField::kSpacing);
  // Far from everything the field reads its reach, with no gradient.
  Vec3 g;
  EXPECT_EQ(field.distance(Vec3(5.0, 5.0, 5.0), &g), ObstacleField::kReach);
  EXPECT_EQ(g.norm(), 0.0);
}

TEST(ClearanceProxyField, ItsGradientIsTheInterpolationsDerivative) {
  const ObstacleField& field = example_plan().cell.collision->clearance_proxy().field();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(0.2, 0.7), y(-0.3, 0.3), z(-0.2, 0.05);
  constexpr double kStep = 1e-7;
  for (int k = 0; k < 200; ++k) {
    const Vec3 p(x(rng), y(rng), z(rng));
    Vec3 g;
    field.distance(p, &g);
    for (int a = 0; a < 3; ++a) {
      Vec3 e = Vec3::Zero();
      e[a] = kStep;
      const double fd = (field.distance(p + e) - field.distance(p - e)) / (2 * kStep);
      EXPECT_NEAR(g[a], fd, 1e-5) << "at " << p.transpose() << ", axis " << a;
    }
  }
}

TEST(ClearanceProxy, ItsMarginFollowsFclsClosestPairOnTheExampleCell) {
  const CollisionModel& model = *example_plan().cell.collision;
  const ClearanceProxy& proxy = model.clearance_proxy();
  CollisionData data(model);
  std::mt19937_64 rng(11);
  int near = 0;
  double worst = 0.0;
  for (int k = 0; k < 400; ++k) {
    data.set_configuration(random_configuration(model.model(), rng));
    PairDistance d;
    const int closest = data.closest_pair(true, d);
    ASSERT_GE(closest, 0);
    const double exact = d.distance - model.pairs()[static_cast<std::size_t>(closest)].required;
    // Clear and within 5 cm of a bound, where a row steers the optimiser (a penetration's depth
    // is measured differently by spheres and by FCL).
    if (exact < 0.0 || exact > 0.05) continue;
    ++near;
    worst = std::max(worst, std::abs(proxy.margin(data) - exact));
  }
  EXPECT_GT(near, 20);
  // The spheres stop a radius short of a cylinder's ends and leave its rim out by 0.41 radius
  // (2 cm on the elbow's housing), and they stand out of a box's edges: the proxy steers, the
  // certified check decides.
  EXPECT_LT(worst, 0.03);
}

TEST(ClearanceProxy, ItsGradientMatchesFiniteDifferences) {
  const CollisionModel& model = *example_plan().cell.collision;
  const ClearanceProxy& proxy = model.clearance_proxy();
  CollisionData data(model);
  std::mt19937_64 rng(5);
  constexpr double kStep = 1e-7;
  int compared = 0;
  for (int k = 0; k < 100; ++k) {
    const JointVec q = random_configuration(model.model(), rng);
    data.set_configuration(q);
    JointVec g;
    proxy.margin(data, &g);
    for (int j = 0; j < q.size(); ++j) {
      JointVec up = q, down = q;
      up[j] += kStep;
      down[j] -= kStep;
      data.set_configuration(up);
      const double m_up = proxy.margin(data);
      data.set_configuration(down);
      const double m_down = proxy.margin(data);
      // A step that changes which sphere pair is closest has no derivative to compare.
      const double fd = (m_up - m_down) / (2 * kStep);
      if (std::abs(fd - g[j]) > 1e-4 && std::abs(fd - g[j]) > 1e-3 * std::abs(g[j])) {
        ADD_FAILURE() << "joint " << j << ": gradient " << g[j] << ", finite difference " << fd;
      }
      ++compared;
    }
  }
  EXPECT_EQ(compared, 600);
}
