// URDF <collision> elements as link shapes: each lands on the body load_urdf_model lumps its link
// into, at the pose that forward kinematics of the model and urdfdom's own chain of link frames
// agree on (locked joints at their values, side branches included); mesh paths and URIs; errors.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>

#include <unistd.h>

#include "io/input_error.hpp"
#include "io/urdf_loader.hpp"
#include "solvers/robot/kinematics.hpp"
#include "tests/support/stl_files.hpp"

#include <unistd.h>

namespace fs = std::filesystem;
using namespace robotour;

namespace {

// One folder per process: ctest runs the cases of this file in parallel, each writing its own
// URDF and mesh variants.
const fs::path kDir =
    fs::path(::testing::TempDir()) / ("robotour_test_urdf_collision." + std::to_string(::getpid()));

// Three positioning joints, a locked joint between the first two, fixed side links on the base and
// on body 0, a mesh with a scale, several collisions on one link and a tip link beyond the last joint.
const char* kUrdf = R"(<robot name="shapes">
  <link name="world"><collision><origin xyz="0 0 -0.05"/><geometry><box size="0.4 0.3 0.1"/></geometry></collision></link>
  <joint name="pedestal_joint" type="fixed"><parent link="world"/><child link="pedestal"/><origin xyz="0.5 0 0" rpy="0 0 0.3"/></joint>
  <link name="pedestal"><collision><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.1" length="0.4"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="world"/><child link="link1"/><origin xyz="0 0 0.3" rpy="0.1 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="100" velocity="2"/></joint>
  <link name="link1">
    <inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <collision><origin xyz="0 0 0.1" rpy="0.2 -0.3 0.4"/><geometry><cylinder radius="0.06" length="0.2"/></geometry></collision></link>
  <joint name="cover_joint" type="fixed"><parent link="link1"/><child link="cover"/><origin xyz="0.05 0.02 0.1" rpy="0 0.5 0"/></joint>
  <link name="cover"><collision><origin xyz="0.01 0 0"/><geometry><sphere radius="0.03"/></geometry></collision></link>
  <joint name="jl" type="revolute"><parent link="link1"/><child link="link1b"/><origin xyz="0 0.1 0.2"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <link name="link1b"><collision><origin xyz="0.1 0 0" rpy="0 0 0.7"/><geometry><box size="0.2 0.05 0.04"/></geometry></collision></link>
  <joint name="j2" type="revolute"><parent link="link1b"/><child link="link2"/><origin xyz="0.2 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="100" velocity="2"/></joint>
  <link name="link2">
    <inertial><mass value="1"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/></inertial>
    <collision><origin xyz="0.1 0 0" rpy="0 0.2 0"/><geometry><mesh filename="meshes/part.stl" scale="0.5 0.5 0.5"/></geometry></collision></link>
  <joint name="j3" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="0.3 0 0" rpy="0 0 0.2"/>
    <axis xyz="0 1 1"/><limit lower="-3" upper="3" effort="100" velocity="2"/></joint>
  <link name="link3">
    <inertial><mass value="1"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/></inertial>
    <collision><origin xyz="0.1 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
    <collision><origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.03" length="0.1"/></geometry></collision></link>
  <joint name="tip_joint" type="fixed"><parent link="link3"/><child link="tip"/><origin xyz="0.2 0 0"/></joint>
  <link name="tip"><collision><geometry><box size="0.02 0.02 0.02"/></geometry></collision></link>
</robot>)";

