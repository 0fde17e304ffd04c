// TSPLIB reader: every supported weight type and explicit format on small hand-written files,
// TSPLIB95's rounding rules, error lines of malformed files, and the shipped optimal tours.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "io/input_error.hpp"
#include "io/tsplib.hpp"
#include "solvers/tour/held_karp.hpp"
#include "tests/support/tsplib_error_line.hpp"
#include "tests/support/tsplib_optima.hpp"

using namespace robotour;

namespace {

using test_support::write_temp_file;

using test_support::tsplib_error_line;

const std::string kTsplibDir = ROBOTOUR_TSPLIB_DIR;

double closed_length(const TourProblem& p, const std::vector<int>& tour) { return tour_cost(p, tour); }

}  // namespace

TEST(Tsplib, Euc2dRoundsToNearest) {
  const TourProblem p = read_tsplib(write_temp_file("euc.tsp",
                                               "NAME : euc\nTYPE : TSP\nDIMENSION : 3\nEDGE_WEIGHT_TYPE : EUC_2D\n"
                                               "NODE_COORD_SECTION\n1 0 0\n2 3 4\n3 1.0 1.6\nEOF\n"));
  ASSERT_EQ(p.n_nodes(), 3);
  EXPECT_EQ(p.cost(0, 1), 5.0);
  EXPECT_EQ(p.cost(1, 0), 5.0);
  EXPECT_EQ(p.cost(0, 2), 2.0);  // 1.887 → 2
  EXPECT_EQ(p.cost(1, 2), 3.0);  // √(4 + 5.76) = 3.124 → 3
  EXPECT_TRUE(p.symmetric());
  EXPECT_TRUE(p.closed);
}

TEST(Tsplib, Ceil2dRoundsUp) {
  const TourProblem p = read_tsplib(write_temp_file("ceil.tsp",
                                               "NAME: ceil\nTYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: CEIL_2D\n"
                                               "NODE_COORD_SECTION\n1 0 0\n2 1 1\n"));
  EXPECT_EQ(p.cost(0, 1), 2.0);
}

TEST(Tsplib, AttPseudoEuclidean) {
  EXPECT_EQ(tsplib_att(0, 0, 10, 0), 4.0);   // r = √10 = 3.16, nint 3 < r → 4
  EXPECT_EQ(tsplib_att(0, 0, 30, 40), 16.0); // r = √250 = 15.81, nint 16 ≥ r → 16
  const TourProblem p = read_tsplib(write_temp_file("att.tsp",
                                               "NAME : att\nTYPE : TSP\nDIMENSION : 2\nEDGE_WEIGHT_TYPE : ATT\n"
                                               "NODE_COORD_SECTION\n1 0 0\n2 10 0\nEOF\n"));
  EXPECT_EQ(p.cost(0, 1), 4.0);
}

// Found by fuzz_tsplib (UBSan): ATT's rounding cast a distance of 2e35 to long long, undefined
// behaviour that gave a negative distance on x86. Huge finite coordinates give huge distances.
TEST(Tsplib, HugeCoordinatesGiveHugeDistances) {
  const double r = std::sqrt(6.7e35 * 6.7e35 / 10.0);
  EXPECT_GE(tsplib_att(0, 0, 6.7e35, 0), r);
  EXPECT_LE(tsplib_att(0, 0, 6.7e35, 0), r * (1.0 + 1e-15));
  EXPECT_GE(tsplib_euc_2d(0, 0, 6.7e35, 0), 6.7e35 * (1.0 - 1e-15));
  EXPECT_GE(tsplib_ceil_2d(0, 0, 6.7e35, 0), 6.7e35);
  const TourProblem p = read_tsplib(write_temp_file("att_huge.tsp", "TYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: ATT\n"
                                                                    "NODE_COORD_SECTION\n1 67e34 1453\n2 2233 10\n3 5530 1424\nEOF\n"));
  EXPECT_GT(p.cost(0, 1), 1e34);
  EXPECT_EQ(p.cost(0, 1), p.cost(1, 0));
}

TEST(Tsplib, GeoBurma14HasItsPublishedOptimum) {
  // burma14 (TSPLIB, GEO): DDD.MM coordinates, RRR = 6378.388; proven optimum 3323.
  const std::string coords =
      "1 16.47 96.10\n2 16.47 94.44\n3 20.09 92.54\n4 22.39 93.37\n5 25.23 97.24\n6 22.00 96.05\n"
      "7 20.47 97.02\n8 17.20 96.29\n9 16.30 97.38\n10 14.05 98.12\n11 16.53 97.38\n12 21.52 95.59\n"
      "13 19.41 97.13\n14 20.09 94.55\n";
  const TourProblem p = read_tsplib(write_temp_file("burma14.tsp",
                                               "NAME: burma14\nTYPE: TSP\nCOMMENT: 14-Staedte in Burma (Zaw Win)\n"
                                               "DIMENSION: 14\nEDGE_WEIGHT_TYPE: GEO\nEDGE_WEIGHT_FORMAT: FUNCTION\n"
                                               "DISPLAY_DATA_TYPE: COORD_DISPLAY\nNODE_COORD_SECTION\n" + coords + "EOF\n"));
  EXPECT_EQ(p.cost(0, 1), 153.0);
  EXPECT_EQ(p.cost(0, 4), 966.0);
  EXPECT_EQ(held_karp(p).cost, 3323.0);
}

