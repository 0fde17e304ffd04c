// Tour refinement end to end (docs/tour_refinement.md): with transfer.refine_grid the refined tour
// is never slower than the matrix tour and no refined transfer is slower than its matrix entry,
// the refined trajectory passes the same verification as every trajectory (τ recomputed from the
// samples, bound ratios ≤ 1 + 1e-9), `robotour export` reproduces it sample for sample, results
// do not depend on the thread count, the cache keeps refined records under their own key, and
// `robotour transfer` on the job reports the refined transfer next to the matrix one.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/hdf5_util.hpp"
#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/presets.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/csv_rows.hpp"

using namespace robotour;
namespace fs = std::filesystem;
using nlohmann::json;
using test_support::CliRun;
using test_support::run_robotour;

namespace {

// The sharp grid of these tests (transfer.grid is 30).
constexpr int kRefineGrid = 200;

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

class TourRefinement : public ::testing::Test {
 protected:
  void SetUp() override { write_job(kRefineGrid); }

  // Seven of the paper's plane points, a short GA; `refine_grid` 0 turns refinement off;
  // `sequence_extra` adds sequence keys, `transfer_extra` transfer keys.
  void write_job(int refine_grid, const std::string& sequence_extra = "", const std::string& transfer_extra = "") {
    std::ofstream(dir / "job.yaml") << "name: refine\n"
                                       "robot: {model: elbow3}\n"
                                       "task:\n  points: [[1.0, -0.55, 0.20], [1.0, -0.05, 0.15], [1.0, 0.50, 0.25],\n"
                                       "           [1.0, 0.05, 0.65], [1.0, -0.30, 1.10], [1.0, 0.40, 0.90],\n"
                                       "           [1.0, -0.60, 0.70]]\n"
                                       "obstacles:\n  - plane: {point: [1.0, 0, 0], normal: [1, 0, 0], clearance: 0}\n"
                                       "transfer: {grid: 30, starts: 2, refine_grid: "
                                    << refine_grid << transfer_extra
                                    << "}\n"
                                       "sequence: {generations: 60, stall_generations: 30, islands: 2, population: 16"
                                    << sequence_extra
                                    << "}\n"
                                       "output: {trajectory_rate: 500, export: [csv]}\n";
  }
  // The report is rendered by its own test; here it would only cost seconds per run.
  CliRun run(const std::string& command, const std::string& out, const std::string& extra) {
    return test_support::run_command("env ROBOTOUR_SCRIPTS_DIR=" + (dir / "no-scripts").string() +
                                     " " ROBOTOUR_BINARY " " + command + " " + (dir / "job.yaml").string() + " --out " +
                                     (dir / out).string() + " --progress never " + extra);
  }
  json summary(const std::string& out) { return json::parse(slurp(dir / out / "summary.json")); }

  // What the trajectory of run `out` reached, as fractions of the bounds.
  struct TrajectoryPeaks {
    std::size_t rows = 0;
    double tau = 0, qd = 0;
  };
  // trajectory.csv of run `out`: τ recomputed from the samples, every bound within 1 + 1e-9, the
  // min_time tour's time at the end; the csv export written with the run (same rate) is the
  // trajectory itself, and so is a later `robotour export` of results.h5.
  TrajectoryPeaks expect_verified_trajectory_and_exports(const std::string& out, const json& s) {
    const RobotModel model = make_elbow3();
    const test_support::CsvRows csv = test_support::read_csv_rows(dir / out / "trajectory.csv");
    TrajectoryPeaks peaks;
    double last_t = 0;
    peaks.rows = csv.rows.size();
    for (const std::vector<double>& v : csv.rows) {
      EXPECT_EQ(v.size(), 17u);
      if (v.size() != 17u) return peaks;
      const Vec3 q(v[2], v[3], v[4]), qd(v[5], v[6], v[7]), qdd(v[8], v[9], v[10]), tau(v[11], v[12], v[13]);
      EXPECT_LT((inverse_dynamics<double>(model, q, qd, qdd) - tau).norm(), 1e-6);
      for (int j = 0; j < 3; ++j) {
        peaks.tau = std::max(peaks.tau, std::abs(tau[j]) / model.torque_limits[j]);
        peaks.qd = std::max(peaks.qd, std::abs(qd[j]) / model.velocity_limits[j]);
      }
      last_t = v[0];
    }
    EXPECT_LE(peaks.tau, 1 + 1e-9);
    EXPECT_LE(peaks.qd, 1 + 1e-9);
    EXPECT_NEAR(last_t, s["methods"]["min_time"]["total_time"].get<double>(), 1e-6);
    EXPECT_EQ(slurp(dir / out / "export" / "min_time_500hz.csv"), slurp(dir / out / "trajectory.csv"));
    const CliRun e = run_robotour("export " + (dir / out).string() + " --format csv --out " + (dir / "again.csv").string());
    EXPECT_EQ(e.exit_code, 0) << e.output;
    EXPECT_EQ(slurp(dir / "again.csv"), slurp(dir / out / "trajectory.csv"));
    return peaks;
  }
  test_support::TempDir scratch{"robotour-refine"};
  const fs::path dir = scratch.path;
};

json without_timing(json j) {
  j.erase("timing");
  j.erase("threads");
  j["refinement"].erase("seconds");
  return j;
}

}  // namespace

