// The sparse (planar) sequencer path: grid nearest-neighbour queries against brute force, the
// planar working problem against the dense matrix, EAX gains on the planar form, the sparse GA
// against the dense one on the same points, and the `robotour tsp` sparse options end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>
#include <string>

#include "io/tsplib.hpp"
#include "solvers/tour/candidates.hpp"
#include "solvers/tour/ga/ga.hpp"
#include "solvers/tour/ga/ga_eax.hpp"
#include "solvers/tour/ga/ga_planar_start.hpp"
#include "solvers/tour/ga/ga_symmetric_tsp.hpp"
#include "solvers/tour/local_search.hpp"

using namespace robotour;
namespace fs = std::filesystem;

namespace {

struct Points {
  std::vector<double> x, y;
};

// Uniform integer points, plus a tight group and exact duplicates (ties, empty and crowded cells).
Points random_points(std::mt19937& rng, int n) {
  std::uniform_int_distribution<int> c(0, 100000);
  Points p;
  for (int i = 0; i < n; ++i) {
    if (i % 17 == 3 && i > 0) {  // a duplicate of an earlier point
      p.x.push_back(p.x[static_cast<std::size_t>(i / 2)]);
      p.y.push_back(p.y[static_cast<std::size_t>(i / 2)]);
    } else if (i % 5 == 0) {     // a tight group near (500, 500)
      p.x.push_back(500 + c(rng) % 7);
      p.y.push_back(500 + c(rng) % 7);
    } else {
      p.x.push_back(c(rng));
      p.y.push_back(c(rng));
    }
  }
  return p;
}

double d2(const Points& p, int i, int j) {
  const double dx = p.x[static_cast<std::size_t>(i)] - p.x[static_cast<std::size_t>(j)];
  const double dy = p.y[static_cast<std::size_t>(i)] - p.y[static_cast<std::size_t>(j)];
  return dx * dx + dy * dy;
}

std::vector<int> brute_nearest(const Points& p, int i, int k) {
  std::vector<int> others;
  for (int j = 0; j < static_cast<int>(p.x.size()); ++j)
    if (j != i) others.push_back(j);
  std::sort(others.begin(), others.end(), [&](int a, int b) { return std::pair{d2(p, i, a), a} < std::pair{d2(p, i, b), b}; });
  others.resize(static_cast<std::size_t>(k));
  return others;
}

std::string write_tsp(const std::string& name, const Points& p) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream f(path);
  f << "NAME : " << name << "\nTYPE : TSP\nDIMENSION : " << p.x.size() << "\nEDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n";
  for (std::size_t i = 0; i < p.x.size(); ++i) f << i + 1 << ' ' << p.x[i] << ' ' << p.y[i] << '\n';
  f << "EOF\n";
  return path;
}

