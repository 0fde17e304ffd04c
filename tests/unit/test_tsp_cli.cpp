// `robotour tsp` with the sparse options end to end: the written tour, the candidate count and its
// default, the time limit, and exit 2 for bad options.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "io/tsplib.hpp"
#include "solvers/tour/ga/ga_symmetric_tsp.hpp"
#include "solvers/tour/tour_problem.hpp"
#include "tests/support/planar_points.hpp"

using namespace robotour;
using robotour::test_support::Points;
using robotour::test_support::write_tsp;
namespace fs = std::filesystem;

namespace {

int run(const std::string& args, std::string& output) {
  const std::string out_file = ::testing::TempDir() + "/sparse_cli_out.txt";
  const int status = std::system((std::string(ROBOTOUR_BINARY) + " " + args + " > " + out_file + " 2>&1").c_str());
  std::ifstream f(out_file);
  output.assign(std::istreambuf_iterator<char>(f), {});
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(TspCli, SparseOptionsEndToEnd) {
  std::mt19937 rng(17);
  Points p;
  std::uniform_int_distribution<int> c(0, 100000);
  for (int i = 0; i < 400; ++i) p.x.push_back(c(rng)), p.y.push_back(c(rng));
  const std::string file = write_tsp("cli400.tsp", p);
  const std::string tour = ::testing::TempDir() + "/cli400.tour";
  std::string out;
  ASSERT_EQ(run("tsp " + file + " --mode sparse --candidates 8 --threads 2 --json --tour-out " + tour, out), 0) << out;
  EXPECT_NE(out.find("\"mode\":\"sparse\""), std::string::npos) << out;
  EXPECT_NE(out.find("\"candidates\":8"), std::string::npos) << out;
  // The written tour is a permutation whose dense length is the reported length.
  const TourProblem dense = read_tsplib(file);
  const std::vector<int> written = read_tsplib_tour(tour);
  const auto at = out.find("\"length\":");
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(tour_cost(dense, written), std::stod(out.substr(at + 9)));
  // Without --candidates: the dense GA's neighbour-list length, declared once.
  ASSERT_EQ(run("tsp " + file + " --mode sparse --time-limit 0 --threads 1 --json", out), 0) << out;
  EXPECT_NE(out.find("\"candidates\":" + std::to_string(SymmetricTspOptions{}.neighbours)), std::string::npos) << out;
  // A time limit stops the run and the best tour so far is still written.
  fs::remove(tour);
  ASSERT_EQ(run("tsp " + file + " --mode sparse --time-limit 0 --threads 2 --json --tour-out " + tour, out), 0) << out;
  EXPECT_NE(out.find("\"stop_reason\":\"time_limit\""), std::string::npos) << out;
  EXPECT_EQ(read_tsplib_tour(tour).size(), 400U);
  // Bad K, sparse on an instance without usable coordinates: exit 2 naming the option, no output.
  fs::remove(tour);
  EXPECT_EQ(run("tsp " + file + " --mode sparse --candidates 400 --tour-out " + tour, out), 2);
  EXPECT_NE(out.find("--candidates"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(tour));
  EXPECT_EQ(run("tsp " + file + " --mode sparse --candidates 0", out), 2);
  const std::string gtsp = ROBOTOUR_SOURCE_DIR "/tests/data/gtsplib/39rat195.gtsp";
  EXPECT_EQ(run("tsp " + gtsp + " --mode sparse", out), 2);
  EXPECT_NE(out.find("sparse mode needs"), std::string::npos) << out;
}