TEST_F(TourRefinement, NeverSlowerThanTheMatrixAndEveryTransferRefinedOnItsOwnGrid) {
  const CliRun r = run("run", "out", "--cache none");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json s = summary("out");
  const json& ref = s["refinement"];
  EXPECT_EQ(ref["grid"], kRefineGrid);
  EXPECT_TRUE(ref["resequenced"].get<bool>());
  EXPECT_GE(ref["rounds"].get<int>(), 1);
  EXPECT_LE(ref["refined_tour_time"].get<double>(), ref["matrix_tour_time"].get<double>());
  EXPECT_EQ(ref["refined_tour_time"], s["methods"]["min_time"]["total_time"]);
  EXPECT_GT(ref["faster"].get<int>(), 0) << "the sharp grid verified no transfer faster: the test proves nothing";
  for (const char* m : {"min_time", "min_distance", "min_angle"}) {
    const json& t = s["methods"][m];
    EXPECT_LE(t["total_time"].get<double>(), t["matrix_total_time"].get<double>()) << m;
    double sum = 0;
    for (double x : t["transfer_times"]) sum += x;
    EXPECT_NEAR(sum, t["total_time"].get<double>(), 1e-9) << m;
  }
  // The refined min_time tour is still no slower than either baseline timed the same way.
  for (const char* m : {"min_distance", "min_angle"})
    EXPECT_LE(s["methods"]["min_time"]["total_time"].get<double>(),
              s["methods"][m]["total_time"].get<double>() + 1e-12);

  // Each tour transfer against the same pair in /matrix: never above it, on the refine grid
  // exactly when it is below it.
  h5::File file = h5::File::open_read((dir / "out" / "results.h5").string());
  const auto matrix_time = file.open_group("matrix").read_double("time");
  const int k = 7;
  for (const char* m : {"min_time", "min_distance", "min_angle"}) {
    const h5::Group tour = file.open_group("tours").open_group(m);
    const auto configs = tour.read_int("configs").data;
    const h5::Group transfers = tour.open_group("transfers");
    const auto time = transfers.read_double("time").data;
    const auto grid = transfers.read_int("grid").data;
    ASSERT_EQ(time.size(), configs.size());
    ASSERT_EQ(grid.size(), configs.size());
    for (std::size_t i = 0; i < time.size(); ++i) {
      const double before = matrix_time.data[configs[i] * k + configs[(i + 1) % configs.size()]];
      EXPECT_LE(time[i], before) << m << " transfer " << i;
      EXPECT_EQ(grid[i], time[i] < before ? kRefineGrid : 30) << m << " transfer " << i;
    }
  }
  EXPECT_EQ(file.open_group("refinement").int_attribute("grid"), kRefineGrid);

  const TrajectoryPeaks peaks = expect_verified_trajectory_and_exports("out", s);
  EXPECT_GT(peaks.rows, 100u);
  EXPECT_GT(peaks.tau, 0.99);  // time-optimal: some joint rides its torque bound
}

