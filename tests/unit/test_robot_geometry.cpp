// The collision geometry of the bundled URDF arms (jobs/robots/*.urdf, docs/robots.md): every
// moving body has shapes, and they hold what the same files say from independent sources: each
// body's centre of mass (the makers' or ROS-Industrial's inertial data) and the tool point (the
// kinematics), at random configurations. Their inertial and joint data are unchanged (test_urdf).
#include <gtest/gtest.h>

#include <random>

#include "io/cell_from_job.hpp"
#include "io/urdf_loader.hpp"
#include "solvers/robot/kinematics.hpp"

using namespace robotour;

namespace {

const std::string kRobots = std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/robots/";
// Points on a shape's surface count as inside it (rounding of the pose products).
constexpr double kOnSurface = 1e-9;

bool inside(const Shape& shape, const Pose& pose, const Vec3& world) {
  const Vec3 p = pose.rotation.transpose() * (world - pose.translation);
  if (const auto* b = std::get_if<Box>(&shape)) return (p.cwiseAbs() - 0.5 * b->size).maxCoeff() <= kOnSurface;
  if (const auto* c = std::get_if<Cylinder>(&shape))
    return p.head<2>().norm() <= c->radius + kOnSurface && std::abs(p.z()) <= 0.5 * c->length + kOnSurface;
  if (const auto* s = std::get_if<Sphere>(&shape)) return p.norm() <= s->radius + kOnSurface;
  return false;  // no meshes on the bundled arms
}

struct Arm {
  std::string file;
  std::vector<std::string> joints;  // empty: the loader's default three
};

void check_arm(const Arm& arm) {
  UrdfChainSpec spec;
  spec.file = kRobots + arm.file;
  spec.joints = arm.joints;
  const RobotModel model = load_urdf_model(spec);
  Cell cell;
  cell.settings.enabled = true;
  cell.links = load_urdf_link_shapes(spec);
  EXPECT_NO_THROW(check_collision_geometry(cell, model, "job.yaml", spec.file)) << arm.file;
  std::mt19937 rng(11);
  RobotData data;
  for (int trial = 0; trial < 50; ++trial) {
    JointVec q(model.dof());
    for (int j = 0; j < model.dof(); ++j)
      q[j] = std::uniform_real_distribution<double>(std::max(model.lower[j], -3.0), std::min(model.upper[j], 3.0))(rng);
    const Vec3 tip = forward_kinematics(model, data, q);
    const auto world = [&](const LinkShape& s) {
      return s.body == kBaseBody ? s.pose : Pose{data.world_rotation[s.body], data.world_origin[s.body]}.then(s.pose);
    };
    for (int body = 0; body < model.dof(); ++body) {
      if (model.joints[body].link.mass == 0) continue;
      const Vec3 com = data.world_origin[body] + data.world_rotation[body] * model.joints[body].link.com;
      bool held = false;
      for (const LinkShape& s : cell.links) held = held || (s.body == body && inside(s.shape, world(s), com));
      EXPECT_TRUE(held) << arm.file << ": the centre of mass of joint " << model.joints[body].name << "'s body";
    }
    bool tip_held = false;
    for (const LinkShape& s : cell.links) tip_held = tip_held || (s.body >= 0 && inside(s.shape, world(s), tip));
    EXPECT_TRUE(tip_held) << arm.file << ": the tool point";
  }
}

}  // namespace

TEST(RobotGeometry, Ur5) { check_arm({"ur5.urdf", {"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"}}); }
TEST(RobotGeometry, AbbIrb120) {
  check_arm({"abb_irb120.urdf", {"joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6"}});
}
TEST(RobotGeometry, Puma560SixJoints) {
  check_arm({"puma560.urdf", {"waist", "shoulder", "elbow", "wrist_roll", "wrist_bend", "wrist_swivel"}});
}
TEST(RobotGeometry, Elbow3) { check_arm({"elbow3.urdf", {}}); }
