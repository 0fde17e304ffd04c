// The cell in the job file: solid obstacles (box, cylinder, sphere, STL mesh), the collision
// section, task.standoff_m and robot.tool.radius_m; what validate echoes; the job's cell with the
// robot's geometry and the tool cylinder; cell_fingerprint; and every bad input as an exit 2
// naming the file, key and line.
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <tuple>

#include "api/pipeline.hpp"
#include "io/cache_key.hpp"
#include "io/cell_from_job.hpp"
#include "io/input_error.hpp"
#include "io/job_file.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/presets.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/stl_files.hpp"

namespace fs = std::filesystem;
using namespace robotour;
using robotour::test_support::TempDir;

namespace {

const std::string kUr5 = std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/robots/ur5.urdf";
const std::string kHead = "name: cell\nrobot:\n  model: " + kUr5 +
                          "\n  joints: [shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3]\n"
                          "task:\n  points: [[0.4, 0.1, 0.2], [0.4, -0.1, 0.2]]\n  normal: [0, 0, 1]\n";

struct CellDir {
  TempDir dir{"robotour-test-job-cell"};
  CellDir() {
    fs::create_directories(dir.path / "parts");
    robotour::testing::write_bytes((dir.path / "parts/tet.stl").string(),
                                   robotour::testing::binary_stl(robotour::testing::tetrahedron()));
  }
  std::string write(const std::string& text, const std::string& name = "job.yaml") const {
    const std::string p = (dir.path / name).string();
    robotour::testing::write_bytes(p, text);
    return p;
  }
  std::string file(const std::string& rel) const { return (dir.path / rel).lexically_normal().string(); }
};

// Parsing `text` fails with an InputError naming `file` (empty: the job file), `where` (exactly)
// and containing `what`.
void expect_job_error(const std::string& text, const std::string& where, const std::string& what,
                      const std::string& file = "", const std::function<void(const CellDir&)>& prepare = {}) {
  CellDir d;
  if (prepare) prepare(d);
  const std::string job = d.write(text);
  try {
    parse_job_file(job);
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file, file.empty() ? job : d.file(file)) << e.what();
    EXPECT_EQ(e.where, where) << e.what();
    EXPECT_NE(e.detail.find(what), std::string::npos) << e.what();
  }
}

// The same for kHead + `tail`.
void expect_error(const std::string& tail, const std::string& where, const std::string& what, const std::string& file = "",
                  const std::function<void(const CellDir&)>& prepare = {}) {
  expect_job_error(kHead + tail, where, what, file, prepare);
}

}  // namespace

