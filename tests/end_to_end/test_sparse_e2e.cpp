// End-to-end tests of sequence.matrix: sparse through the CLI: the tours use only exact, verified
// transfers that the cache holds (results.h5's sparse layout read back and every leg looked up),
// the min_time tour matches the dense one within 0.3 %, the run does not depend on the thread
// count, the bad-input exits come before any work, and report.py renders a long sparse tour with
// its per-transfer tables in CSV files (checked by scripts/check_report.py). The bound-rounds tests
// plan in process (the CLI's stages without its outputs): they compare only tours and bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <utility>

#include "api/pipeline.hpp"
#include "api/run_scope.hpp"
#include "engine/pipeline/tour_planner.hpp"
#include "io/cache_key.hpp"
#include "io/hdf5_util.hpp"
#include "io/transfer_cache.hpp"
#include "tests/support/cli_run.hpp"

using namespace robotour;
namespace fs = std::filesystem;
using nlohmann::json;
using test_support::CliRun;
using test_support::run_command;
using test_support::run_robotour;

namespace {

// Points on a jittered grid of the work plane x = 1 m, all reachable on front_up.
std::string grid_points(int n) {
  std::string s = "x,y,z\n";
  const int cols = static_cast<int>(std::ceil(std::sqrt(n * 1.2)));
  for (int i = 0; i < n; ++i) {
    const int r = i / cols, c = i % cols;
    const double jitter = 0.003 * std::sin(7.0 * i);
    s += std::to_string(1.0) + "," + std::to_string(-0.55 + 1.1 * c / std::max(cols - 1, 1) + jitter) + "," +
         std::to_string(0.15 + 0.9 * r / std::max((n + cols - 1) / cols - 1, 1) - jitter) + "\n";
  }
  return s;
}

class SparseE2E : public ::testing::Test {
 protected:
  // `transfer` as YAML flow map; a short GA stopped by generations/stall: deterministic.
  // `obstacle` false: no work plane, so that straight joint lines (optimize_path: false) are feasible.
  fs::path write_job(const std::string& name, int points, const std::string& matrix, int k,
                     const std::string& transfer = "{grid: 30, starts: 2}", bool obstacle = true,
                     const std::string& ik = "front_up", const std::string& tour = "closed",
                     const std::string& robot = "{model: elbow3}") {
    std::ofstream(dir / (name + ".csv")) << grid_points(points);
    const fs::path job = dir / (name + ".yaml");
    std::ofstream(job) << "name: " << name << "\nrobot: " << robot << "\n"
                       << "task: {points: " << name << ".csv, ik: " << ik << ", tour: " << tour << "}\n"
                       << (obstacle ? "obstacles:\n  - plane: {point: [1.0, 0, 0], normal: [1, 0, 0], clearance: 0}\n" : "")
                       << "transfer: " << transfer << "\n"
                       << "sequence: {matrix: " << matrix << ", candidates: " << k
                       << ", generations: 200, stall_generations: 40, islands: 2, population: 16, time_limit: 600}\n"
                       << "output: {trajectory_rate: 50}\n";
    return job;
  }
  json summary(const std::string& out) {
    json j;
    std::ifstream(dir / out / "summary.json") >> j;
    return j;
  }
  // The tours and the gap of `job` as `robotour run --threads 2` plans them (the same TourPlanner
  // stages), planned in this process without the trajectory, the outputs and the report: most of
  // a small run's time is report.py, and the bound-rounds tests compare only tours and bounds.
  static SequencingOutcome plan_in_process(const fs::path& job) {
    RunOverrides overrides;
    overrides.threads = 2;
    overrides.cache = "none";
    overrides.progress = ProgressMode::never;
    const JobPlan plan = load_job_plan(job.string(), overrides);
    const api::RunScope scope(plan.threads, false);
    TourPlanner planner(plan, Caller::call);
    EXPECT_EQ(planner.solve_matrix(nullptr, ProgressMode::never, true), MatrixStop::complete);
    planner.sequence(job.string());
    return planner.take_record().tours;
  }
  // results.h5 of run `out`: the sparse layout, read back; every leg of every tour is held,
  // solved, feasible, has the summary's time and is in the cache under its content address.
  void expect_legs_verified(const std::string& out, const fs::path& job, const std::string& cache, int configs, bool closed) {
    const json js = summary(out);
    const h5::File f = h5::File::open_read((dir / out / "results.h5").string());
    EXPECT_EQ(f.string_attribute("schema"), "robotour.results/4");
    const h5::Group m = f.open_group("matrix");
    EXPECT_EQ(m.string_attribute("layout"), "sparse");
    const auto from = m.read_int("from").data, to = m.read_int("to").data;
    const auto time = m.read_double("time").data;
    const auto status = m.read_string("status").data;
    const auto row_start = m.read_uint64("row_start").data;
    const auto q = f.open_group("configurations").read_double("q").data;
    ASSERT_EQ(from.size(), js["matrix"]["pairs_held"].get<std::size_t>());
    ASSERT_EQ(row_start.size(), static_cast<std::size_t>(configs) + 1);
    EXPECT_EQ(row_start.back(), from.size());
    for (std::size_t i = 0; i + 1 < from.size(); ++i) EXPECT_LT(std::make_pair(from[i], to[i]), std::make_pair(from[i + 1], to[i + 1]));
    const JobPlan plan = load_job_plan(job.string(), {});
    const CacheContext context = make_cell_cache_context(plan.model.name, plan.model.fingerprint(), plan.cell, plan.transfer);
    const TransferCache c = TransferCache::open_read_only(cache);
    const auto qv = [&](int i) { return Vec3(q[3 * i], q[3 * i + 1], q[3 * i + 2]); };
    for (const char* method : {"min_time", "min_distance", "min_angle"}) {
      const json& t = js["methods"][method];
      const std::vector<int> cfg = t["configs"];
      const std::size_t legs = closed ? cfg.size() : cfg.size() - 1;
      ASSERT_EQ(t["transfer_times"].size(), legs) << method;
      for (std::size_t i = 0; i < legs; ++i) {
        const int a = cfg[i], b = cfg[(i + 1) % cfg.size()];
        std::size_t slot = from.size();
        for (std::size_t j = row_start[a]; j < row_start[a + 1]; ++j)
          if (to[j] == b) slot = j;
        ASSERT_LT(slot, from.size()) << method << ": leg " << a << "→" << b << " not in the sparse matrix";
        EXPECT_NE(status[slot], "missing");
        EXPECT_NE(status[slot], "infeasible");
        EXPECT_EQ(time[slot], t["transfer_times"][i].get<double>());
        const auto hit = c.find(transfer_cache_key(context, qv(a), qv(b)));
        ASSERT_TRUE(hit.has_value()) << method << ": leg " << a << "→" << b << " not cached";
        EXPECT_EQ(hit->time, time[slot]);
      }
    }
  }
  // Adds `key` (a flow-map entry such as "bound_rounds: 0") to the job's sequence: map.
  static void with_sequence_key(const fs::path& job, const std::string& key) {
    std::ifstream in(job);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    const std::string end = "time_limit: 600}";
    text.replace(text.find(end), end.size(), "time_limit: 600, " + key + "}");
    std::ofstream(job) << text;
  }
  static void expect_same_tours(const SequencingOutcome& a, const SequencingOutcome& b) {
    for (const auto& [x, y] : {std::pair{&a.min_time, &b.min_time}, std::pair{&a.min_distance, &b.min_distance},
                               std::pair{&a.min_angle, &b.min_angle}}) {
      EXPECT_EQ(x->order, y->order) << x->method;
      EXPECT_EQ(x->configs, y->configs) << x->method;
      EXPECT_EQ(x->total_time, y->total_time) << x->method;
    }
  }
  // Two runs of the same job, sparse and dense, bound the same min_time problem: each run's lower
  // bound is ≤ the optimum ≤ either run's tour (the sparse bound holds unsolved pairs at the
  // velocity-limit bound, the dense one every pair exactly), and each gap is the one of its tour.
  static void expect_bounds_below_both_tours(const json& sparse, const json& dense) {
    const double ts = sparse["methods"]["min_time"]["total_time"], td = dense["methods"]["min_time"]["total_time"];
    for (const json* j : {&sparse, &dense}) {
      const json& g = (*j)["gap"];
      ASSERT_TRUE(g["lower_bound"].is_number()) << g.dump();
      const double bound = g["lower_bound"];
      EXPECT_GT(bound, 0.0);
      EXPECT_LE(bound, std::min(ts, td)) << g.dump();
      const double cost = (*j)["methods"]["min_time"]["total_time"];
      EXPECT_NEAR(g["gap"].get<double>(), (cost - bound) / bound, 1e-12);
    }
    // The bound on the held pairs only holds for the sparse run's own tour (it uses only those).
    const double held = sparse["gap"]["candidate_bound"];
    EXPECT_LE(held, ts);
    EXPECT_GE(held, sparse["gap"]["lower_bound"].get<double>() * (1 - 1e-9));
    EXPECT_EQ(dense["gap"]["candidate_bound"], dense["gap"]["lower_bound"]);
    std::printf("held pairs only: %.6f\n", held);
    std::printf("bounds: sparse %.6f (%s), dense %.6f (%s); tours sparse %.6f, dense %.6f\n",
                sparse["gap"]["lower_bound"].get<double>(), sparse["gap"]["bound_method"].get<std::string>().c_str(),
                dense["gap"]["lower_bound"].get<double>(), dense["gap"]["bound_method"].get<std::string>().c_str(), ts, td);
  }

