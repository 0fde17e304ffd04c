// GTSPLIB instances: the reader's sets and its errors (each naming the line), the shipped
// instances' shape, the clustered GA on small generated GTSPLIB files against Held–Karp, and the
// collections' dialects (CRLF, "SECTION:", sets under TYPE TSP) through the reader and the CLI.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "io/input_error.hpp"
#include "io/tsplib.hpp"
#include "solvers/tour/ga/ga.hpp"
#include "solvers/tour/held_karp.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/tsplib_error_line.hpp"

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
  // GTSP without sets, sets before GTSP_SETS, more sets than nodes.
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

// The dialects of the collections: tests/data/gtsplib/dialects/README.md, docs/formats.md "TSPLIB".

namespace {

const std::string kDialectDir = kGtsplibDir + "/dialects";

struct DialectFile {
  std::string name;
  int nodes, sets;
  double optimum;  // enumerated: every choice of one node per set, every order
};

const DialectFile kDialects[] = {
    {"glns_tsp_type.gtsp", 7, 3, 35},
    {"crlf_euc2d.gtsp", 8, 4, 146},
    {"agtsp_asymmetric.gtsp", 6, 3, 40},
};

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

// The same instance in the reader's classic GTSPLIB form: LF line ends, TYPE : GTSP, section names
// without ':'. Only the dialect's spelling changes, never a number.
std::string classic_form(std::string text) {
  replace_all(text, "\r\n", "\n");
  replace_all(text, "SECTION :\n", "SECTION\n");
  replace_all(text, "SECTION:\n", "SECTION\n");
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) out += (line.rfind("TYPE", 0) == 0 ? std::string("TYPE : GTSP") : line) + "\n";
  return out;
}

}  // namespace

TEST(GtsplibDialects, FilesKeepTheirDialect) {
  // Guards against a checkout that normalised the files (tests/data/gtsplib/dialects/.gitattributes).
  EXPECT_NE(file_text(kDialectDir + "/crlf_euc2d.gtsp").find("\r\n"), std::string::npos);
  EXPECT_NE(file_text(kDialectDir + "/glns_tsp_type.gtsp").find("TYPE: TSP"), std::string::npos);
  EXPECT_NE(file_text(kDialectDir + "/glns_tsp_type.gtsp").find("GTSP_SET_SECTION:\n"), std::string::npos);
  EXPECT_NE(file_text(kDialectDir + "/agtsp_asymmetric.gtsp").find("GTSP_SET_SECTION :\n"), std::string::npos);
}

TEST(GtsplibDialects, EachReadsAsItsClassicForm) {
  for (const DialectFile& d : kDialects) {
    SCOPED_TRACE(d.name);
    const TsplibInstance dialect = read_tsplib_instance(kDialectDir + "/" + d.name);
    const TsplibInstance classic = read_tsplib_instance(write_temp_file("classic.gtsp", classic_form(file_text(kDialectDir + "/" + d.name))));
    EXPECT_EQ(dialect.type, "GTSP");
    EXPECT_EQ(dialect.problem.n_nodes(), d.nodes);
    EXPECT_EQ(dialect.problem.n_clusters(), d.sets);
    EXPECT_EQ(dialect.problem.cluster, classic.problem.cluster);
    EXPECT_TRUE(dialect.problem.cost == classic.problem.cost);
  }
  // Spot values against the files themselves.
  const TsplibInstance glns = read_tsplib_instance(kDialectDir + "/glns_tsp_type.gtsp");
  EXPECT_EQ(glns.name, "glns7");
  EXPECT_EQ(glns.problem.cluster, (std::vector<int>{0, 1, 2, 0, 1, 2, 1}));
  EXPECT_EQ(glns.problem.cost(0, 6), 53.0);  // UPPER_DIAG_ROW: row 1 is 0 10 30 43 26 26 53
  EXPECT_EQ(glns.problem.cost(6, 0), 53.0);
  const TsplibInstance crlf = read_tsplib_instance(kDialectDir + "/crlf_euc2d.gtsp");
  EXPECT_EQ(crlf.name, "crlf8");  // no '\r' left in a value
  EXPECT_EQ(crlf.problem.cost(0, 1), tsplib_euc_2d(59, 99, 31, 83));
  const TsplibInstance agtsp = read_tsplib_instance(kDialectDir + "/agtsp_asymmetric.gtsp");
  EXPECT_EQ(agtsp.problem.cost(0, 1), 18.0);
  EXPECT_EQ(agtsp.problem.cost(1, 0), 15.0);
  EXPECT_EQ(agtsp.problem.cost(0, 0), 0.0);  // the 9999 diagonal is ignored
}