TEST(JobCell, ParsesEverySolidTheCollisionSectionStandoffAndToolRadius) {
  CellDir d;
  const std::string text = "name: cell\nrobot:\n  model: " + kUr5 +
                           "\n  joints: [shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3]\n"
                           "  tool: {length_m: 0.1, radius_m: 0.02}\n"
                           "task:\n  points: [[0.4, 0.1, 0.2], [0.4, -0.1, 0.2]]\n  normal: [0, 0, 1]\n  standoff_m: 0.01\n"
                           "obstacles:\n"
                           "  - plane: {point: [0, 0, 0], normal: [0, 0, -1]}\n"
                           "  - box: {size: [0.1, 0.2, 0.3], pose: {xyz: [1, 0, 0.5], rpy: [0.1, 0.2, 0.3]}}\n"
                           "  - cylinder: {radius: 0.05, length: 0.4, pose: {xyz: [0, 1, 0]}}\n"
                           "  - sphere: {radius: 0.1, pose: {xyz: [0.3, 0.3, 0.3]}}\n"
                           "  - mesh: {file: parts/tet.stl, pose: {xyz: [0.5, 0, 0], rpy: [0, 0, 1.5]}, scale: 0.001}\n"
                           "collision: {self: false, clearance_m: 0.005, allow: [[link4, link6]]}\n";
  const JobConfig job = parse_job_file(d.write(text));
  ASSERT_EQ(job.obstacles.size(), 1u);
  ASSERT_EQ(job.solids.size(), 4u);
  EXPECT_EQ(std::get<Box>(job.solids[0].obstacle.shape).size, Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(job.solids[0].obstacle.pose.translation, Vec3(1, 0, 0.5));
  EXPECT_EQ(job.solids[0].obstacle.pose.rotation, rotation_from_rpy(Vec3(0.1, 0.2, 0.3)));
  EXPECT_EQ(job.solids[0].obstacle.name, "obstacles[1] box");
  EXPECT_EQ(std::get<Cylinder>(job.solids[1].obstacle.shape).radius, 0.05);
  EXPECT_EQ(std::get<Sphere>(job.solids[2].obstacle.shape).radius, 0.1);
  const auto& mesh = std::get<std::shared_ptr<const TriangleMesh>>(job.solids[3].obstacle.shape);
  EXPECT_EQ(mesh->vertices[2], Vec3(0.001, 0, 0));
  EXPECT_EQ(job.solids[3].mesh_file, d.file("parts/tet.stl"));
  EXPECT_EQ(job.solids[3].obstacle.name, "obstacles[4] mesh tet.stl");
  EXPECT_TRUE(job.collision.enabled);
  EXPECT_FALSE(job.collision.self);
  EXPECT_EQ(job.collision.clearance, 0.005);
  ASSERT_EQ(job.collision.allow.size(), 1u);
  EXPECT_EQ(job.collision.allow[0], std::make_pair(std::string("link4"), std::string("link6")));
  EXPECT_EQ(job.task.standoff_m, 0.01);
  EXPECT_EQ(job.robot.tool_radius_m, 0.02);

  // validate's echo parses again to the same cell.
  const JobConfig again = parse_job_file(d.write(describe_job(job), "described.yaml"));
  ASSERT_EQ(again.solids.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(again.solids[k].obstacle.pose.rotation, job.solids[k].obstacle.pose.rotation);
    EXPECT_EQ(again.solids[k].obstacle.pose.translation, job.solids[k].obstacle.pose.translation);
  }
  EXPECT_EQ(std::get<std::shared_ptr<const TriangleMesh>>(again.solids[3].obstacle.shape)->vertices, mesh->vertices);
  EXPECT_EQ(again.collision.allow, job.collision.allow);
  EXPECT_EQ(again.collision.self, false);
  EXPECT_EQ(again.collision.clearance, 0.005);
  EXPECT_EQ(again.task.standoff_m, 0.01);
  EXPECT_EQ(again.robot.tool_radius_m, 0.02);
  EXPECT_EQ(describe_job(again), describe_job(job));
}

TEST(JobCell, DefaultsAndWhatTurnsCollisionOn) {
  CellDir d;
  const JobConfig plain = parse_job_file(d.write(kHead));
  EXPECT_FALSE(plain.collision.enabled);
  EXPECT_EQ(plain.task.standoff_m, 0.0);
  EXPECT_EQ(plain.robot.tool_radius_m, 0.0);
  const std::string described = describe_job(plain);
  EXPECT_NE(described.find("standoff_m: 0"), std::string::npos) << described;
  EXPECT_NE(described.find("# collision: off"), std::string::npos) << described;
  EXPECT_FALSE(parse_job_file(d.write(described, "d.yaml")).collision.enabled);

  // A solid obstacle alone turns collision on with the defaults.
  const JobConfig solid = parse_job_file(d.write(kHead + "obstacles:\n  - sphere: {radius: 0.1}\n"));
  EXPECT_TRUE(solid.collision.enabled);
  EXPECT_TRUE(solid.collision.self);
  EXPECT_EQ(solid.collision.clearance, 0.0);
  EXPECT_TRUE(solid.collision.allow.empty());
  EXPECT_EQ(solid.solids[0].obstacle.pose.translation, Vec3::Zero());
  const std::string echoed = describe_job(solid);
  EXPECT_NE(echoed.find("collision:\n  self: true\n  clearance_m: 0\n  allow: []"), std::string::npos) << echoed;

  EXPECT_EQ(solid.collision.detour_samples, CollisionSettings{}.detour_samples);
  EXPECT_NE(echoed.find("detour_samples: " + std::to_string(CollisionSettings{}.detour_samples)), std::string::npos)
      << echoed;

  // So does a collision section alone (self-collision).
  EXPECT_TRUE(parse_job_file(d.write(kHead + "collision: {}\n")).collision.enabled);

  // The detour samples are read, echoed, and read back from the echo.
  const JobConfig detours = parse_job_file(d.write(kHead + "collision: {detour_samples: 5}\n", "e.yaml"));
  EXPECT_EQ(detours.collision.detour_samples, 5);
  EXPECT_EQ(parse_job_file(d.write(describe_job(detours), "f.yaml")).collision.detour_samples, 5);
  EXPECT_EQ(parse_job_file(d.write(kHead + "collision: {detour_samples: 0}\n", "g.yaml")).collision.detour_samples, 0);
}

TEST(JobCell, OpenMeshIsAcceptedWithAWarning) {
  CellDir d;
  std::vector<robotour::testing::StlTriangle> open = robotour::testing::tetrahedron();
  open.pop_back();
  robotour::testing::write_bytes(d.file("parts/open.stl"), robotour::testing::ascii_stl(open));
  std::ostringstream log;
  const auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(log);
  spdlog::default_logger()->sinks().push_back(sink);
  const JobConfig job = parse_job_file(d.write(kHead + "obstacles:\n  - mesh: {file: parts/open.stl}\n"));
  spdlog::default_logger()->sinks().pop_back();
  EXPECT_FALSE(std::get<std::shared_ptr<const TriangleMesh>>(job.solids[0].obstacle.shape)->closed);
  EXPECT_NE(log.str().find("is open"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("wholly inside it would not be found"), std::string::npos) << log.str();
}

TEST(JobCell, BadSolidsNameTheKeyAndLine) {
  expect_error("obstacles:\n  - box: {size: [0.1, -0.2, 0.3]}\n", "obstacles[0].box.size[1] (line 9)", "expected an edge length > 0 m, found -0.2");
  expect_error("obstacles:\n  - box: {size: [0.1, 0, 0.3]}\n", "obstacles[0].box.size[1] (line 9)", "> 0 m");
  expect_error("obstacles:\n  - box: {pose: {xyz: [0, 0, 0]}}\n", "obstacles[0].box.size (line 9)", "missing required key");
  expect_error("obstacles:\n  - cylinder: {radius: -0.1, length: 1}\n", "obstacles[0].cylinder.radius (line 9)", "expected a number > 0, found -0.1");
  expect_error("obstacles:\n  - cylinder: {radius: 0.1, length: 0}\n", "obstacles[0].cylinder.length (line 9)", "expected a number > 0");
  expect_error("obstacles:\n  - cylinder: {radius: 0.1}\n", "obstacles[0].cylinder.length (line 9)", "missing required key");
  expect_error("obstacles:\n  - sphere: {radius: -1}\n", "obstacles[0].sphere.radius (line 9)", "expected a number > 0, found -1");
  expect_error("obstacles:\n  - sphere: {radius: 1, colour: red}\n", "obstacles[0].sphere.colour (line 9)", "unknown key 'colour'");
  expect_error("obstacles:\n  - sphere: {radius: 1, pose: {xyz: [0, 0, 0], quat: [1, 0, 0, 0]}}\n",
               "obstacles[0].sphere.pose.quat (line 9)", "unknown key 'quat'");
  expect_error("obstacles:\n  - sphere: {radius: 1, pose: {xyz: [0, 0]}}\n", "obstacles[0].sphere.pose.xyz (line 9)", "expected a list of 3 numbers");
  expect_error("obstacles:\n  - sphere: {radius: 1}\n    box: {size: [1, 1, 1]}\n", "obstacles[0] (line 9)", "expected exactly one of");
  expect_error("obstacles:\n  - torus: {radius: 1}\n", "obstacles[0].torus (line 9)", "unknown key 'torus'");
  expect_error("obstacles:\n  - mesh: {scale: 1}\n", "obstacles[0].mesh.file (line 9)", "missing required key");
  expect_error("obstacles:\n  - mesh: {file: parts/tet.stl, scale: -2}\n", "obstacles[0].mesh.scale (line 9)", "expected a number > 0, found -2");
  expect_error("obstacles:\n  - mesh: {file: parts/tet.stl, scale: 0}\n", "obstacles[0].mesh.scale (line 9)", "expected a number > 0");
}

TEST(JobCell, BadMeshFilesNameTheFile) {
  // Missing: the job file's key, with the path it looked for.
  expect_error("obstacles:\n  - mesh: {file: parts/absent.stl}\n", "obstacles[0].mesh.file (line 9)", "STL file not found: ");
  // Not STL, empty, non-finite: the STL file itself, with the reason.
  const auto with = [](const std::string& bytes) {
    return [bytes](const CellDir& d) { robotour::testing::write_bytes(d.file("parts/bad.stl"), bytes); };
  };
  const std::string tail = "obstacles:\n  - mesh: {file: parts/bad.stl}\n";
  expect_error(tail, "", "not an STL file", "parts/bad.stl", with("x,y,z\n1,2,3\n"));
  expect_error(tail, "", "empty mesh", "parts/bad.stl", with("solid empty\nendsolid empty\n"));
  expect_error(tail, "line 2 (facet 1)", "vertex 1 is not finite", "parts/bad.stl",
               with("solid x\nfacet normal 0 0 0\nouter loop\nvertex nan 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid\n"));
}

TEST(JobCell, BadCollisionStandoffAndToolRadius) {
  expect_error("collision: {self: maybe}\n", "collision.self (line 8)", "expected true or false");
  expect_error("collision: {clearance_m: -0.001}\n", "collision.clearance_m (line 8)", "expected a number >= 0");
  expect_error("collision: {clearance_m: 5}\n", "collision.clearance_m (line 8)", "unit mistake");
  expect_error("collision: {margin: 1}\n", "collision.margin (line 8)", "unknown key 'margin'");
  expect_error("collision: {detour_samples: -1}\n", "collision.detour_samples (line 8)", "expected an integer >= 0");
  expect_error("collision: {detour_samples: 100000}\n", "collision.detour_samples (line 8)", "<= 1000");
  expect_error("collision: {detour_samples: 2.5}\n", "collision.detour_samples (line 8)", "expected an integer");
  expect_error("collision: {allow: [[link1, link1]]}\n", "collision.allow[0] (line 8)", "two different links");
  expect_error("collision: {allow: [[link1]]}\n", "collision.allow[0] (line 8)", "expected a pair");
  expect_error("collision: {allow: [[link1, link2], [link2, link1]]}\n", "collision.allow[1] (line 8)", "listed twice");
  expect_error("  standoff_m: -0.01\n", "task.standoff_m (line 8)", "expected a number >= 0");
  expect_error("  standoff_m: 10\n", "task.standoff_m (line 8)", "unit mistake");
  const std::string head_without_task = kHead.substr(0, kHead.find("task:"));
  for (const auto& [tool, where, what] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"{length_m: 0.1, radius_m: -0.02}", "robot.tool.radius_m (line 5)", "expected a number > 0, found -0.02"},
           {"{length_m: 0.1, radius_m: 0}", "robot.tool.radius_m (line 5)", "expected a number > 0"},
           {"{length_m: 0, radius_m: 0.02}", "robot.tool.radius_m (line 5)", "give the tool a length_m or offset_m > 0"}})
    expect_job_error(head_without_task + "  tool: " + tool + "\n" + kHead.substr(kHead.find("task:")), where, what);
}

