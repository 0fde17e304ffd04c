// task.plane_tolerance (docs/formats.md): task points within the tolerance of an obstacle plane are
// projected onto it before IK; points beyond a plane by more are named by `validate` and `run`
// (exit 2). End to end on jobs/tilted20.yaml: 20 points on a plane tilted 15° with a 2 cm
// clearance, written to 6 decimals — before the tolerance every one of its 380 transfers was
// infeasible and the run exited 3. The projection itself is test_points_on_planes.cpp's.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "api/pipeline.hpp"
#include "io/input_error.hpp"
#include "io/job_file.hpp"
#include "io/points_csv.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/transfer/transfer_solver.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/tilted20_fixture.hpp"

namespace fs = std::filesystem;
using namespace robotour;

namespace {

const fs::path kJobs = fs::path(ROBOTOUR_SOURCE_DIR) / "jobs";

using test_support::CliRun;
using test_support::run_robotour;

struct TempDir : test_support::TempDir {
  TempDir() : test_support::TempDir("robotour-test-plane") {}
};

std::string tilted_job(const fs::path& dir, const fs::path& csv, const std::string& tolerance = "1.0e-5") {
  std::ifstream in(kJobs / "tilted20.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text = std::regex_replace(text, std::regex("points: points/tilted20.csv"), "points: " + csv.string());
  text = std::regex_replace(text, std::regex("plane_tolerance: 1.0e-5"), "plane_tolerance: " + tolerance);
  EXPECT_NE(text.find("plane_tolerance: " + tolerance), std::string::npos) << "jobs/tilted20.yaml changed";
  const fs::path job = dir / "job.yaml";
  std::ofstream(job) << text;
  return job.string();
}

}  // namespace

TEST(PlaneTolerance, Tilted20PointsAreOffThePlaneByRoundingOnly) {
  // The committed CSV is the rounded CAD-like export the tolerance is for: every point is off the
  // plane (some beyond it), by less than the 6-decimal rounding can explain.
  const std::vector<Vec3> pts = read_points_csv((kJobs / "points" / "tilted20.csv").string());
  ASSERT_EQ(pts.size(), 20u);
  const PlaneObstacle wp = test_support::tilted20_work_plane();
  int beyond = 0;
  for (const Vec3& p : pts) {
    const double d = wp.normal.dot(p - wp.point);
    EXPECT_LT(std::abs(d), 0.5e-6 * (wp.normal.cwiseAbs().sum()) + 1e-12);
    beyond += d > 1e-9;
  }
  EXPECT_GT(beyond, 0);
  // The job's plane is the fixture's plane.
  const JobConfig job = parse_job_file((kJobs / "tilted20.yaml").string());
  ASSERT_EQ(job.obstacles.size(), 1u);
  EXPECT_EQ(job.obstacles[0].point, wp.point);
  EXPECT_NEAR((job.obstacles[0].normal - wp.normal).norm(), 0.0, 1e-15);
  EXPECT_EQ(job.obstacles[0].clearance, wp.clearance);
  // The plan holds the projected points: exactly on the plane up to rounding of the projection.
  const JobPlan plan = load_job_plan((kJobs / "tilted20.yaml").string(), RunOverrides{});
  ASSERT_EQ(plan.points.size(), 20u);
  EXPECT_EQ(plan.moved_onto_planes.size(), 20u);
  for (const Vec3& p : plan.points) EXPECT_LT(std::abs(wp.normal.dot(p - wp.point)), 1e-15);
}

TEST(PlaneTolerance, ValidateListsTheProjectedPoints) {
  const CliRun v = run_robotour("validate " + (kJobs / "tilted20.yaml").string());
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("plane_tolerance: 1e-05"), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("20 point(s) lay within task.plane_tolerance = 1e-05 m"), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("#   P2 +4.583e-07 m from obstacles[0]"), std::string::npos) << v.output;
}