TEST(GtsplibDialects, HeldKarpAgreesWithTheEnumeratedOptimum) {
  for (const DialectFile& d : kDialects)
    EXPECT_EQ(held_karp(read_tsplib(kDialectDir + "/" + d.name)).cost, d.optimum) << d.name;
}

TEST(GtsplibDialects, RobotourTspSolvesEachFile) {
  for (const DialectFile& d : kDialects) {
    SCOPED_TRACE(d.name);
    const auto run = test_support::run_robotour("tsp " + kDialectDir + "/" + d.name + " --seed 3 --threads 1 --json", 120);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const nlohmann::json j = nlohmann::json::parse(run.output);
    EXPECT_EQ(j["type"], "GTSP");
    EXPECT_EQ(j["dimension"], d.nodes);
    EXPECT_EQ(j["sets"], d.sets);
    EXPECT_EQ(j["length"].get<double>(), d.optimum);
    EXPECT_EQ(j["tour"].size(), static_cast<std::size_t>(d.sets));
  }
  // Sets make the instance clustered, so the sparse (plain TSP) mode refuses it.
  const auto sparse = test_support::run_robotour("tsp " + kDialectDir + "/crlf_euc2d.gtsp --mode sparse", 60);
  EXPECT_EQ(sparse.exit_code, 2) << sparse.output;
  EXPECT_NE(sparse.output.find("GTSP sets"), std::string::npos) << sparse.output;
}

TEST(GtsplibDialects, BrokenDialectFilesNameTheLine) {
  const std::string glns = "NAME: g\nTYPE: TSP\nDIMENSION: 4\nGTSP_SETS: 2\nEDGE_WEIGHT_TYPE: EUC_2D\n"
                           "NODE_COORD_SECTION:\n1 0 0\n2 1 0\n3 5 5\n4 6 6\n";  // lines 1–10
  EXPECT_EQ(tsplib_error_line("d0.gtsp", glns + "GTSP_SET_SECTION:\n1 1 3 -1\n2 2 4 -1\nEOF\n"), -1);
  // Data on the section's own line (the Set Orienteering layout "GTSP_SET_SECTION: set_id …").
  EXPECT_EQ(tsplib_error_line("d1.gtsp", glns + "GTSP_SET_SECTION: 1 1 3 -1\n2 2 4 -1\n"), 11);
  // TYPE: TSP with GTSP_SETS but no set section: the end of the file, naming the GTSP_SETS line.
  EXPECT_EQ(tsplib_error_line("d2.gtsp", glns + "EOF\n"), 11);
  try {
    read_tsplib(write_temp_file("d2.gtsp", glns + "EOF\n"));
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("GTSP_SETS of line 4"), std::string::npos) << e.what();
  }
  // CRLF line ends count lines like LF ones; a byte-order mark is not part of the first keyword.
  std::string crlf = glns + "GTSP_SET_SECTION:\n1 1 3 -1\n2 2 9 -1\n";
  replace_all(crlf, "\n", "\r\n");
  EXPECT_EQ(tsplib_error_line("d3.gtsp", crlf), 13);
  EXPECT_EQ(tsplib_error_line("d4.gtsp", "\xEF\xBB\xBF" + glns + "GTSP_SET_SECTION:\n1 1 3 -1\n2 2 4 -1\nEOF\n"), -1);
  // TSP sets keep the set checks: a node in two sets.
  EXPECT_EQ(tsplib_error_line("d5.gtsp", glns + "GTSP_SET_SECTION:\n1 1 3 -1\n2 2 3 4 -1\n"), 13);
  // Through the command: exit 2 and the file and line in the message.
  const std::string bad = write_temp_file("d1.gtsp", glns + "GTSP_SET_SECTION: 1 1 3 -1\n2 2 4 -1\n");
  const auto run = test_support::run_robotour("tsp " + bad, 60);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("d1.gtsp"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("line 11"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("expected nothing after 'GTSP_SET_SECTION:'"), std::string::npos) << run.output;
}