TEST(JobCell, TheCellHoldsTheArmTheToolAndTheSolids) {
  CellDir d;
  const std::string head_without_task = kHead.substr(0, kHead.find("task:"));
  const JobConfig job = parse_job_file(d.write(head_without_task + "  tool: {length_m: 0.1, radius_m: 0.02}\n" +
                                               kHead.substr(kHead.find("task:")) +
                                               "obstacles:\n  - box: {size: [1, 1, 1], pose: {xyz: [2, 0, 0]}}\n"));
  const JobPlan plan = load_job_plan(job.job_file, {});
  const Cell cell = plan.cell.description();
  EXPECT_TRUE(cell.checks_collision());
  ASSERT_EQ(cell.obstacles.size(), 1u);
  // The UR5's shapes (base, two on link1, two on link2, two on link3, one per wrist) and the tool.
  ASSERT_EQ(cell.links.size(), 11u);
  const LinkShape& tool = cell.links.back();
  EXPECT_EQ(tool.link, "tool");
  EXPECT_EQ(tool.body, 5);
  // Its axis runs from the flange to the tool tip, at any configuration.
  RobotData data;
  const JointVec q = joint_values({0.3, -1.1, 1.4, -0.2, 0.9, 2.0});
  const Vec3 tip = forward_kinematics(plan.model, data, q);
  const Pose world = Pose{data.world_rotation[5], data.world_origin[5]}.then(tool.pose);
  const Vec3 flange = data.world_origin[5] + data.world_rotation[5] * plan.model.guarded_points.front();
  EXPECT_LT((world.apply(Vec3(0, 0, 0.05)) - tip).norm(), 1e-12);
  EXPECT_LT((world.apply(Vec3(0, 0, -0.05)) - flange).norm(), 1e-12);
  EXPECT_EQ(std::get<Cylinder>(tool.shape).radius, 0.02);
  EXPECT_EQ(std::get<Cylinder>(tool.shape).length, 0.1);

  // Without collision the cell is the planes alone and nothing else is read.
  const JobPlan plain = load_job_plan(d.write(kHead, "plain.yaml"), {});
  EXPECT_FALSE(plain.cell.description().settings.enabled);
  EXPECT_TRUE(plain.cell.description().links.empty());
  EXPECT_FALSE(plain.cell.checks_collision());
}