std::string write(const fs::path& rel, const std::string& text) {
  const fs::path p = kDir / rel;
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// The mesh kUrdf names, beside it.
void write_part_mesh() {
  fs::create_directories(kDir / "meshes");
  robotour::testing::write_bytes((kDir / "meshes/part.stl").string(), robotour::testing::binary_stl(robotour::testing::tetrahedron()));
}

UrdfChainSpec spec_for(const std::string& file) {
  UrdfChainSpec spec;
  spec.file = file;
  spec.tip_link = "tip";  // the tree branches at the base and at link1
  spec.joints = {"j1", "j2", "j3"};
  spec.locked = {{"jl", 0.3}};
  return spec;
}

// urdfdom's own composition: a link's world pose = its parent's · joint origin · joint motion.
Pose link_world_pose(const urdf::ModelInterface& m, const std::string& link, const std::map<std::string, double>& value) {
  const auto l = m.getLink(link);
  if (!l->parent_joint) return Pose{};
  const urdf::Joint& j = *l->parent_joint;
  const urdf::Pose& o = j.parent_to_joint_origin_transform;
  const Pose origin{Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z).toRotationMatrix(),
                    Vec3(o.position.x, o.position.y, o.position.z)};
  Pose motion;
  if (j.type != urdf::Joint::FIXED) {
    const double q = value.count(j.name) ? value.at(j.name) : 0.0;
    motion.rotation = Eigen::AngleAxisd(q, Vec3(j.axis.x, j.axis.y, j.axis.z).normalized()).toRotationMatrix();
  }
  return link_world_pose(m, l->getParent()->name, value).then(origin).then(motion);
}

}  // namespace

TEST(UrdfCollision, ShapesRideOnTheirBodiesAtTheForwardKinematicsPose) {
  const std::string urdf = write("arm.urdf", kUrdf);
  write_part_mesh();
  const UrdfChainSpec spec = spec_for(urdf);
  const RobotModel model = load_urdf_model(spec);
  const std::vector<LinkShape> shapes = load_urdf_link_shapes(spec);
  const std::map<std::string, int> expected_body = {{"world", kBaseBody}, {"pedestal", kBaseBody}, {"link1", 0},
                                                    {"cover", 0}, {"link1b", 0}, {"link2", 1}, {"link3", 2}, {"tip", 2}};
  ASSERT_EQ(shapes.size(), 9u);  // link3 has two
  for (const LinkShape& s : shapes) EXPECT_EQ(s.body, expected_body.at(s.link)) << s.link;

  // The mesh: read relative to the URDF, scaled.
  const auto& mesh = std::get<std::shared_ptr<const TriangleMesh>>(shapes[5].shape);
  EXPECT_EQ(shapes[5].link, "link2");
  EXPECT_EQ(mesh->vertices.size(), 4u);
  EXPECT_EQ(mesh->vertices[2], Vec3(0.5, 0, 0));
  EXPECT_TRUE(mesh->closed);
  EXPECT_EQ(std::get<Cylinder>(shapes[2].shape).radius, 0.06);

  const auto parsed = urdf::parseURDFFile(urdf);
  ASSERT_TRUE(parsed);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-3, 3);
  RobotData data;
  for (int trial = 0; trial < 20; ++trial) {
    const JointVec q = joint_values({angle(rng), angle(rng), angle(rng)});
    forward_kinematics(model, data, q);
    const std::map<std::string, double> value = {{"j1", q[0]}, {"j2", q[1]}, {"j3", q[2]}, {"jl", 0.3}};
    std::map<std::string, int> seen;
    for (const LinkShape& s : shapes) {
      const Pose body = s.body == kBaseBody ? Pose{} : Pose{data.world_rotation[s.body], data.world_origin[s.body]};
      const Pose ours = body.then(s.pose);
      const auto& collisions = parsed->getLink(s.link)->collision_array;
      const urdf::Pose& o = collisions[seen[s.link]++]->origin;
      const Pose local{Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z).toRotationMatrix(),
                       Vec3(o.position.x, o.position.y, o.position.z)};
      const Pose theirs = link_world_pose(*parsed, s.link, value).then(local);
      EXPECT_LT((ours.translation - theirs.translation).norm(), 1e-12) << s.link;
      EXPECT_LT((ours.rotation - theirs.rotation).norm(), 1e-12) << s.link;
    }
  }
  // The model itself is the one load_urdf_model gives without shapes (same tip, same lumped body).
  EXPECT_EQ(model.fingerprint(), load_urdf_model(spec).fingerprint());
}