TEST(Tsplib, ExplicitFormatsGiveTheSameSymmetricMatrix) {
  // d = [[0 1 2 3] [1 0 4 5] [2 4 0 6] [3 5 6 0]]
  const std::string head = "TYPE: TSP\nDIMENSION: 4\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: ";
  const std::map<std::string, std::string> formats = {
      {"FULL_MATRIX", "0 1 2 3\n1 0 4 5\n2 4 0 6\n3 5 6 0\n"},
      {"UPPER_ROW", "1 2 3\n4 5\n6\n"},
      {"LOWER_ROW", "1\n2 4\n3 5 6\n"},
      {"UPPER_DIAG_ROW", "0 1 2 3\n0 4 5\n0 6\n0\n"},
      {"LOWER_DIAG_ROW", "0\n1 0\n2 4 0\n3 5 6 0\n"},
  };
  for (const auto& [format, data] : formats) {
    const TourProblem p = read_tsplib(write_temp_file(format + ".tsp", "NAME: x\n" + head + format + "\nEDGE_WEIGHT_SECTION\n" + data + "EOF\n"));
    ASSERT_EQ(p.n_nodes(), 4) << format;
    EXPECT_EQ(p.cost(0, 1), 1.0) << format;
    EXPECT_EQ(p.cost(2, 0), 2.0) << format;
    EXPECT_EQ(p.cost(1, 3), 5.0) << format;
    EXPECT_EQ(p.cost(3, 2), 6.0) << format;
    EXPECT_TRUE(p.symmetric()) << format;
  }
}

TEST(Tsplib, ExplicitNumbersMaySpanLines) {
  const TourProblem p = read_tsplib(write_temp_file("span.tsp",
                                               "TYPE: TSP\nDIMENSION: 4\nEDGE_WEIGHT_TYPE: EXPLICIT\n"
                                               "EDGE_WEIGHT_FORMAT: UPPER_ROW\nEDGE_WEIGHT_SECTION\n1 2\n3 4 5 6\n"));
  EXPECT_EQ(p.cost(3, 2), 6.0);
  EXPECT_EQ(p.cost(1, 2), 4.0);
}

TEST(Tsplib, AtspFullMatrixKeepsDirectionAndIgnoresDiagonal) {
  const TourProblem p = read_tsplib(write_temp_file("small.atsp",
                                               "NAME: small\nTYPE: ATSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\n"
                                               "EDGE_WEIGHT_FORMAT: FULL_MATRIX\nEDGE_WEIGHT_SECTION\n"
                                               "9999 1 2\n3 9999 4\n5 6 9999\nEOF\n"));
  EXPECT_EQ(p.cost(0, 1), 1.0);
  EXPECT_EQ(p.cost(1, 0), 3.0);
  EXPECT_EQ(p.cost(2, 1), 6.0);
  EXPECT_EQ(p.cost(1, 1), 0.0);
  EXPECT_FALSE(p.symmetric());
  const TsplibInstance inst = read_tsplib_instance(kTsplibDir + "/br17.atsp");
  EXPECT_EQ(inst.type, "ATSP");
  EXPECT_EQ(inst.name, "br17");
  EXPECT_EQ(inst.problem.n_nodes(), 17);
}

TEST(Tsplib, MalformedFilesNameTheLine) {
  EXPECT_EQ(tsplib_error_line("bad1.tsp", "NAME: a\nTYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 x 1\n"), 7);
  EXPECT_EQ(tsplib_error_line("bad2.tsp", "NAME: a\nTYPE: CVRP\n"), 2);
  EXPECT_EQ(tsplib_error_line("bad3.tsp", "NAME: a\nTYPE: TSP\nDIMENSION: -3\n"), 3);
  EXPECT_EQ(tsplib_error_line("bad4.tsp", "NAME: a\nTYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nWEIRD_KEY: 1\n"), 5);
  // Too few values for DIMENSION: the section's line, refused before anything is allocated.
  EXPECT_EQ(tsplib_error_line("bad5.tsp", "TYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1 1\n"), 4);
  EXPECT_EQ(tsplib_error_line("bad6.tsp", "TYPE: TSP\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n"), 3);
  EXPECT_EQ(tsplib_error_line("bad7.tsp", "TYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: MAN_3D\n"), 3);
  EXPECT_EQ(tsplib_error_line("bad8.tsp", "TYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_SECTION\n1 2 3\n"), 4);
  EXPECT_EQ(tsplib_error_line("bad9.tsp", "TYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n1 2 2\n"), 6);
  EXPECT_EQ(tsplib_error_line("bad10.tsp", "NAME: a\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1 1\n"), 6);
  EXPECT_THROW(read_tsplib(::testing::TempDir() + "/does_not_exist.tsp"), InputError);
}

