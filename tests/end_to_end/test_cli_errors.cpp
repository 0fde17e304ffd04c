// Bad input through the CLI: every case must end with its documented exit code (docs/cli.md) and a
// message that names the file and the key or line, and must never crash, hang or change a cache
// file it was given. Caches that are HDF5 but not usable are test_cli_cache_errors.cpp's.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/bad_input.hpp"
#include "tests/support/cli_run.hpp"

using namespace std::string_literals;
namespace fs = std::filesystem;
using namespace robotour;
using test_support::kBadInputTimeoutSeconds;
using test_support::kGood;
using test_support::kPoints;
using test_support::read_file;

namespace {

struct Case {
  std::string name;
  std::string job;           // job file text ("" = no job file written)
  std::string args;          // after the binary; {job} {dir} are substituted
  int exit_code;
  std::vector<std::string> expect;  // substrings of the output
  std::vector<std::pair<std::string, std::string>> files{};  // extra files (relative to dir)
};
// Without it GoogleTest prints a Case as its raw bytes (heap addresses, padding), and those become
// part of the ctest names that gtest_discover_tests registers: names that change from build to build.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

std::vector<Case> cases() {
  const std::string run = "run {job} --cache none --out {dir}/out --progress never";
  return {
      {"malformed_yaml", "name: [unclosed\nrobot: {model: elbow3\n", run, 2, {"job.yaml", "line"}},
      {"unknown_top_key", kGood + "colour: red\n", run, 2, {"job.yaml", "colour"}},
      {"unknown_nested_key", kGood + "transfer: {gird: 50}\n", run, 2, {"job.yaml", "gird"}},
      {"wrong_type", kGood + "transfer: {grid: fifty}\n", run, 2, {"job.yaml", "transfer.grid"}},
      {"missing_name", "robot: {model: elbow3}\n" + kPoints, run, 2, {"job.yaml", "name"}},
      {"missing_robot_model", "name: x\nrobot: {}\n" + kPoints, run, 2, {"job.yaml", "model"}},
      {"missing_points", "name: x\nrobot: {model: elbow3}\ntask: {tour: closed}\n", run, 2, {"job.yaml", "points"}},
      {"negative_torque", "name: x\nrobot: {model: elbow3, torque_limits: [140, -1, 50]}\n" + kPoints, run, 2,
       {"job.yaml", "torque_limits"}},
      {"zero_velocity", "name: x\nrobot: {model: elbow3, velocity_limits: [3, 0, 3]}\n" + kPoints, run, 2,
       {"job.yaml", "velocity_limits"}},
      {"nan_coordinate", "name: x\nrobot: {model: elbow3}\ntask: {points: [[1, 0, .nan], [1, 0.2, 0.3]]}\n", run, 2,
       {"job.yaml", "points"}},
      {"inf_coordinate", "name: x\nrobot: {model: elbow3}\ntask: {points: [[1, 0, 0.3], [1, .inf, 0.3]]}\n", run, 2,
       {"job.yaml", "points"}},
      {"unreachable_point", "name: x\nrobot: {model: elbow3}\ntask: {points: [[1, 0, 0.3], [3, 0, 0.3]]}\n", run, 2,
       {"job.yaml", "P2", "unreachable"}},
      {"duplicate_points", "name: x\nrobot: {model: elbow3}\ntask: {points: [[1, 0, 0.3], [1, 0.2, 0.3], [1, 0, 0.3]]}\n",
       run, 2, {"job.yaml", "duplicate"}},
      {"missing_points_file", "name: x\nrobot: {model: elbow3}\ntask: {points: nowhere.csv}\n", run, 2, {"nowhere.csv"}},
      {"csv_bad_row", "name: x\nrobot: {model: elbow3}\ntask: {points: p.csv}\n", run, 2, {"p.csv", "line 3"},
       {{"p.csv", "x,y,z\n1.0,0.0,0.3\n1.0,abc,0.3\n"}}},
      {"csv_bad_header", "name: x\nrobot: {model: elbow3}\ntask: {points: p.csv}\n", run, 2, {"p.csv", "line 1"},
       {{"p.csv", "a,b,c\n1.0,0.0,0.3\n"}}},
      {"missing_urdf", "name: x\nrobot: {model: robots/none.urdf}\n" + kPoints, run, 2, {"none.urdf"}},
      {"broken_urdf", "name: x\nrobot: {model: broken.urdf, base_link: a, tip_link: b}\n" + kPoints, run, 2,
       {"broken.urdf"}, {{"broken.urdf", "<robot name='x'><link name='a'/><joint"}}},
      {"unknown_preset", "name: x\nrobot: {model: elbow9}\n" + kPoints, run, 2, {"elbow9"}},
      {"grid_too_small", kGood + "transfer: {grid: 1}\n", run, 2, {"job.yaml", "grid"}},
      {"zero_islands", kGood + "sequence: {islands: 0}\n", run, 2, {"job.yaml", "islands"}},
      {"huge_grid", kGood + "transfer: {grid: 1000000000}\n", run, 2, {"job.yaml", "transfer.grid", "10000"}},
      // An optimiser that was measured against the default, not a job mode: the file, line, key and the accepted value.
      {"measured_optimizer", kGood + "transfer: {optimizer: ipopt}\n", run, 2,
       {"job.yaml", "line 6", "transfer.optimizer", "'ipopt'", "expected slsqp"}},
      {"huge_trajectory_rate", kGood + "output: {trajectory_rate: 1e9}\n", run, 2, {"job.yaml", "trajectory_rate"}},
      {"unknown_branch", "name: x\nrobot: {model: elbow3}\ntask: {points: [[1, 0, 0.3], [1, 0.2, 0.3]], ik: sideways}\n",
       run, 2, {"job.yaml", "ik"}},
      {"unknown_tour_kind", "name: x\nrobot: {model: elbow3}\ntask: {points: [[1, 0, 0.3], [1, 0.2, 0.3]], tour: spiral}\n",
       run, 2, {"job.yaml", "tour"}},
      {"home_behind_plane", kGood + "  start: home\nobstacles: [{plane: {point: [1, 0, 0], normal: [1, 0, 0]}}]\n", run, 2,
       {"job.yaml", "task.start", "home"}},
      {"zero_plane_normal", kGood + "obstacles: [{plane: {point: [1, 0, 0], normal: [0, 0, 0]}}]\n", run, 2,
       {"job.yaml", "normal"}},
      {"single_point", "name: x\nrobot: {model: elbow3}\ntask: {points: [[1, 0, 0.3]]}\n", run, 2, {"job.yaml", "points"}},
      {"missing_job_file", "", "run {dir}/absent.yaml --cache none", 2, {"absent.yaml"}},
      {"gravity_overload", "name: x\nrobot: {model: elbow3, torque_limits: [140, 20, 50]}\n" + kPoints, run, 3,
       {"gravity", "joint 2"}},
      {"garbage_cache", kGood, "run {job} --cache {dir}/cache.h5 --out {dir}/out --progress never", 2, {"cache.h5"},
       {{"cache.h5", "this is not an HDF5 file at all\n"}}},
      {"cache_is_directory", kGood, "run {job} --cache {dir} --out {dir}/out --progress never", 2, {"is a directory"}},
      {"unwritable_output", kGood, "run {job} --cache none --out {dir}/file/out --progress never", 2, {"out"},
       {{"file", "a plain file where a directory should be\n"}}},
      {"zero_threads", kGood, "run {job} --threads 0 --cache none", 2, {"threads"}},
      {"absurd_threads", kGood, "run {job} --threads 99999999 --cache none", 2, {"threads"}},
      {"negative_seed", kGood, "run {job} --seed -1 --cache none", 2, {"seed"}},
      {"foreign_output_dir", kGood, "run {job} --cache none --out {dir}/mine --progress never", 2,
       {"output.dir", "not a robotour output directory"}, {{"mine/thesis.tex", "precious\n"}}},
      {"bad_progress", kGood, "run {job} --progress sometimes --cache none", 2, {"progress"}},
      {"bad_log_level", kGood, "run {job} --log-level loud --cache none --out {dir}/out", 2, {"log-level"}},
      {"sequence_without_matrix", kGood, "sequence {job} --cache {dir}/empty.h5 --out {dir}/out --progress never", 2,
       {"robotour matrix"}},
      {"tsp_malformed", "", "tsp {dir}/bad.tsp", 2, {"bad.tsp", "line"},
       {{"bad.tsp", "NAME: bad\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 x 1\n"}}},
      {"transfer_bad_numbers", "", "transfer --robot elbow3 --qa 0,0 --qb 1,1,1", 2, {"qa"}},
  };
}

class CliErrors : public ::testing::TestWithParam<Case> {};

TEST_P(CliErrors, ExitCodeAndMessage) {
  const Case& c = GetParam();
  const fs::path dir = fs::temp_directory_path() / ("robotour-err-" + std::to_string(getpid()) + "-" + c.name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  if (!c.job.empty()) std::ofstream(dir / "job.yaml") << c.job;
  for (const auto& [name, text] : c.files) {
    fs::create_directories((dir / name).parent_path());
    std::ofstream(dir / name) << text;
  }
  std::vector<std::pair<fs::path, std::string>> before;
  for (const auto& [name, text] : c.files) before.emplace_back(dir / name, read_file(dir / name));

  std::string args = replace_all(replace_all(c.args, "{job}", (dir / "job.yaml").string()), "{dir}", dir.string());
  const auto [exit_code, out] = test_support::run_robotour(args, kBadInputTimeoutSeconds);
  ASSERT_NE(exit_code, -1) << "crashed: " << out;
  EXPECT_EQ(exit_code, c.exit_code) << out;
  for (const std::string& s : c.expect) EXPECT_NE(out.find(s), std::string::npos) << "expected '" << s << "' in:\n" << out;
  EXPECT_EQ(out.find("internal error"), std::string::npos) << out;
  for (const auto& [path, text] : before) EXPECT_EQ(read_file(path), text) << path << " was modified";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(BadInput, CliErrors, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

}  // namespace
