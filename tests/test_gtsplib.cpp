// GTSPLIB instances: the reader's sets and its errors (each naming the line), the shipped
// instances' shape, and the clustered GA on small generated GTSPLIB files against Held–Karp.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "io/input_error.hpp"
#include "io/tsplib.hpp"
#include "solvers/tour/ga/ga.hpp"
#include "solvers/tour/held_karp.hpp"
#include "tests/tsplib_error_line.hpp"

using namespace robotour;

namespace {

const std::string kGtsplibDir = ROBOTOUR_SOURCE_DIR "/tests/data/gtsplib";

using test_support::write_temp_file;

using test_support::tsplib_error_line;

// A random EUC_2D GTSPLIB file: `sets` sets of 1–4 nodes each, nodes listed set by set in a
// shuffled order so that set membership does not follow node numbers.
std::string random_gtsp(std::mt19937& rng, int sets) {
  std::uniform_int_distribution<int> size(1, 4), coord(0, 1000);
  std::vector<int> set_of;
  for (int s = 0; s < sets; ++s)
    for (int k = size(rng); k > 0; --k) set_of.push_back(s);
  std::shuffle(set_of.begin(), set_of.end(), rng);
  const int n = static_cast<int>(set_of.size());
  std::ostringstream f;
  f << "NAME : random\nTYPE : GTSP\nDIMENSION : " << n << "\nGTSP_SETS : " << sets
    << "\nEDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n";
  for (int v = 0; v < n; ++v) f << v + 1 << ' ' << coord(rng) << ' ' << coord(rng) << '\n';
  f << "GTSP_SET_SECTION\n";
  for (int s = 0; s < sets; ++s) {
    f << s + 1;
    for (int v = 0; v < n; ++v)
      if (set_of[static_cast<std::size_t>(v)] == s) f << ' ' << v + 1;
    f << " -1\n";
  }
  f << "EOF\n";
  return f.str();
}

const std::string kHeader = "NAME : g\nTYPE : GTSP\nDIMENSION : 4\nGTSP_SETS : 2\nEDGE_WEIGHT_TYPE : EUC_2D\n"
                            "NODE_COORD_SECTION\n1 0 0\n2 1 0\n3 5 5\n4 6 6\n";  // lines 1–10

}  // namespace

TEST(Gtsplib, ReadsSetsAsClusters) {
  const TsplibInstance inst = read_tsplib_instance(write_temp_file("g.gtsp", kHeader + "GTSP_SET_SECTION\n1 1 3 -1\n2 2\n4 -1\nEOF\n"));
  EXPECT_EQ(inst.type, "GTSP");
  EXPECT_EQ(inst.problem.n_clusters(), 2);
  EXPECT_EQ(inst.problem.cluster, (std::vector<int>{0, 1, 0, 1}));
  EXPECT_EQ(inst.problem.cost(0, 1), 1.0);
}

TEST(Gtsplib, ShippedInstancesHaveTheirSets) {
  const TsplibInstance rat = read_tsplib_instance(kGtsplibDir + "/39rat195.gtsp");
  EXPECT_EQ(rat.type, "GTSP");
  EXPECT_EQ(rat.problem.n_nodes(), 195);
  EXPECT_EQ(rat.problem.n_clusters(), 39);
  const TsplibInstance si = read_tsplib_instance(kGtsplibDir + "/107si535.gtsp");  // TYPE : GTSP (M.~Hofmeister)
  EXPECT_EQ(si.type, "GTSP");
  EXPECT_EQ(si.problem.n_nodes(), 535);
  EXPECT_EQ(si.problem.n_clusters(), 107);
  EXPECT_TRUE(si.problem.symmetric());
}

TEST(Gtsplib, MalformedSetsNameTheLine) {
  // Set number out of range / repeated, node out of range / in two sets, an empty set.
  EXPECT_EQ(tsplib_error_line("s1.gtsp", kHeader + "GTSP_SET_SECTION\n3 1 2 -1\n"), 12);
  EXPECT_EQ(tsplib_error_line("s2.gtsp", kHeader + "GTSP_SET_SECTION\n1 1 2 -1\n1 3 4 -1\n"), 13);
  EXPECT_EQ(tsplib_error_line("s3.gtsp", kHeader + "GTSP_SET_SECTION\n1 1 9 -1\n"), 12);
  EXPECT_EQ(tsplib_error_line("s4.gtsp", kHeader + "GTSP_SET_SECTION\n1 1 2 -1\n2 2 3 4 -1\n"), 13);
  EXPECT_EQ(tsplib_error_line("s5.gtsp", kHeader + "GTSP_SET_SECTION\n1 1 2 3 4 -1\n2 -1\n"), 13);
  // A node in no set: the section's line.
  EXPECT_EQ(tsplib_error_line("s6.gtsp", kHeader + "GTSP_SET_SECTION\n1 1 2 -1\n2 3 -1\nEOF\n"), 11);
  // Missing -1 at the end of the file.
  EXPECT_EQ(tsplib_error_line("s7.gtsp", kHeader + "GTSP_SET_SECTION\n1 1 2 -1\n2 3 4\n"), 13);
  // Sets without TYPE GTSP, GTSP without sets, sets before GTSP_SETS, more sets than nodes.
  const std::string tsp = "NAME : g\nTYPE : TSP\nDIMENSION : 2\nGTSP_SETS : 1\nEDGE_WEIGHT_TYPE : EUC_2D\n"
                          "NODE_COORD_SECTION\n1 0 0\n2 1 0\nGTSP_SET_SECTION\n1 1 2 -1\n";
  EXPECT_EQ(tsplib_error_line("s8.tsp", tsp), 10);
  EXPECT_EQ(tsplib_error_line("s9.gtsp", kHeader + "EOF\n"), 11);
  EXPECT_EQ(tsplib_error_line("s10.gtsp", "TYPE : GTSP\nDIMENSION : 2\nGTSP_SET_SECTION\n1 1 2 -1\n"), 3);
  EXPECT_EQ(tsplib_error_line("s11.gtsp", "TYPE : GTSP\nDIMENSION : 2\nGTSP_SETS : 3\nGTSP_SET_SECTION\n"), 4);
  EXPECT_EQ(tsplib_error_line("s12.gtsp", "TYPE : GTSP\nDIMENSION : 2\nGTSP_SETS : x\n"), 3);
}

// The GA (Held–Karp shortcut off) reaches the exact optimum of small generated GTSPLIB files.
TEST(Gtsplib, ClusteredGaEqualsHeldKarpOnGeneratedFiles) {
  std::mt19937 rng(20261215);
  GaSettings settings;
  settings.exact_max_clusters = 0;
  settings.islands = 2;
  settings.population = 16;
  settings.stall_generations = 60;
  for (int trial = 0; trial < 20; ++trial) {
    const int sets = 6 + trial % 8;
    const TourProblem p = read_tsplib(write_temp_file("random.gtsp", random_gtsp(rng, sets)));
    ASSERT_EQ(p.n_clusters(), sets);
    const Tour exact = held_karp(p);
    settings.seed = static_cast<std::uint64_t>(trial + 1);
    const GaResult ga = solve_tour(p, settings);
    EXPECT_NE(ga.stop_reason, "exact");
    EXPECT_NEAR(ga.best.cost, exact.cost, 1e-9) << "trial " << trial << ", " << sets << " sets";
    EXPECT_NEAR(tour_cost(p, ga.best.nodes), ga.best.cost, 1e-9);
  }
}