TEST_F(TourRefinement, SameResultForOneAndTwoThreads) {
  // 16 of task25's points: beyond Held–Karp's 12 clusters, so the GA itself re-sequences.
  std::ifstream csv(fs::path(ROBOTOUR_SOURCE_DIR) / "jobs" / "points" / "task25.csv");
  std::string line, points;
  std::getline(csv, line);  // header
  for (int i = 0; i < 16 && std::getline(csv, line); ++i) points += (i ? ", [" : "[") + line + "]";
  std::ofstream(dir / "job.yaml") << "name: refine16\nrobot: {model: elbow3}\ntask:\n  points: [" << points
                                  << "]\nobstacles:\n  - plane: {point: [1.0, 0, 0], normal: [1, 0, 0], clearance: 0}\n"
                                     "transfer: {grid: 30, starts: 2, refine_grid: 200}\n"
                                     "sequence: {generations: 80, stall_generations: 30, islands: 3, population: 16}\n";
  ASSERT_EQ(run("run", "t1", "--cache none --threads 1").exit_code, 0);
  ASSERT_EQ(run("run", "t2", "--cache none --threads 2").exit_code, 0);
  EXPECT_NE(summary("t1")["stop_reason"], "exact");
  EXPECT_GE(summary("t1")["refinement"]["rounds"].get<int>(), 1);
  EXPECT_EQ(without_timing(summary("t1")).dump(), without_timing(summary("t2")).dump());
  EXPECT_EQ(slurp(dir / "t1" / "trajectory.csv"), slurp(dir / "t2" / "trajectory.csv"));
}

TEST_F(TourRefinement, CacheKeepsRefinedRecordsUnderTheirOwnKey) {
  const std::string cache = "--cache " + (dir / "cache.h5").string();
  ASSERT_EQ(run("run", "a", cache).exit_code, 0);
  const json a = summary("a");
  EXPECT_EQ(a["refinement"]["from_cache"], 0);
  ASSERT_EQ(run("run", "b", cache).exit_code, 0);
  const json b = summary("b");
  EXPECT_EQ(b["pairs"]["from_cache"], 42);
  EXPECT_EQ(b["refinement"]["from_cache"], b["refinement"]["transfers"]);
  EXPECT_EQ(a["methods"].dump(), b["methods"].dump());
  EXPECT_EQ(slurp(dir / "a" / "trajectory.csv"), slurp(dir / "b" / "trajectory.csv"));

  // Another refine grid is another key: nothing of it is cached yet, the matrix is.
  write_job(300);
  ASSERT_EQ(run("run", "c", cache).exit_code, 0);
  EXPECT_EQ(summary("c")["pairs"]["from_cache"], 42);
  EXPECT_EQ(summary("c")["refinement"]["from_cache"], 0);

  // Off: the matrix tours exactly, the refined records never read as matrix ones.
  write_job(0);
  ASSERT_EQ(run("run", "off", cache).exit_code, 0);
  const json off = summary("off");
  EXPECT_FALSE(off.contains("refinement"));
  for (const char* m : {"min_time", "min_distance", "min_angle"}) {
    EXPECT_FALSE(off["methods"][m].contains("matrix_total_time"));
    EXPECT_EQ(off["methods"][m]["total_time"], a["methods"][m]["matrix_total_time"]) << m;
  }
  EXPECT_FALSE(h5::File::open_read((dir / "off" / "results.h5").string())
                   .open_group("tours")
                   .open_group("min_time")
                   .open_group("transfers")
                   .has("grid"));

  // `sequence` reads the cache and never writes it: its refinement is recomputed, not stored.
  write_job(400);
  const auto cache_files = [&] {
    std::size_t n = 0;
    for (const auto& f : fs::directory_iterator(dir)) n += f.path().filename().string().rfind("cache.h5", 0) == 0;
    return n;
  };
  const std::size_t files = cache_files();
  const auto bytes = fs::file_size(dir / "cache.h5");
  ASSERT_EQ(run("sequence", "seq", cache).exit_code, 0);
  EXPECT_EQ(summary("seq")["refinement"]["from_cache"], 0);
  ASSERT_EQ(run("sequence", "seq2", cache).exit_code, 0);
  EXPECT_EQ(summary("seq2")["refinement"]["from_cache"], 0);
  EXPECT_EQ(cache_files(), files);
  EXPECT_EQ(fs::file_size(dir / "cache.h5"), bytes);
}

