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

#include "engine/configurations.hpp"
#include "engine/job_plan.hpp"
#include "solvers/robot/kinematics.hpp"

using namespace robotour;

namespace {

const std::string kJob = std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/cell_ur5/cell_ur5.yaml";
// The generator's defaults (scripts/generate_cell_panel.py) and the job's placement.
constexpr double kRadius = 1.2, kThickness = 0.003, kWidth = 0.6, kLength = 0.4;
const Vec3 kPanelAt(0.45, 0.0, -0.1);
constexpr double kSampleStep = 0.01;  // m between surface samples of a link shape

// Distance from a world point to the panel solid (0 inside), from its cylindrical coordinates.
double panel_distance(const Vec3& world) {
  const Vec3 p = world - kPanelAt;
  const double dy = p.y(), dz = p.z() + kRadius;  // about the cylinder's axis (x, 0, -R)
  const double r = std::hypot(dy, dz), theta = std::atan2(dy, dz);
  const double dr = std::max({r - kRadius, kRadius - kThickness - r, 0.0});
  const double darc = std::max(std::abs(theta) - 0.5 * kWidth / kRadius, 0.0) * r;
  const double dx = std::max(std::abs(p.x()) - 0.5 * kLength, 0.0);
  return std::sqrt(dr * dr + darc * darc + dx * dx);
}

double box_distance(const Box& box, const Pose& pose, const Vec3& world) {
  const Vec3 p = pose.rotation.transpose() * (world - pose.translation);
  return (p.cwiseAbs() - 0.5 * box.size).cwiseMax(0.0).norm();
}

// Points on the surface of a link shape, in its own frame, about kSampleStep apart.
std::vector<Vec3> surface_samples(const Shape& shape) {
  std::vector<Vec3> out;
  const auto steps = [](double extent) { return std::max(2, static_cast<int>(std::ceil(extent / kSampleStep)) + 1); };
  if (const auto* c = std::get_if<Cylinder>(&shape)) {
    const int around = steps(2 * std::numbers::pi * c->radius), along = steps(c->length), across = steps(c->radius);
    for (int i = 0; i < along; ++i)
      for (int k = 0; k < around; ++k) {
        const double a = 2 * std::numbers::pi * k / around, z = c->length * (double(i) / (along - 1) - 0.5);
        out.emplace_back(c->radius * std::cos(a), c->radius * std::sin(a), z);
      }
    for (double z : {-0.5 * c->length, 0.5 * c->length})  // the end caps
      for (int j = 0; j < across; ++j)
        for (int k = 0; k < around; ++k) {
          const double a = 2 * std::numbers::pi * k / around, r = c->radius * j / (across - 1);
          out.emplace_back(r * std::cos(a), r * std::sin(a), z);
        }
  } else if (const auto* s = std::get_if<Sphere>(&shape)) {
    const int n = steps(std::numbers::pi * s->radius);
    for (int i = 0; i <= n; ++i)
      for (int k = 0; k < 2 * n; ++k) {
        const double polar = std::numbers::pi * i / n, a = std::numbers::pi * k / n;
        out.push_back(s->radius * Vec3(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), std::cos(polar)));
      }
  } else if (const auto* b = std::get_if<Box>(&shape)) {
    const Vec3 h = 0.5 * b->size;
    const int nx = steps(b->size.x()), ny = steps(b->size.y()), nz = steps(b->size.z());
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j)
        for (int k = 0; k < nz; ++k) {
          const Vec3 p(-h.x() + b->size.x() * i / (nx - 1), -h.y() + b->size.y() * j / (ny - 1), -h.z() + b->size.z() * k / (nz - 1));
          if (i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1) out.push_back(p);
        }
  }
  return out;
}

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