  test_support::TempDir scratch{"robotour-sparse"};
  const fs::path dir = scratch.path;
};

}  // namespace

TEST_F(SparseE2E, TourUsesOnlyCachedVerifiedTransfersAndMatchesDense) {
  const fs::path sparse_job = write_job("sparse", 14, "sparse", 4);
  const fs::path dense_job = write_job("dense", 14, "dense", 4);
  const std::string cache = (dir / "cache.h5").string();
  const CliRun s = run_robotour("run " + sparse_job.string() + " --out " + (dir / "s").string() + " --cache " + cache +
                            " --progress never --threads 2");
  ASSERT_EQ(s.exit_code, 0) << s.output;
  const CliRun d = run_robotour("run " + dense_job.string() + " --out " + (dir / "d").string() + " --cache " + cache +
                            " --progress never --threads 2");
  ASSERT_EQ(d.exit_code, 0) << d.output;
  const json js = summary("s"), jd = summary("d");
  EXPECT_EQ(js["matrix"]["layout"], "sparse");
  EXPECT_EQ(jd["matrix"]["layout"], "dense");
  EXPECT_LT(js["matrix"]["pairs_held"].get<int>(), jd["pairs"]["total"].get<int>());
  const double ts = js["methods"]["min_time"]["total_time"], td = jd["methods"]["min_time"]["total_time"];
  EXPECT_LE(ts, td * 1.003) << "sparse " << ts << " s, dense " << td << " s";
  expect_bounds_below_both_tours(js, jd);
  // The default bound rounds reach summary.json through the CLI (BoundRoundsPriceTheBoundAndNeverTheTours
  // compares them with none, in process).
  EXPECT_EQ(js["gap"]["bound_method"], "1-tree, pairs priced");

  expect_legs_verified("s", sparse_job, cache, 14, true);
  // The rendered report of the sparse run is faithful to summary.json.
  const CliRun check = run_command("/usr/bin/python3 " + std::string(ROBOTOUR_SOURCE_DIR) + "/scripts/check_report.py " +
                             (dir / "s").string());
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

// sequence.bound_rounds: the default rounds solve exactly the pairs the bound's 1-tree could take
// (a higher bound); 0 keeps the estimates. Neither changes a tour, and a bad value is refused.
TEST_F(SparseE2E, BoundRoundsPriceTheBoundAndNeverTheTours) {
  const fs::path priced_job = write_job("priced", 14, "sparse", 4);
  const fs::path plain_job = write_job("estimates", 14, "sparse", 4);
  with_sequence_key(plain_job, "bound_rounds: 0");
  const SequencingOutcome priced = plan_in_process(priced_job), plain = plan_in_process(plain_job);
  EXPECT_EQ(plain.gap.bound_method, "1-tree");
  EXPECT_EQ(priced.gap.bound_method, "1-tree, pairs priced");
  EXPECT_GT(priced.gap.lower_bound, plain.gap.lower_bound);
  expect_same_tours(priced, plain);
  const fs::path bad_job = write_job("bad_rounds", 14, "sparse", 4);
  with_sequence_key(bad_job, "bound_rounds: -1");
  const CliRun bad = run_robotour("validate " + bad_job.string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("sequence.bound_rounds"), std::string::npos) << bad.output;
}

// Several IK configurations per point (ik: all), closed and open: sequenced on the sparse graph
// (no n² node matrix), every leg an exact, verified, cached transfer, min_time within 0.3 % of
// the dense run's.
TEST_F(SparseE2E, IkAllAndOpenToursUseOnlyVerifiedTransfersAndMatchDense) {
  const std::string cache = (dir / "cache.h5").string();
  for (const char* tour : {"closed", "open"}) {
    SCOPED_TRACE(tour);
    const std::string t = tour;
    const fs::path sparse_job = write_job("sparse_all_" + t, 10, "sparse", 4, "{grid: 30, starts: 2}", true, "all", t);
    const fs::path dense_job = write_job("dense_all_" + t, 10, "dense", 4, "{grid: 30, starts: 2}", true, "all", t);
    const CliRun s = run_robotour("run " + sparse_job.string() + " --out " + (dir / ("s" + t)).string() + " --cache " +
                                  cache + " --progress never --threads 2");
    ASSERT_EQ(s.exit_code, 0) << s.output;
    EXPECT_NE(s.output.find("sequenced on the sparse graph"), std::string::npos) << s.output;
    EXPECT_NE(s.output.find("sequencing (sparse, "), std::string::npos) << s.output;
    const CliRun d = run_robotour("run " + dense_job.string() + " --out " + (dir / ("d" + t)).string() + " --cache " +
                                  cache + " --progress never --threads 2");
    ASSERT_EQ(d.exit_code, 0) << d.output;
    const json js = summary("s" + t), jd = summary("d" + t);
    const int configs = js["configs"].get<int>();
    ASSERT_GT(configs, 10) << "ik: all should give several configurations per point";
    EXPECT_LT(js["matrix"]["pairs_held"].get<int>(), jd["pairs"]["total"].get<int>());
    const double ts = js["methods"]["min_time"]["total_time"], td = jd["methods"]["min_time"]["total_time"];
    EXPECT_LE(ts, td * 1.003) << "sparse " << ts << " s, dense " << td << " s";
    expect_bounds_below_both_tours(js, jd);
    expect_legs_verified("s" + t, sparse_job, cache, configs, t == "closed");
  }
}

// Friction makes the times asymmetric: both directions of every candidate are solved, the GA
// takes the doubled embedding of the sparse form (no n² node matrix), every leg is an exact,
// verified, cached transfer, and min_time is within 0.3 % of the dense run's, for plain closed
// tours and for ik: all with an open tour.
TEST_F(SparseE2E, FrictionSequencesOnTheSparseGraphAndMatchesDense) {
  const std::string cache = (dir / "cache.h5").string();
  const std::string robot = "{model: elbow3, friction: {viscous: [1.5, 1.0, 0.5], coulomb: [2.0, 1.5, 1.0]}}";
  for (const auto& [ik, tour] : {std::pair{"front_up", "closed"}, std::pair{"all", "open"}}) {
    const std::string t = std::string(ik) + "_" + tour;
    SCOPED_TRACE(t);
    const int points = std::string(ik) == "all" ? 8 : 12;
    const fs::path sparse_job = write_job("sf_" + t, points, "sparse", 4, "{grid: 30, starts: 2}", true, ik, tour, robot);
    const fs::path dense_job = write_job("df_" + t, points, "dense", 4, "{grid: 30, starts: 2}", true, ik, tour, robot);
    const CliRun s = run_robotour("run " + sparse_job.string() + " --out " + (dir / ("s" + t)).string() + " --cache " +
                                  cache + " --progress never --threads 2");
    ASSERT_EQ(s.exit_code, 0) << s.output;
    EXPECT_NE(s.output.find("sequenced on the sparse graph"), std::string::npos) << s.output;
    const CliRun d = run_robotour("run " + dense_job.string() + " --out " + (dir / ("d" + t)).string() + " --cache " +
                                  cache + " --progress never --threads 2");
    ASSERT_EQ(d.exit_code, 0) << d.output;
    const json js = summary("s" + t), jd = summary("d" + t);
    const double ts = js["methods"]["min_time"]["total_time"], td = jd["methods"]["min_time"]["total_time"];
    EXPECT_LE(ts, td * 1.003) << "sparse " << ts << " s, dense " << td << " s";
    expect_bounds_below_both_tours(js, jd);
    expect_legs_verified("s" + t, sparse_job, cache, js["configs"].get<int>(), std::string(tour) == "closed");
  }
  // The times really are asymmetric: some held pair differs from its reverse.
  const h5::File f = h5::File::open_read((dir / "sfront_up_closed" / "results.h5").string());
  const h5::Group m = f.open_group("matrix");
  const auto from = m.read_int("from").data, to = m.read_int("to").data;
  const auto time = m.read_double("time").data;
  int asymmetric = 0;
  for (std::size_t i = 0; i < from.size(); ++i)
    for (std::size_t j = 0; j < from.size(); ++j)
      if (from[i] == to[j] && to[i] == from[j] && std::isfinite(time[i]) && std::abs(time[i] - time[j]) > 1e-6 * time[i])
        ++asymmetric;
  EXPECT_GT(asymmetric, 0);
}

// A closed clustered sparse job (13 points, ik: all: the fewest of this grid whose bound is not
// the exact DP's): the default bound rounds solve exactly the node pairs behind the cluster
// graph's 1-tree (a higher bound, `cluster 1-tree, pairs priced`), 0 keeps the estimates; the
// tours are the same either way.
TEST_F(SparseE2E, ClusteredBoundRoundsPriceTheBoundAndNeverTheTours) {
  const fs::path priced_job = write_job("cpriced", 13, "sparse", 4, "{grid: 30, starts: 2}", true, "all", "closed");
  const fs::path plain_job = write_job("cestimates", 13, "sparse", 4, "{grid: 30, starts: 2}", true, "all", "closed");
  with_sequence_key(plain_job, "bound_rounds: 0");
  const SequencingOutcome priced = plan_in_process(priced_job), plain = plan_in_process(plain_job);
  EXPECT_EQ(priced.gap.bound_method.rfind("cluster 1-tree, pairs priced", 0), 0u) << priced.gap.bound_method;
  EXPECT_NE(plain.gap.bound_method.find("cluster 1-tree"), std::string::npos) << plain.gap.bound_method;
  EXPECT_EQ(plain.gap.bound_method.find("pairs priced"), std::string::npos) << plain.gap.bound_method;
  EXPECT_GT(priced.gap.lower_bound, plain.gap.lower_bound);
  EXPECT_LE(priced.gap.lower_bound, priced.min_time.total_time);
  expect_same_tours(priced, plain);
}

// More clusters than the exact DP takes (14 points, ik: all), open: the sparse run's bound is
// the cluster 1-tree over exact held times and velocity-limit times elsewhere, the dense run's
// over every exact time; both stay below both tours.
TEST_F(SparseE2E, ClusteredOneTreeBoundsStayBelowBothTours) {
  const std::string cache = (dir / "cache.h5").string();
  const fs::path sparse_job = write_job("sb", 14, "sparse", 4, "{grid: 30, starts: 2}", true, "all", "open");
  const fs::path dense_job = write_job("db", 14, "dense", 4, "{grid: 30, starts: 2}", true, "all", "open");
  for (const auto& [job, out] : {std::pair{sparse_job, "sb"}, std::pair{dense_job, "db"}}) {
    const CliRun r = run_robotour("run " + job.string() + " --out " + (dir / out).string() + " --cache " + cache +
                                  " --progress never --threads 2");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const json js = summary("sb"), jd = summary("db");
  for (const json* j : {&js, &jd}) EXPECT_NE((*j)["gap"]["bound_method"].get<std::string>().find("1-tree"), std::string::npos);
  expect_bounds_below_both_tours(js, jd);
}

TEST_F(SparseE2E, SameResultForOneAndTwoThreads) {
  const fs::path job = write_job("threads", 16, "sparse", 4);
  json a, b;
  for (const char* t : {"1", "2"}) {
    const CliRun r = run_robotour("run " + job.string() + " --out " + (dir / t).string() + " --cache none --progress never --threads " + t);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    (std::string(t) == "1" ? a : b) = summary(t);
  }
  for (json* j : {&a, &b}) j->erase("timing"), j->erase("threads");
  EXPECT_EQ(a, b);
}

TEST_F(SparseE2E, BadInputExitsBeforeAnyWork) {
  // K not below the number of points: exit 2 naming the key, from validate and from run.
  const fs::path job = write_job("k", 6, "sparse", 6);
  for (const char* cmd : {"validate ", "run "}) {
    const std::string options = std::string(cmd) == "run " ? " --cache none --out " + (dir / "o").string() : "";
    const CliRun r = run_robotour(std::string(cmd) + job.string() + options);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("sequence.candidates"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("fewer candidate successors than task points (6)"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "o"));
  // An unknown mode names the key, its line and the choices.
  std::ofstream(dir / "bogus.yaml") << "name: bogus\nrobot: {model: elbow3}\ntask: {points: k.csv}\nsequence:\n  matrix: fast\n";
  const CliRun bogus = run_robotour("validate " + (dir / "bogus.yaml").string());
  EXPECT_EQ(bogus.exit_code, 2) << bogus.output;
  EXPECT_NE(bogus.output.find("sequence.matrix (line 5)"), std::string::npos) << bogus.output;
  EXPECT_NE(bogus.output.find("expected dense, sparse or auto"), std::string::npos) << bogus.output;
  // A dense matrix of 4,000 configurations is beyond the memory guard: exit 2 naming
  // sequence.matrix and the way out, before a single transfer is solved.
  const fs::path big = write_job("big", 4000, "dense", 8);
  const CliRun r = run_robotour("run " + big.string() + " --cache none --progress never --out " + (dir / "big").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("sequence.matrix"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("memory guard"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("use sequence.matrix: sparse"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("transfers:"), std::string::npos) << r.output;
  // validate shows the choice and the work instead.
  const fs::path auto_job = write_job("auto", 400, "auto", 8);
  const CliRun v = run_robotour("validate " + auto_job.string());
  EXPECT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("transfer matrix: sparse (sequence.matrix: auto, 400 points > 250)"), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("directed transfers to solve"), std::string::npos) << v.output;
}

TEST_F(SparseE2E, LongSparseTourReportListsTransfersInCsv) {
  // 230 points, straight-line transfers only (fast; no plane to cross): more than report.py's
  // 200-row limit.
  const fs::path job = write_job("long", 230, "sparse", 6, "{optimize_path: false, grid: 20}", false);
  const CliRun r = run_robotour("run " + job.string() + " --out " + (dir / "long").string() + " --cache none --progress never");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* m : {"min_time", "min_distance", "min_angle"}) {
    const fs::path csv = dir / "long" / (std::string("transfers_") + m + ".csv");
    ASSERT_TRUE(fs::exists(csv)) << csv;
    std::ifstream in(csv);
    int lines = 0;
    for (std::string line; std::getline(in, line);) ++lines;
    EXPECT_EQ(lines, 231) << csv;  // header + one row per transfer of the closed tour
  }
  std::ifstream md(dir / "long" / "report.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("](transfers_min_time.csv)"), std::string::npos);
  EXPECT_LT(text.size(), 20000u) << "report.md should not list 230 transfers per method";
  const CliRun check = run_command("/usr/bin/python3 " + std::string(ROBOTOUR_SOURCE_DIR) + "/scripts/check_report.py " +
                             (dir / "long").string());
  EXPECT_EQ(check.exit_code, 0) << check.output;
}
