// End-to-end tests of `robotour run`: the outputs exist and agree with each other, the sampled
// trajectory respects the robot's bounds (τ recomputed from q, q̇, q̈ with the model) and rests on
// its task points, results do not depend on the thread count, and the cache is reused exactly
// when it should be.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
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

class EngineE2E : public ::testing::Test {
 protected:
  void SetUp() override { write_job(140.0); }

  // Five of the paper's points, a short GA: a complete run takes well under a second.
  void write_job(double shoulder_torque) {
    std::ofstream(dir / "job.yaml") << "name: e2e\n"
                                       "robot:\n  model: elbow3\n  torque_limits: [140, "
                                    << shoulder_torque
                                    << ", 50]\n"
                                       "task:\n  points: [[1.0, -0.55, 0.20], [1.0, -0.05, 0.15], [1.0, 0.50, 0.25],\n"
                                       "           [1.0, 0.05, 0.65], [1.0, -0.30, 1.10]]\n"
                                       "obstacles:\n  - plane: {point: [1.0, 0, 0], normal: [1, 0, 0], clearance: 0}\n"
                                       "transfer: {grid: 30, starts: 2}\n"
                                       "sequence: {generations: 60, stall_generations: 30, islands: 2, population: 16}\n"
                                       "output: {trajectory_rate: 500}\n";
  }
  CliRun run(const std::string& out, const std::string& extra = "") {
    return run_robotour("run " + (dir / "job.yaml").string() + " --out " + (dir / out).string() + " --progress never " +
                        extra);
  }
  json summary(const std::string& out) {
    json j;
    std::ifstream(dir / out / "summary.json") >> j;
    return j;
  }
  test_support::TempDir scratch{"robotour-e2e"};
  const fs::path dir = scratch.path;
};

json without_timing(json j) {
  j.erase("timing");
  j.erase("threads");
  j["methods"]["min_time"].erase("solve_seconds");
  return j;
}

}  // namespace

TEST_F(EngineE2E, OutputsExistAgreeAndRespectBounds) {
  const CliRun r = run("out", "--cache none");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"summary.json", "trajectory.csv", "results.h5"}) EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  const json s = summary("out");
  EXPECT_EQ(s["schema"], "robotour.summary/1");
  EXPECT_EQ(s["points"], 5);
  EXPECT_EQ(s["pairs"]["total"], 20);
  const json& best = s["methods"]["min_time"];
  for (const char* m : {"min_distance", "min_angle"})
    EXPECT_LE(best["total_time"].get<double>(), s["methods"][m]["total_time"].get<double>() + 1e-12) << m;
  double sum = 0;
  for (double t : best["transfer_times"]) sum += t;
  EXPECT_NEAR(sum, best["total_time"].get<double>(), 1e-9);

  // results.h5 carries the same tour.
  h5::File file = h5::File::open_read((dir / "out" / "results.h5").string());
  EXPECT_EQ(file.string_attribute("schema"), "robotour.results/4");
  const auto order = file.open_group("tours").open_group("min_time").read_int("order");
  ASSERT_EQ(order.data.size(), best["order"].size());
  for (std::size_t i = 0; i < order.data.size(); ++i) EXPECT_EQ(order.data[i], best["order"][i].get<int>());
  EXPECT_NEAR(file.open_group("tours").open_group("min_time").double_attribute("total_time"),
              best["total_time"].get<double>(), 1e-12);
  const auto points = file.read_double("points");

  // The gap: 5 points, so the bound is the DP optimum of the min_time problem and the GA's tour
  // (exact too) has gap 0; results.h5 carries the same numbers as summary.json.
  const json& gap = s["gap"];
  EXPECT_EQ(gap["bound_method"], "exact");
  EXPECT_EQ(gap["tour_cost"].get<double>(), best["total_time"].get<double>());
  EXPECT_LE(gap["lower_bound"].get<double>(), best["total_time"].get<double>() * (1 + 1e-12));
  EXPECT_NEAR(gap["gap"].get<double>(), 0.0, 1e-12);
  const h5::Group g = file.open_group("gap");
  EXPECT_EQ(g.double_attribute("lower_bound"), gap["lower_bound"].get<double>());
  EXPECT_EQ(g.double_attribute("gap"), gap["gap"].get<double>());
  EXPECT_EQ(g.string_attribute("bound_method"), "exact");
  EXPECT_NE(r.output.find("; gap 0.000 % (lower bound"), std::string::npos) << r.output;

  // trajectory.csv: recompute τ with the model, check bounds, rest at each segment's ends.
  RobotModel model = make_elbow3();
  std::ifstream csv(dir / "out" / "trajectory.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t,segment,q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3,tau1,tau2,tau3,x,y,z");
  struct Row {
    double t;
    int seg;
    Vec3 q, qd, qdd, tau, tip;
  };
  std::vector<Row> rows;
  while (std::getline(csv, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 17u);
    rows.push_back({v[0], static_cast<int>(v[1]), Vec3(v[2], v[3], v[4]), Vec3(v[5], v[6], v[7]), Vec3(v[8], v[9], v[10]),
                    Vec3(v[11], v[12], v[13]), Vec3(v[14], v[15], v[16])});
  }
  ASSERT_GT(rows.size(), 100u);
  EXPECT_NEAR(rows.back().t, best["total_time"].get<double>(), 1e-6);
  for (const Row& row : rows) {
    const Vec3 tau = inverse_dynamics<double>(model, row.q, row.qd, row.qdd);
    EXPECT_LT((tau - row.tau).norm(), 1e-6);
    // Every sample within its bounds, between the verification nodes too (tau and qd as written:
    // 12 significant digits).
    for (int j = 0; j < 3; ++j) {
      EXPECT_LE(std::abs(row.tau[j]), model.torque_limits[j] * (1 + 1e-9)) << "t=" << row.t << " joint " << j;
      EXPECT_LE(std::abs(row.qd[j]), model.velocity_limits[j] * (1 + 1e-9)) << "t=" << row.t << " joint " << j;
    }
    EXPECT_LT((tip_position(model, row.q) - row.tip).norm(), 1e-9);
  }
  const int segments = static_cast<int>(best["transfer_times"].size());
  for (int seg = 0; seg < segments; ++seg) {
    const Row* first = nullptr;
    const Row* last = nullptr;
    for (const Row& row : rows)
      if (row.seg == seg) {
        if (!first) first = &row;
        last = &row;
      }
    ASSERT_TRUE(first && last) << seg;
    EXPECT_LT(first->qd.norm(), 1e-9);
    EXPECT_LT(last->qd.norm(), 1e-9);
    const int from = best["order"][seg].get<int>(), to = best["order"][(seg + 1) % segments].get<int>();
    EXPECT_LT((first->tip - Vec3(points.data[3 * from], points.data[3 * from + 1], points.data[3 * from + 2])).norm(), 1e-9);
    EXPECT_LT((last->tip - Vec3(points.data[3 * to], points.data[3 * to + 1], points.data[3 * to + 2])).norm(), 1e-9);
  }
}