TEST(PlaneTolerance, PointsBeyondThePlaneAreNamedByValidateAndRun) {
  TempDir dir;
  std::vector<Vec3> pts = read_points_csv((kJobs / "points" / "tilted20.csv").string());
  const PlaneObstacle wp = test_support::tilted20_work_plane();
  auto beyond_by = [&](Vec3& p, double d) { p += (d - wp.normal.dot(p - wp.point)) * wp.normal; };
  beyond_by(pts[6], 1e-3);   // P7: 1 mm beyond
  beyond_by(pts[16], 2e-5);  // P17: 0.02 mm beyond, still more than the tolerance
  std::ofstream csv(dir.path / "pts.csv");
  csv.precision(17);
  csv << "x,y,z\n";
  for (const Vec3& p : pts) csv << p.x() << "," << p.y() << "," << p.z() << "\n";
  csv.close();
  const std::string job = tilted_job(dir.path, dir.path / "pts.csv");
  for (const std::string& command :
       {"validate " + job, "run " + job + " --cache none --progress never --out " + (dir.path / "out").string()}) {
    const CliRun r = run_robotour(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("2 task points lie beyond an obstacle plane by more than task.plane_tolerance = 1e-05 m"),
              std::string::npos)
        << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(P7 \([^)]*\) is 1\.000e-03 m beyond obstacles\[0\])")))
        << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(P17 \([^)]*\) is 2\.000e-05 m beyond obstacles\[0\])")))
        << r.output;
    EXPECT_EQ(r.output.find("P1 ("), std::string::npos) << "only the points beyond are named\n" << r.output;
  }
  // A tolerance of 0.05 mm takes P17 onto the plane; P7 alone is still named.
  const std::string lenient = tilted_job(dir.path, dir.path / "pts.csv", "5.0e-5");
  const CliRun v = run_robotour("validate " + lenient);
  EXPECT_EQ(v.exit_code, 2) << v.output;
  EXPECT_NE(v.output.find("1 task point lies beyond an obstacle plane by more than task.plane_tolerance = 5e-05 m"),
            std::string::npos)
      << v.output;
  EXPECT_EQ(v.output.find("P17 ("), std::string::npos) << v.output;
}

TEST(PlaneTolerance, Tilted20RunsEndToEndWithFiniteTourTimes) {
  // The committed job with a smaller budget (grid 20, a short GA) so the test stays a few
  // seconds; the tolerance, the plane, the clearance and the starts are the job's own.
  TempDir dir;
  const std::string job = tilted_job(dir.path, kJobs / "points" / "tilted20.csv");
  std::ifstream in(job);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  in.close();
  text = std::regex_replace(text, std::regex("transfer:\n  grid: 50\n  optimize_path: true\n  starts: 4\n"),
                            "transfer:\n  grid: 20\n  optimize_path: true\n  starts: 4\n");
  text = std::regex_replace(text, std::regex("sequence:\n  seed: 1\n"),
                            "sequence:\n  seed: 1\n  generations: 60\n  stall_generations: 30\n  islands: 2\n"
                            "  population: 16\n");
  ASSERT_NE(text.find("grid: 20"), std::string::npos);
  ASSERT_NE(text.find("population: 16"), std::string::npos);
  std::ofstream(job) << text;
  const CliRun r = run_robotour("run " + job + " --cache none --progress never --out " + (dir.path / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("380 total, 380 solved, 0 from cache, 0 infeasible"), std::string::npos) << r.output;
  nlohmann::json s;
  std::ifstream(dir.path / "out" / "summary.json") >> s;
  for (const char* method : {"min_time", "min_distance", "min_angle"}) {
    const double t = s["methods"][method]["total_time"].get<double>();
    EXPECT_TRUE(std::isfinite(t) && t > 0) << method << " " << t;
  }
  EXPECT_LE(s["methods"]["min_time"]["total_time"].get<double>(),
            s["methods"]["min_distance"]["total_time"].get<double>() + 1e-12);
}

TEST(PlaneTolerance, FixtureGivesThePlannedConfigurationsOnThePlane) {
  const test_support::Tilted20Task task = test_support::tilted20_task();
  ASSERT_EQ(task.configurations.size(), 20u);
  ASSERT_EQ(task.obstacles.size(), 1u);
  const PlaneObstacle& wp = task.obstacles[0];
  EXPECT_EQ(wp.clearance, 0.02);
  for (const Vec3& q : task.configurations)
    EXPECT_LT(std::abs(wp.normal.dot(tip_position(task.model, q) - wp.point)), 1e-12);
  // Every transfer from a projected point is feasible; before the tolerance none was.
  TransferSettings quick = task.settings;
  quick.grid = 20;
  TransferSolver solver(task.model, task.obstacles, quick);
  for (std::size_t b : {1u, 7u, 19u}) {
    const TransferResult r = solver.solve(task.configurations[0], task.configurations[b]);
    EXPECT_TRUE(std::isfinite(r.time)) << "P1 -> P" << b + 1 << ": " << r.message;
  }
}
