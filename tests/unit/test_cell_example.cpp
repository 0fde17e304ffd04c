// The example cell jobs/cell_ur5/ (docs/cell.md): its panel, holes and clamp are as the generator
// states, every hole is reachable with the drill along minus its normal, and every hole has
// configurations whose arm and drill keep the clearance from the panel and the clamp. Distances
// here come from the panel's analytic shape (a cylindrical shell) and point samples on the link
// shapes about kSampleStep apart, a check independent of the mesh and of the collision solver. It
// shows that the cell is feasible; it certifies nothing between the samples (the collision
// check's job, docs/collision.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "api/pipeline.hpp"
#include "engine/pipeline/configurations.hpp"
#include "solvers/robot/kinematics.hpp"
#include "tests/support/cell_ur5_geometry.hpp"

using namespace robotour;

namespace {

using namespace cell_ur5;

}  // namespace

TEST(CellExample, EveryHoleHasConfigurationsClearOfThePanelAndTheClamp) {
  const JobPlan plan = load_job_plan(kJob, {});
  const Cell cell = plan.cell.description();
  ASSERT_TRUE(cell.checks_collision());
  ASSERT_EQ(cell.obstacles.size(), 2u);
  const auto& panel = std::get<std::shared_ptr<const TriangleMesh>>(cell.obstacles[0].shape);
  EXPECT_TRUE(panel->closed);
  // The mesh's vertices lie on the analytic shell (to float32 rounding), so it is the same panel.
  for (const Vec3& v : panel->vertices) EXPECT_LT(panel_distance(cell.obstacles[0].pose.apply(v)), 1e-6);
  const Box& clamp = std::get<Box>(cell.obstacles[1].shape);
  const double clearance = cell.settings.clearance;
  ASSERT_GE(plan.points.size(), 100u);
  for (std::size_t i = 0; i < plan.points.size(); ++i) {  // the tool tip stands off the surface by 10 mm
    EXPECT_NEAR(panel_distance(plan.points[i]), 0.01, 1e-9) << "P" << i + 1;
    // The clamp's edge is 50 mm from the nearest holes' axes: room for the 20 mm drill and the clearance.
    EXPECT_GT(box_distance(clamp, cell.obstacles[1].pose, plan.points[i]), 0.05 - 1e-9) << "P" << i + 1;
  }

  std::vector<std::pair<const LinkShape*, std::vector<Vec3>>> samples;
  for (const LinkShape& s : cell.links)
    if (s.body != kBaseBody) samples.emplace_back(&s, surface_samples(s.shape));
  const std::vector<Configuration> configs = compute_configurations(plan);
  std::vector<int> clear(plan.points.size(), 0);
  RobotData data;
  for (const Configuration& c : configs) {
    forward_kinematics(plan.model, data, c.q);
    double least = std::numeric_limits<double>::infinity();
    for (const auto& [shape, points] : samples) {
      const Pose world = Pose{data.world_rotation[shape->body], data.world_origin[shape->body]}.then(shape->pose);
      for (const Vec3& p : points) {
        const Vec3 w = world.apply(p);
        least = std::min({least, panel_distance(w), box_distance(clamp, cell.obstacles[1].pose, w)});
      }
    }
    if (least >= clearance) ++clear[c.point];
  }
  int total = 0;
  for (std::size_t i = 0; i < clear.size(); ++i) {
    EXPECT_GT(clear[i], 0) << "P" << i + 1 << ": every configuration comes within the clearance of the panel or the clamp";
    total += clear[i];
  }
  std::printf("[ measure  ] %d of %zu configurations keep %.3f m from panel and clamp (sampled)\n", total, configs.size(),
              clearance);
}