TEST(JobCell, StandoffMovesTheTargetsOutAlongTheNormal) {
  CellDir d;
  const JobPlan flush = load_job_plan(d.write(kHead, "flush.yaml"), {});
  const JobPlan out = load_job_plan(d.write(kHead + "  standoff_m: 0.01\n", "out.yaml"), {});
  ASSERT_EQ(out.points.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(out.points[i], flush.points[i] + 0.01 * Vec3(0, 0, 1));
    EXPECT_EQ(out.normals[i], flush.normals[i]);
  }
}

TEST(JobCell, CollisionNeedsGeometryOnEveryBody) {
  CellDir d;
  const auto expect_plan_error = [&](const std::string& text, const std::string& where, const std::string& what) {
    const std::string job = d.write(text, "geometry.yaml");
    try {
      load_job_plan(job, {});
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file, job);
      EXPECT_EQ(e.where, where) << e.what();
      EXPECT_NE(e.detail.find(what), std::string::npos) << e.what();
    }
  };
  // A preset has no geometry at all: the robot is named.
  expect_plan_error("name: p\nrobot: {model: elbow3}\ntask: {points: [[1, 0, 0.5], [1, 0.2, 0.5]]}\ncollision: {}\n", "collision",
                    "robot 'elbow3' (elbow3) has no collision geometry");
  // A URDF body without <collision>: its joint is named.
  std::string urdf;
  {
    std::ifstream in(kUr5);
    urdf.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto link5 = urdf.find("<link name=\"link5\">");
  const auto end5 = urdf.find("</link>", link5);
  const auto first = urdf.find("    <!-- wrist 2 housing", link5);
  urdf.erase(first, urdf.find("</collision>", first) + std::string("</collision>\n").size() - first);
  ASSERT_LT(first, end5);
  robotour::testing::write_bytes(d.file("ur5_bare_wrist.urdf"), urdf);
  std::string text = kHead + "collision: {}\n";
  text.replace(text.find(kUr5), kUr5.size(), "ur5_bare_wrist.urdf");
  expect_plan_error(text, "collision", "no link moved by joint(s) 'wrist_2'");
  // collision.allow must name links that carry geometry.
  expect_plan_error(kHead + "collision: {allow: [[link1, tool0]]}\n", "collision.allow[0]", "link 'tool0' has no collision geometry");
}

