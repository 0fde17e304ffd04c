// End to end, a six-axis job (docs/six_axis.md): PUMA 560 with all six joints and a 0.1 m drill, points
// with surface normals on a tilted plane, the tool rotation sampled. From the outputs alone it
// checks what docs/six_axis.md promises of every sampled trajectory: the tool axis at each task point within
// 1e-6 rad of −n, torque and velocity ratios ≤ 1 + 1e-9 (the verified ones, and the samples), and
// neither the tool tip nor the flange crossing the work plane; the configurations are named
// branch@rotation and the clusters hold every branch × rotation. Plus the exit-2 messages.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "io/hdf5_util.hpp"
#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/presets.hpp"
#include "tests/support/cli_run.hpp"

using namespace robotour;
namespace fs = std::filesystem;
using nlohmann::json;
using test_support::CliRun;
using test_support::run_robotour;

namespace {

constexpr double kToolLength = 0.1;  // m, the job's robot.tool.length_m
// The work plane of jobs/puma560_6dof.yaml: tilted 20° forward about y, the material beyond it.
const Vec3 kPlanePoint(0.45, 0.0, -0.1);
const Vec3 kPlaneNormal(0.9396926207859084, 0.0, -0.3420201433256687);
constexpr int kDof = 6;

// The first rows of the committed job's points (normals: the plane's surface normal, −kPlaneNormal).
const char* kPointsCsv =
    "x,y,z,nx,ny,nz\n"
    "0.510760,0.218879,0.066938,-0.9396926207859084,0.0,0.3420201433256687\n"
    "0.409205,0.186614,-0.212084,-0.9396926207859084,0.0,0.3420201433256687\n"
    "0.526350,-0.253680,0.109770,-0.9396926207859084,0.0,0.3420201433256687\n"
    "0.364945,0.068275,-0.333687,-0.9396926207859084,0.0,0.3420201433256687\n";

class SixAxisJob : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(dir / "points.csv") << kPointsCsv;
    std::ofstream(dir / "job.yaml")
        << "name: six\nrobot:\n  model: puma560_6dof\n  tool: {length_m: 0.1}\n"
           "task:\n  points: points.csv\n  ik: front_up\n  tool_rotation: {angles_deg: [0, 120, 240]}\n"
           "obstacles:\n  - plane: {point: [0.45, 0.0, -0.1], normal: [0.9396926207859084, 0.0, -0.3420201433256687], "
           "clearance: 0.0}\n"
           "transfer: {grid: 24, starts: 2}\n"
           "sequence: {matrix: dense, generations: 80, stall_generations: 30, islands: 2, population: 16}\n"
           "output: {trajectory_rate: 200}\n";
  }
  test_support::TempDir scratch{"robotour-six-axis"};
  const fs::path dir = scratch.path;
};

// The tool model as the job describes it, built here independently of engine/pipeline/job_plan.cpp.
RobotModel tool_model() {
  RobotModel m = make_puma560_6dof();
  m.tip += Vec3(0, 0, kToolLength);
  return m;
}

struct Row {
  double t;
  int seg;
  JointVec q, qd, qdd, tau;
  Vec3 tip;
};

std::vector<Row> read_trajectory(const fs::path& csv_path) {
  std::ifstream csv(csv_path);
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("t,segment,q1,q2,q3,q4,q5,q6,qd1,", 0), 0u) << line;
  std::vector<Row> rows;
  while (std::getline(csv, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    if (v.size() != 2 + 4 * kDof + 3) {
      ADD_FAILURE() << "row with " << v.size() << " cells: " << line;
      return rows;
    }
    auto joints = [&](int first) {
      JointVec x(kDof);
      for (int j = 0; j < kDof; ++j) x[j] = v[first + j];
      return x;
    };
    rows.push_back({v[0], static_cast<int>(v[1]), joints(2), joints(2 + kDof), joints(2 + 2 * kDof), joints(2 + 3 * kDof),
                    Vec3(v[2 + 4 * kDof], v[3 + 4 * kDof], v[4 + 4 * kDof])});
  }
  return rows;
}

}  // namespace

TEST_F(SixAxisJob, ValidateListsEveryBranchTimesRotationPerPoint) {
  const CliRun r = run_robotour("validate " + (dir / "job.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* key : {"3 sampled rotation(s)", "P1, normal (-0.939693, +0.000000, +0.342020)", "tool: {length_m: 0.1}",
                          "front_up_noflip@0", "front_up_flip@120", "P4 front_up"})
    EXPECT_NE(r.output.find(key), std::string::npos) << key << "\n" << r.output;
  EXPECT_EQ(r.output.find("back_up"), std::string::npos) << "task.ik: front_up keeps the front_up branches only";
}