TEST_F(TourRefinement, TransferOfARefiningJobReportsBothTimes) {
  ASSERT_EQ(run("run", "out", "--cache none").exit_code, 0);
  const CliRun r = run_robotour("transfer " + (dir / "job.yaml").string() + " --from 1 --to 5 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json t = json::parse(r.output);
  ASSERT_TRUE(t.contains("refined")) << r.output;
  EXPECT_EQ(t["refined"]["matrix_time"], t["time"]);
  EXPECT_LE(t["refined"]["time"].get<double>(), t["time"].get<double>());
  // The same pair (configuration 0 → 4) in the run: its matrix entry, and its refined time
  // wherever a tour uses it.
  h5::File file = h5::File::open_read((dir / "out" / "results.h5").string());
  EXPECT_EQ(file.open_group("matrix").read_double("time").data[0 * 7 + 4], t["time"].get<double>());
  bool seen = false;
  for (const char* m : {"min_time", "min_distance", "min_angle"}) {
    const h5::Group tour = file.open_group("tours").open_group(m);
    const auto configs = tour.read_int("configs").data;
    const auto time = tour.open_group("transfers").read_double("time").data;
    for (std::size_t i = 0; i < time.size(); ++i)
      if (configs[i] == 0 && configs[(i + 1) % configs.size()] == 4) {
        EXPECT_EQ(time[i], t["refined"]["time"].get<double>()) << m;
        seen = true;
      }
  }
  if (!seen) GTEST_LOG_(INFO) << "no tour uses P1 -> P5; only the matrix time was compared";
  const CliRun text = run_robotour("transfer " + (dir / "job.yaml").string() + " --from 1 --to 5");
  EXPECT_NE(text.output.find("refined time"), std::string::npos) << text.output;
}

TEST_F(TourRefinement, JobKeyIsCheckedAndEchoed) {
  const CliRun v = run_robotour("validate " + (dir / "job.yaml").string());
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("refine_grid: 200"), std::string::npos) << v.output;
  write_job(30);  // not finer than transfer.grid
  const CliRun bad = run_robotour("validate " + (dir / "job.yaml").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("transfer.refine_grid"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("finer than transfer.grid (30)"), std::string::npos) << bad.output;
  write_job(-1);
  EXPECT_EQ(run_robotour("validate " + (dir / "job.yaml").string()).exit_code, 2);
}

// transfer.refine_knots: the richer path where it is faster. The tours stay no slower than the
// matrix's, the trajectory passes the verification, results.h5's tour transfers (cubic and richer
// records side by side) export to the trajectory itself, and a second run reads every refined
// record back from the cache with the same results.
TEST_F(TourRefinement, RicherPathToursAreVerifiedExportedAndCached) {
  write_job(kRefineGrid, "", ", refine_knots: 1");
  const std::string cache = "--cache " + (dir / "cache.h5").string();
  const CliRun r = run("run", "out", cache);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json s = summary("out");
  EXPECT_LE(s["refinement"]["refined_tour_time"].get<double>(), s["refinement"]["matrix_tour_time"].get<double>());
  h5::File file = h5::File::open_read((dir / "out" / "results.h5").string());
  const auto slopes = file.open_group("tours").open_group("min_time").open_group("transfers").read_double("slopes");
  EXPECT_EQ(slopes.shape.back(), 9u) << "no tour transfer kept the richer path: the test proves nothing";
  expect_verified_trajectory_and_exports("out", s);

  ASSERT_EQ(run("run", "again", cache).exit_code, 0);
  const json b = summary("again");
  EXPECT_EQ(b["refinement"]["from_cache"], b["refinement"]["transfers"]);
  EXPECT_EQ(s["methods"].dump(), b["methods"].dump());
  EXPECT_EQ(slurp(dir / "out" / "trajectory.csv"), slurp(dir / "again" / "trajectory.csv"));

  // The sharp grid alone under the same cache: the richer job refined its neighbours on the sharp
  // grid alone and stored them under the sharp grid's key, so they are found; the tours'
  // transfers took the richer path, whose records have their own key, and are redone.
  write_job(kRefineGrid);
  ASSERT_EQ(run("run", "cubic", cache).exit_code, 0);
  const json c = summary("cubic");
  EXPECT_GT(c["refinement"]["from_cache"].get<int>(), 0);
  EXPECT_LT(c["refinement"]["from_cache"].get<int>(), c["refinement"]["transfers"].get<int>());
  // Those records are the sharp grid's own: the same tours as without a cache, to the bit.
  ASSERT_EQ(run("run", "cubic_fresh", "--cache none").exit_code, 0);
  EXPECT_EQ(c["methods"].dump(), summary("cubic_fresh")["methods"].dump());
}

TEST_F(TourRefinement, RefineKnotsIsCheckedAndEchoed) {
  write_job(kRefineGrid, "", ", refine_knots: 1");
  const CliRun v = run_robotour("validate " + (dir / "job.yaml").string());
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("refine_knots: 1"), std::string::npos) << v.output;
  auto rejected = [&](const std::string& why) {
    const CliRun bad = run_robotour("validate " + (dir / "job.yaml").string());
    EXPECT_EQ(bad.exit_code, 2) << bad.output;
    EXPECT_NE(bad.output.find("transfer.refine_knots"), std::string::npos) << bad.output;
    EXPECT_NE(bad.output.find(why), std::string::npos) << bad.output;
  };
  write_job(kRefineGrid, "", ", refine_knots: 2");  // 200 is not a multiple of 3
  rejected("not a multiple of 3");
  write_job(0, "", ", refine_knots: 1");
  rejected("transfer.refine_grid");
  write_job(kRefineGrid, "", ", refine_knots: 4");
  rejected("refine_knots");
  write_job(210, "", ", refine_knots: 2");
  EXPECT_EQ(run_robotour("validate " + (dir / "job.yaml").string()).exit_code, 0);
}