TEST(JobCell, ValidateEchoesTheCellAndRefusesCollisionWithoutGeometry) {
  CellDir d;
  const std::string ok = d.write(kHead + "  ik: all\n  standoff_m: 0.01\nobstacles:\n  - mesh: {file: parts/tet.stl, pose: {xyz: [2, 0, 0]}}\n");
  const auto run = robotour::test_support::run_robotour("validate " + ok);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("mesh: {file: " + d.file("parts/tet.stl") + ", scale: 1, pose: {xyz: [2, 0, 0], rpy: [0, 0, 0]}}"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("standoff_m: 0.01"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("clearance_m: 0"), std::string::npos) << run.output;
  const std::string bad = d.write("name: p\nrobot: {model: elbow3}\ntask: {points: [[1, 0, 0.5], [1, 0.2, 0.5]]}\n"
                                  "obstacles:\n  - box: {size: [0.1, 0.1, 0.1], pose: {xyz: [2, 0, 0]}}\n",
                                  "bad.yaml");
  const auto refused = robotour::test_support::run_robotour("validate " + bad);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("has no collision geometry"), std::string::npos) << refused.output;
}

TEST(JobCell, CellFingerprintCoversTheGeometryAndLeavesOtherJobsAlone) {
  Cell cell;
  cell.planes = {PlaneObstacle{Vec3(1, 0, 0), Vec3(-1, 0, 0), 0.0}};
  const TransferSettings settings;
  const CacheContext planes_only = make_cache_context("r", "fp", cell.planes, settings);
  // A cell of planes alone (no collision model): the keys of before.
  EXPECT_EQ(make_cell_cache_context("r", "fp", CellModel{cell.planes, nullptr}, settings).canonical, planes_only.canonical);
  cell.settings.enabled = true;

  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  mesh->triangles = {{0, 1, 2}};
  cell.obstacles = {CellObstacle{"m", std::shared_ptr<const TriangleMesh>(mesh), Pose{}}};
  cell.links = {LinkShape{"link1", 0, Cylinder{0.05, 0.3}, Pose{}}};
  cell.settings.allow = {{"a", "b"}, {"c", "d"}};
  const std::string base = cell_fingerprint(cell);
  const CellModel model{cell.planes, std::make_shared<const CollisionModel>(make_elbow3(), cell, AllowedPairs{})};
  const CacheContext with_cell = make_cell_cache_context("r", "fp", model, settings);
  EXPECT_NE(with_cell.fingerprint, planes_only.fingerprint);
  EXPECT_EQ(with_cell.canonical.substr(0, planes_only.canonical.size()), planes_only.canonical);

  const auto changed = [&](const std::function<void(Cell&)>& change) {
    Cell c = cell;
    change(c);
    return cell_fingerprint(c) != base;
  };
  EXPECT_TRUE(changed([](Cell& c) {
    auto m = std::make_shared<TriangleMesh>(*std::get<std::shared_ptr<const TriangleMesh>>(c.obstacles[0].shape));
    m->vertices[1].x() = std::nextafter(1.0, 2.0);  // one ulp of one vertex
    c.obstacles[0].shape = std::shared_ptr<const TriangleMesh>(m);
  }));
  EXPECT_TRUE(changed([](Cell& c) { c.obstacles[0].pose.translation.z() = 1e-9; }));
  EXPECT_TRUE(changed([](Cell& c) { c.links[0].body = 1; }));
  EXPECT_TRUE(changed([](Cell& c) { c.links[0].link = "link2"; }));
  EXPECT_TRUE(changed([](Cell& c) { c.links[0].shape = Cylinder{0.05, 0.31}; }));
  EXPECT_TRUE(changed([](Cell& c) { c.links[0].pose.rotation = rotation_from_rpy(Vec3(0, 0, 0.1)); }));
  EXPECT_TRUE(changed([](Cell& c) { c.settings.clearance = 0.005; }));
  EXPECT_TRUE(changed([](Cell& c) { c.settings.self = false; }));
  EXPECT_TRUE(changed([](Cell& c) { c.settings.allow.pop_back(); }));
  EXPECT_TRUE(changed([](Cell& c) { c.settings.detour_samples = 0; }));
  // What does not change a transfer does not change the key: labels, the mesh's file name, pair order.
  EXPECT_FALSE(changed([](Cell& c) { c.obstacles[0].name = "renamed"; }));
  EXPECT_FALSE(changed([](Cell& c) { c.settings.allow = {{"d", "c"}, {"b", "a"}}; }));
  EXPECT_FALSE(changed([](Cell& c) { c.obstacles[0].pose.translation.x() = -0.0; }));
}