TEST_F(SixAxisJob, RunKeepsTheToolOnTheNormalWithinBoundsAndOutOfThePlane) {
  const CliRun r = run_robotour("run " + (dir / "job.yaml").string() + " --out " + (dir / "out").string() +
                                " --progress never --cache none --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  json s;
  std::ifstream(dir / "out" / "summary.json") >> s;
  const json& best = s["methods"]["min_time"];

  // The configurations: branch@rotation, every one on the front_up arm branch, every point a cluster.
  h5::File file = h5::File::open_read((dir / "out" / "results.h5").string());
  const std::vector<std::string> names = file.open_group("configurations").read_string("branch").data;
  const auto point_of = file.open_group("configurations").read_int("point");
  std::map<int, std::set<std::string>> per_point;
  for (std::size_t c = 0; c < names.size(); ++c) {
    EXPECT_EQ(names[c].rfind("front_up_", 0), 0u) << names[c];
    const std::size_t at = names[c].find('@');
    ASSERT_NE(at, std::string::npos) << names[c];
    EXPECT_TRUE(std::set<std::string>({"@0", "@120", "@240"}).count(names[c].substr(at))) << names[c];
    per_point[point_of.data[c]].insert(names[c]);
  }
  ASSERT_EQ(per_point.size(), 4u);
  for (const auto& [p, set] : per_point) EXPECT_GE(set.size(), 2u) << "point " << p + 1;

  // The verified bound ratios of the tour's transfers (dense [k, k] matrix datasets).
  const auto torque_ratio = file.open_group("matrix").read_double("max_torque_ratio");
  const auto velocity_ratio = file.open_group("matrix").read_double("max_velocity_ratio");
  const std::vector<int> tour = best["configs"].get<std::vector<int>>();
  for (std::size_t i = 0; i < tour.size(); ++i) {
    const std::size_t slot = static_cast<std::size_t>(tour[i]) * names.size() + tour[(i + 1) % tour.size()];
    EXPECT_LE(torque_ratio.data[slot], 1 + 1e-9) << "leg " << i;
    EXPECT_LE(velocity_ratio.data[slot], 1 + 1e-9) << "leg " << i;
  }

  const RobotModel model = tool_model();
  const RobotModel flange_model = make_puma560_6dof();  // its tip is the flange
  const std::vector<Row> rows = read_trajectory(dir / "out" / "trajectory.csv");
  ASSERT_GT(rows.size(), 20u);
  const auto points = file.read_double("points");
  double worst_axis = 0, worst_torque = 0, worst_velocity = 0, worst_plane = -1;
  std::size_t at_points = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& row = rows[k];
    EXPECT_LT((tip_position(model, row.q) - row.tip).norm(), 1e-9);
    const JointVec tau = inverse_dynamics<double>(model, row.q, row.qd, row.qdd);
    EXPECT_LT((tau - row.tau).norm(), 1e-6);
    worst_torque = std::max(worst_torque, tau.cwiseAbs().cwiseQuotient(model.torque_limits).maxCoeff());
    worst_velocity = std::max(worst_velocity, row.qd.cwiseAbs().cwiseQuotient(model.velocity_limits).maxCoeff());
    for (const Vec3& x : {tip_position(model, row.q), tip_position(flange_model, row.q)})
      worst_plane = std::max(worst_plane, kPlaneNormal.dot(x - kPlanePoint));
    // A segment's first and last sample: at rest on a task point, the tool along −n.
    const bool boundary = k == 0 || k + 1 == rows.size() || rows[k - 1].seg != row.seg || rows[k + 1].seg != row.seg;
    if (!boundary) continue;
    ++at_points;
    EXPECT_LT(row.qd.norm(), 1e-9);
    double nearest = 1e9;
    for (std::size_t p = 0; p * 3 < points.data.size(); ++p)
      nearest = std::min(nearest, (row.tip - Vec3(points.data[3 * p], points.data[3 * p + 1], points.data[3 * p + 2])).norm());
    EXPECT_LT(nearest, 1e-9) << "t = " << row.t;
    RobotData data;
    forward_kinematics(model, data, row.q);
    const Vec3 axis = flange_rotation(model, data).col(2);
    worst_axis = std::max(worst_axis, std::atan2(axis.cross(kPlaneNormal).norm(), axis.dot(kPlaneNormal)));
  }
  EXPECT_EQ(at_points, 2 * best["transfer_times"].size());
  EXPECT_LE(worst_axis, 1e-6) << "the tool axis at a task point is off −n (the approach direction, +plane normal)";
  EXPECT_LE(worst_torque, 1 + 1e-9);
  EXPECT_LE(worst_velocity, 1 + 1e-9);
  EXPECT_LE(worst_plane, 1e-9) << "the tool tip or the flange crosses the work plane";
  EXPECT_TRUE(fs::exists(dir / "out" / "report.md"));
}

TEST_F(SixAxisJob, PointsWithoutANormalOrOutOfReachAreExitTwoNamingThePoint) {
  // No normals and no plane the point lies on: task.normal is asked for.
  std::ofstream(dir / "plain.csv") << "x,y,z\n0.4,0.1,0.0\n0.45,-0.1,0.0\n";
  std::ofstream(dir / "no_normal.yaml") << "name: n\nrobot: {model: puma560_6dof}\ntask: {points: plain.csv}\n";
  CliRun r = run_robotour("validate " + (dir / "no_normal.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("task.normal"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("P1"), std::string::npos) << r.output;
  // task.normal given, the second point far out of reach.
  std::ofstream(dir / "far.csv") << "x,y,z\n0.4,0.1,0.0\n3.0,0.0,0.0\n";
  std::ofstream(dir / "far.yaml") << "name: f\nrobot: {model: puma560_6dof}\ntask: {points: far.csv, normal: [-1, 0, 0]}\n";
  r = run_robotour("validate " + (dir / "far.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("P2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("every sampled rotation"), std::string::npos) << r.output;
}