int run(const std::string& args, std::string& output) {
  const std::string out_file = ::testing::TempDir() + "/sparse_cli_out.txt";
  const int status = std::system((std::string(ROBOTOUR_BINARY) + " " + args + " > " + out_file + " 2>&1").c_str());
  std::ifstream f(out_file);
  output.assign(std::istreambuf_iterator<char>(f), {});
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(Candidates, GridNearestEqualsBruteForce) {
  std::mt19937 rng(5);
  for (const int n : {2, 3, 40, 700}) {
    const Points p = random_points(rng, n);
    const int k = std::min(n - 1, 12);
    const std::vector<int> lists = nearest_neighbour_lists(p.x, p.y, k);
    for (int i = 0; i < n; ++i) {
      const std::vector<int> expected = brute_nearest(p, i, k);
      for (int t = 0; t < k; ++t)  // ties may come in any order among equal distances
        EXPECT_EQ(d2(p, i, lists[static_cast<std::size_t>(i * k + t)]), d2(p, i, expected[static_cast<std::size_t>(t)]))
            << "n " << n << " point " << i << " rank " << t;
    }
  }
  // Collinear points: the grid degenerates to one row.
  Points line;
  for (int i = 0; i < 300; ++i) line.x.push_back(i * 3.0), line.y.push_back(7.0);
  const std::vector<int> lists = nearest_neighbour_lists(line.x, line.y, 4);
  for (int i = 0; i < 300; ++i)
    EXPECT_EQ(d2(line, i, lists[static_cast<std::size_t>(i * 4 + 3)]), d2(line, i, brute_nearest(line, i, 4)[3]));
}

TEST(Candidates, NearestRemainingSkipsRemovedPoints) {
  std::mt19937 rng(9);
  const Points p = random_points(rng, 400);
  PointGrid grid(p.x, p.y);
  std::vector<char> removed(400, 0);
  std::vector<int> order(400);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  for (int step = 0; step < 399; ++step) {
    const int v = order[static_cast<std::size_t>(step)];
    grid.remove(v);
    removed[static_cast<std::size_t>(v)] = 1;
    const int probe = order[static_cast<std::size_t>(step + 1)];
    double best = 1e300;
    for (int j = 0; j < 400; ++j)
      if (!removed[static_cast<std::size_t>(j)] && j != probe) best = std::min(best, d2(p, probe, j));
    const int got = grid.nearest_remaining(probe);
    if (step == 398) {
      EXPECT_EQ(got, -1);  // only the probe itself is left
    } else {
      ASSERT_GE(got, 0);
      EXPECT_FALSE(removed[static_cast<std::size_t>(got)]);
      EXPECT_EQ(d2(p, probe, got), best);
    }
  }
  grid.restore_all();
  EXPECT_GE(grid.nearest_remaining(order[0]), 0);
}

TEST(PlanarTsp, DistancesMatchTheDenseMatrixAndEaxGainsAreExact) {
  std::mt19937 rng(11);
  const Points p = random_points(rng, 300);
  TsplibInstance inst = read_tsplib_instance(write_tsp("planar300.tsp", p));
  const SymmetricTsp tsp = make_planar_symmetric_tsp(inst.x, inst.y, *inst.metric, 10);
  ASSERT_TRUE(tsp.planar());
  for (int i = 0; i < 300; i += 7)
    for (int j = 0; j < 300; j += 5)
      if (i != j) {
        ASSERT_EQ(tsp.dist(i, j), inst.problem.cost(i, j));
      }
  PlanarStart start(tsp);
  LocalSearch search(tsp);
  EaxCrossover eax(tsp);
  GaRng ga_rng(2, 0);
  std::vector<std::vector<int>> optima;
  for (int s = 0; s < 6; ++s) {
    std::vector<int> tour = start.nearest_neighbour_tour(s * 41);
    std::vector<int> sorted = tour;
    std::sort(sorted.begin(), sorted.end());
    for (int v = 0; v < 300; ++v) ASSERT_EQ(sorted[static_cast<std::size_t>(v)], v);
    search.optimize(tour);
    optima.push_back(tour);
  }
  for (std::size_t i = 0; i + 1 < optima.size(); ++i) {
    std::vector<int> child;
    const double delta = eax.cross(optima[i], optima[i + 1], 30, ga_rng, child);
    std::vector<int> sorted = child;
    std::sort(sorted.begin(), sorted.end());
    for (int v = 0; v < 300; ++v) ASSERT_EQ(sorted[static_cast<std::size_t>(v)], v);
    EXPECT_EQ(tsp.tour_length(child) - tsp.tour_length(optima[i]), delta);  // integer lengths: exact
  }
}

// Same points, same seed: the sparse GA (candidate lists, no matrix) matches the dense one's
// quality; both tours are priced on the dense matrix.
TEST(PlanarTsp, SparseGaMatchesDenseGaOnTheSamePoints) {
  std::mt19937 rng(13);
  for (const int n : {120, 250}) {
    Points p;
    std::uniform_int_distribution<int> c(0, 10000);
    for (int i = 0; i < n; ++i) p.x.push_back(c(rng)), p.y.push_back(c(rng));
    TsplibInstance inst = read_tsplib_instance(write_tsp("same" + std::to_string(n) + ".tsp", p));
    GaSettings settings;
    settings.seed = 3;
    const GaResult dense = solve_tour(inst.problem, settings);
    const SymmetricTsp tsp = make_planar_symmetric_tsp(inst.x, inst.y, *inst.metric, 10);
    const GaResult sparse = solve_symmetric_tsp(tsp, settings);
    ASSERT_EQ(sparse.best.nodes.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(sparse.best.nodes.front(), 0);
    EXPECT_EQ(tour_cost(inst.problem, sparse.best.nodes), sparse.best.cost);
    EXPECT_LE(sparse.best.cost, dense.best.cost * 1.003) << n << " cities";
  }
}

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