// Found by fuzz_tsplib: a DIMENSION far beyond the file's data made the reader allocate gigabytes
// before it read a node, and one beyond INT_MAX wrapped around. Now a section is refused when the
// file has fewer values left than DIMENSION needs, and a layout key given twice is refused (a
// larger second DIMENSION would read past the weights already read).
TEST(Tsplib, DimensionBeyondTheFileOrTheIntIsRefusedBeforeAllocating) {
  const std::string coords = "EDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1 1\nEOF\n";
  EXPECT_EQ(tsplib_error_line("huge1.tsp", "TYPE: TSP\nDIMENSION: 2147483647\n" + coords), 4);
  EXPECT_EQ(tsplib_error_line("huge2.tsp", "TYPE: TSP\nDIMENSION: 521474836471\n" + coords), 2);
  const std::string explicit_2x2 = "EDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: FULL_MATRIX\nEDGE_WEIGHT_SECTION\n0 1\n1 0\n";
  EXPECT_EQ(tsplib_error_line("huge3.tsp", "TYPE: ATSP\nDIMENSION: 100000\n" + explicit_2x2), 5);
  EXPECT_EQ(tsplib_error_line("twice.tsp", "TYPE: ATSP\nDIMENSION: 2\n" + explicit_2x2 + "DIMENSION: 5\n"), 8);
  EXPECT_EQ(tsplib_error_line("no_weights.tsp", "TYPE: TSP\nDIMENSION: 2000000000\nEDGE_WEIGHT_TYPE: EXPLICIT\n"), 3);
  EXPECT_EQ(tsplib_error_line("huge_gtsp.gtsp", "TYPE: GTSP\nDIMENSION: 2000000000\nGTSP_SETS: 1\n"
                                                "EDGE_WEIGHT_TYPE: EUC_2D\nGTSP_SET_SECTION\n1 1 2 -1\n"), 5);
  EXPECT_EQ(tsplib_error_line("ok.tsp", "TYPE: ATSP\nDIMENSION: 2\n" + explicit_2x2), -1);
  EXPECT_THROW(read_tsplib_tour(write_temp_file("huge.tour", "TYPE : TOUR\nDIMENSION : 4294967297\nTOUR_SECTION\n1\n-1\n")),
               InputError);
}

TEST(Tsplib, TourFiles) {
  const std::vector<int> tour = read_tsplib_tour(write_temp_file("t.tour", "NAME : t\nTYPE : TOUR\nDIMENSION : 3\nTOUR_SECTION\n2\n3\n1\n-1\nEOF\n"));
  EXPECT_EQ(tour, (std::vector<int>{1, 2, 0}));
  EXPECT_THROW(read_tsplib_tour(write_temp_file("t2.tour", "TYPE : TOUR\nDIMENSION : 3\nTOUR_SECTION\n2\n2\n1\n-1\n")), InputError);
  EXPECT_THROW(read_tsplib_tour(write_temp_file("t3.tour", "TYPE : TOUR\nDIMENSION : 3\nTOUR_SECTION\n2\n1\n-1\n")), InputError);
}

TEST(Tsplib, Berlin52OptimalTourHasLength7542) {
  const TourProblem p = read_tsplib(kTsplibDir + "/berlin52.tsp");
  const std::vector<int> tour = read_tsplib_tour(kTsplibDir + "/berlin52.opt.tour");
  ASSERT_EQ(tour.size(), 52U);
  EXPECT_EQ(closed_length(p, tour), 7542.0);
}

TEST(Tsplib, EveryShippedOptimalTourMatchesOptimaTable) {
  const auto optima = test_support::read_tsplib_optima(kTsplibDir);
  ASSERT_FALSE(optima.empty());
  int checked = 0;
  for (const auto& o : optima) {
    const std::string tour_path = kTsplibDir + "/" + o.name + ".opt.tour";
    if (!std::ifstream(tour_path).good()) continue;
    const TourProblem p = read_tsplib(o.path);
    EXPECT_EQ(p.n_nodes(), o.dimension) << o.name;
    EXPECT_EQ(closed_length(p, read_tsplib_tour(tour_path)), o.optimum) << o.name;
    ++checked;
  }
  EXPECT_GE(checked, 6);
}