TEST(UrdfCollision, AnArmWithoutCollisionElementsHasNoShapes) {
  UrdfChainSpec spec;
  spec.file = write("bare.urdf", R"(<robot name="bare"><link name="a"/>
    <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint><link name="b"/>
    <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint><link name="c"/>
    <joint name="j3" type="revolute"><parent link="c"/><child link="d"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <link name="d"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link></robot>)");
  EXPECT_TRUE(load_urdf_link_shapes(spec).empty());
}

namespace {
// load_urdf_link_shapes of kUrdf with `from` replaced by `to` must fail naming `file` (empty: the
// URDF), `where` and `fragment`.
void expect_error(const std::string& from, const std::string& to, const std::string& file, const std::string& where,
                  const std::string& fragment) {
  std::string text = kUrdf;
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const std::string urdf = write("bad.urdf", text);
  write_part_mesh();
  try {
    load_urdf_link_shapes(spec_for(urdf));
    ADD_FAILURE() << "accepted " << to;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file, file.empty() ? urdf : file) << e.what();
    EXPECT_EQ(e.where, where) << e.what();
    EXPECT_NE(e.detail.find(fragment), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(UrdfCollision, PackageUriSaysHowToGiveThePath) {
  expect_error("meshes/part.stl", "package://shapes_description/meshes/part.stl", "", "link 'link2' collision mesh",
               "cannot be resolved");
  expect_error("meshes/part.stl", "package://shapes_description/meshes/part.stl", "", "link 'link2' collision mesh",
               "relative to the URDF file");
}

TEST(UrdfCollision, FileUriAndAbsolutePathsAreRead) {
  const std::string stl = write("meshes/abs.stl", robotour::testing::ascii_stl(robotour::testing::tetrahedron()));
  for (const std::string& name : {"file://" + stl, stl}) {
    std::string text = kUrdf;
    text.replace(text.find("meshes/part.stl"), 15, name);
    const auto shapes = load_urdf_link_shapes(spec_for(write("abs.urdf", text)));
    EXPECT_EQ(std::get<std::shared_ptr<const TriangleMesh>>(shapes[5].shape)->source, stl);
  }
}

TEST(UrdfCollision, BadGeometryNamesTheLinkAndTheFile) {
  expect_error("meshes/part.stl", "meshes/absent.stl", (kDir / "meshes/absent.stl").string(), "", "STL file not found");
  expect_error("meshes/part.stl", "meshes/part.dae", "", "link 'link2' collision mesh", "only STL meshes");
  expect_error("scale=\"0.5 0.5 0.5\"", "scale=\"0.5 -0.5 0.5\"", "", "link 'link2' collision mesh", "scale must be finite and > 0");
  expect_error("radius=\"0.06\"", "radius=\"-0.06\"", "", "link 'link1' collision cylinder", "radius must be a finite number > 0");
  expect_error("size=\"0.2 0.05 0.04\"", "size=\"0.2 0 0.04\"", "", "link 'link1b' collision box", "each size must be");
  expect_error("<sphere radius=\"0.04\"/>", "<sphere radius=\"-1\"/>", "", "link 'link3' collision 1 sphere", "radius must be");
}

TEST(UrdfCollision, NonUniformMeshScaleStretchesEachAxis) {
  std::string text = kUrdf;
  text.replace(text.find("scale=\"0.5 0.5 0.5\""), 19, "scale=\"1 2 3\"");
  write_part_mesh();
  const auto shapes = load_urdf_link_shapes(spec_for(write("stretched.urdf", text)));
  const auto& mesh = std::get<std::shared_ptr<const TriangleMesh>>(shapes[5].shape);
  EXPECT_EQ(mesh->vertices[1], Vec3(0, 2, 0));
  EXPECT_EQ(mesh->vertices[3], Vec3(0, 0, 3));
}