TEST_F(TourRefinement, SparseMatrixToursAreRetimedNotResequenced) {
  write_job(kRefineGrid, ", matrix: sparse, candidates: 3");
  const CliRun r = run("run", "out", "--cache none");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json s = summary("out");
  EXPECT_EQ(s["matrix"]["layout"], "sparse");
  EXPECT_FALSE(s["refinement"]["resequenced"].get<bool>());
  EXPECT_EQ(s["refinement"]["rounds"], 0);
  EXPECT_GT(s["refinement"]["faster"].get<int>(), 0);
  for (const char* m : {"min_time", "min_distance", "min_angle"})
    EXPECT_LE(s["methods"][m]["total_time"].get<double>(), s["methods"][m]["matrix_total_time"].get<double>()) << m;
  EXPECT_EQ(s["refinement"]["refined_tour_time"], s["methods"]["min_time"]["total_time"]);
  EXPECT_EQ(slurp(dir / "out" / "export" / "min_time_500hz.csv"), slurp(dir / "out" / "trajectory.csv"));
}

TEST_F(TourRefinement, ReportGivesTheMatrixAndTheRefinedTourTime) {
  ASSERT_EQ(run("run", "out", "--cache none").exit_code, 0);
  const CliRun r = run_robotour("report " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json s = summary("out");
  const std::string md = slurp(dir / "out" / "report.md");
  ASSERT_NE(md.find("## Tour refinement"), std::string::npos) << md;
  // The min_time row: matrix time, then the refined one (4 decimals, as report.md prints them).
  const std::string row =
      fmt::format("| min_time | {:.4f} | {:.4f} |", s["refinement"]["matrix_tour_time"].get<double>(),
                  s["refinement"]["refined_tour_time"].get<double>());
  EXPECT_NE(md.find(row), std::string::npos) << row << "\n" << md;
}