TEST_F(EngineE2E, SameResultForOneAndTwoThreads) {
  ASSERT_EQ(run("t1", "--cache none --threads 1").exit_code, 0);
  ASSERT_EQ(run("t2", "--cache none --threads 2").exit_code, 0);
  EXPECT_EQ(without_timing(summary("t1")).dump(), without_timing(summary("t2")).dump());
}

TEST_F(EngineE2E, CacheIsReusedAndInvalidatedBySettings) {
  const std::string cache = "--cache " + (dir / "cache.h5").string();
  ASSERT_EQ(run("a", cache).exit_code, 0);
  EXPECT_EQ(summary("a")["pairs"]["solved"], 20);
  ASSERT_EQ(run("b", cache).exit_code, 0);
  EXPECT_EQ(summary("b")["pairs"]["solved"], 0);
  EXPECT_EQ(summary("b")["pairs"]["from_cache"], 20);
  EXPECT_EQ(summary("a")["methods"].dump(), summary("b")["methods"].dump());
  write_job(135.0);  // a changed torque bound must never reuse a stale entry
  ASSERT_EQ(run("c", cache).exit_code, 0);
  EXPECT_EQ(summary("c")["pairs"]["solved"], 20);
  EXPECT_EQ(summary("c")["pairs"]["from_cache"], 0);
}

TEST_F(EngineE2E, FailedRunLeavesEarlierOutputIntact) {
  ASSERT_EQ(run("out", "--cache none").exit_code, 0);
  const std::string before = summary("out").dump();
  std::ofstream(dir / "job.yaml") << "name: e2e\nrobot: {model: elbow3}\ntask: {points: [[1, 0, 0.2], [9, 9, 9]]}\n";
  const CliRun r = run("out", "--cache none");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(summary("out").dump(), before);
}

TEST_F(EngineE2E, ValidateEchoesEffectiveConfigurationWithoutSolving) {
  const CliRun r = run_robotour("validate " + (dir / "job.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* key : {"grid: 30", "check_factor: 10", "islands: 2", "migration_interval: 50", "trajectory_rate: 500",
                          "5 points, 5 configurations, 20 directed transfers", "P5 front_up",
                          "joint 2 shoulder  |tau| <= 140 N·m, |qd| <= 3 rad/s"})
    EXPECT_NE(r.output.find(key), std::string::npos) << key << "\n" << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(EngineE2E, TransferJobFormUsesTheJobsRobotObstaclesAndPoints) {
  ASSERT_EQ(run("out", "--cache none").exit_code, 0);
  const CliRun r = run_robotour("transfer " + (dir / "job.yaml").string() + " --from 1 --to P3:front_up --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json t = json::parse(r.output);
  EXPECT_EQ(t["grid"], 30);  // the job's transfer settings, not the defaults
  EXPECT_LE(t["max_torque_ratio"].get<double>(), 1 + 1e-9);
  // The same pair inside the run's matrix: configuration 0 → 2 (one configuration per point).
  h5::File file = h5::File::open_read((dir / "out" / "results.h5").string());
  const auto times = file.open_group("matrix").read_double("time");
  EXPECT_NEAR(t["time"].get<double>(), times.data[0 * 5 + 2], 1e-12);
  EXPECT_EQ(run_robotour("transfer " + (dir / "job.yaml").string() + " --from 9 --to 1").exit_code, 2);
  EXPECT_EQ(run_robotour("transfer " + (dir / "job.yaml").string() + " --from 1:back_up --to 2").exit_code, 2);
}

TEST_F(EngineE2E, MatrixThenSequenceEqualsRun) {
  const std::string cache = " --cache " + (dir / "cache.h5").string() + " --progress never";
  const CliRun m = run_robotour("matrix " + (dir / "job.yaml").string() + cache);
  ASSERT_EQ(m.exit_code, 0) << m.output;
  EXPECT_FALSE(fs::exists(dir / "seq"));
  const CliRun s = run_robotour("sequence " + (dir / "job.yaml").string() + cache + " --out " + (dir / "seq").string());
  ASSERT_EQ(s.exit_code, 0) << s.output;
  EXPECT_EQ(summary("seq")["pairs"]["from_cache"], 20);
  EXPECT_EQ(summary("seq")["pairs"]["solved"], 0);
  ASSERT_EQ(run("full", "--cache none").exit_code, 0);
  EXPECT_EQ(summary("seq")["methods"].dump(), summary("full")["methods"].dump());
}
