// TSPLIB95 parsing: "KEY : value" specification lines, then data sections of whitespace-separated
// numbers that may span lines. Every token remembers its line for the error messages. GTSPLIB
// files add GTSP_SETS and a GTSP_SET_SECTION ("set node node … -1" per set).
// Files come in the dialects of the collections that distribute them (docs/formats.md, "TSPLIB"):
// CRLF line ends, a UTF-8 byte-order mark, a section name followed by ':' ("GTSP_SET_SECTION:"),
// and GTSPLIB sets under TYPE TSP or ATSP (GLNS's "TYPE: TSP (M.~Hofmeister)"); GTSP_SETS makes
// any of them a clustered problem.
#include "io/tsplib.hpp"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unordered_set>
#include <vector>

#include "io/input_error.hpp"
#include "solvers/tour/planar_metric.hpp"

namespace robotour {

namespace {

// Some editors on Windows start a text file with this mark; it is not part of the first keyword.
const std::string kUtf8Bom = "\xEF\xBB\xBF";

struct Token {
  std::string text;
  int line;
};

// The file as a token stream; specification lines are split at the first ':' so "KEY:" and
// "KEY :" read alike.
class TokenStream {
 public:
  explicit TokenStream(const std::string& path) : path_(path) {
    std::ifstream in(path);
    if (!in) throw InputError(path, "", "cannot open the file");
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
      ++number;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (number == 1 && line.rfind(kUtf8Bom, 0) == 0) line.erase(0, kUtf8Bom.size());
      const auto colon = line.find(':');
      if (colon != std::string::npos) {
        // "KEY : value": the key, a ':' token, the value (which may contain spaces, e.g. COMMENT).
        tokens_.push_back({trim(line.substr(0, colon)), number});
        tokens_.push_back({":", number});
        tokens_.push_back({trim(line.substr(colon + 1)), number});
        continue;
      }
      std::istringstream words(line);
      std::string w;
      while (words >> w) tokens_.push_back({w, number});
    }
    last_line_ = number;
  }
  bool done() const { return next_ >= tokens_.size(); }
  const Token& peek(const std::string& expected) const {
    if (done()) fail(last_line_, "unexpected end of file, expected " + expected);
    return tokens_[next_];
  }
  Token take(const std::string& expected) {
    if (done()) fail(last_line_, "unexpected end of file, expected " + expected);
    return tokens_[next_++];
  }
  double number(const std::string& expected) {
    const Token t = take(expected);
    char* end = nullptr;
    const double v = std::strtod(t.text.c_str(), &end);
    if (t.text.empty() || *end != '\0' || !std::isfinite(v)) fail(t.line, "expected " + expected + ", found '" + t.text + "'");
    return v;
  }
  int integer(const std::string& expected) {
    const Token t = take(expected);
    char* end = nullptr;
    const long v = std::strtol(t.text.c_str(), &end, 10);
    if (t.text.empty() || *end != '\0') fail(t.line, "expected " + expected + ", found '" + t.text + "'");
    return static_cast<int>(v);
  }
  [[noreturn]] void fail(int line, const std::string& what) const { throw InputError(path_, "line " + std::to_string(line), what); }
  // A section name may carry a ':' on its own line ("GTSP_SET_SECTION:", as GLNS and GLKH write
  // it): the colon is skipped, anything after it is refused, the data start on the next line.
  void skip_section_colon(const Token& section) {
    if (done() || tokens_[next_].text != ":" || tokens_[next_].line != section.line) return;
    ++next_;
    const Token value = take("a value");
    if (!value.text.empty())
      fail(section.line, "expected nothing after '" + section.text + ":' (the section's data start on the next line), found '" +
                             value.text + "'");
  }
  int last_line() const { return last_line_; }
  // A section of `count` values is refused before anything is allocated for it when the file
  // has fewer tokens left: memory stays proportional to the file, whatever DIMENSION claims
  // (fuzz_tsplib: DIMENSION 2147483647 over a few lines asked for gigabytes).
  void need_tokens(int line, long long count, const std::string& section) const {
    const auto left = static_cast<long long>(tokens_.size() - next_);
    if (count > left)
      fail(line, section + " needs " + std::to_string(count) + " values for this DIMENSION, the file has only " +
                     std::to_string(left) + " more");
  }
  // DIMENSION and GTSP_SETS: 1..INT_MAX (a larger value used to wrap around in the int).
  int positive_int(const Token& key, const Token& value) const {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(value.text.c_str(), &end, 10);
    if (value.text.empty() || *end != '\0' || v < 1 || v > INT_MAX || errno == ERANGE)
      fail(key.line, key.text + " must be a positive integer up to " + std::to_string(INT_MAX) + ", found '" + value.text + "'");
    return static_cast<int>(v);
  }

 private:
  static std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t");
    return s.substr(b, e - b + 1);
  }
  std::string path_;
  std::vector<Token> tokens_;
  std::size_t next_ = 0;
  int last_line_ = 0;
};

}  // namespace

double tsplib_euc_2d(double xi, double yi, double xj, double yj) { return planar_distance(PlanarMetric::euc_2d, xi, yi, xj, yj); }
double tsplib_ceil_2d(double xi, double yi, double xj, double yj) { return planar_distance(PlanarMetric::ceil_2d, xi, yi, xj, yj); }
double tsplib_att(double xi, double yi, double xj, double yj) { return planar_distance(PlanarMetric::att, xi, yi, xj, yj); }
double tsplib_geo(double xi, double yi, double xj, double yj) { return planar_distance(PlanarMetric::geo, xi, yi, xj, yj); }

void build_planar_matrix(TsplibInstance& inst) {
  if (!inst.metric) return;
  const int n = static_cast<int>(inst.x.size());
  Eigen::MatrixXd& c = inst.problem.cost;
  c = Eigen::MatrixXd::Zero(n, n);
  const auto& x = inst.x;
  const auto& y = inst.y;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j)
        c(i, j) = planar_distance(*inst.metric, x[static_cast<std::size_t>(i)], y[static_cast<std::size_t>(i)],
                                  x[static_cast<std::size_t>(j)], y[static_cast<std::size_t>(j)]);
}

TsplibInstance read_tsplib_instance(const std::string& path, TsplibMatrix matrix) {
  TokenStream ts(path);
  TsplibInstance inst;
  int dimension = -1;
  std::string weight_type, weight_format;
  int weight_type_line = 0;
  std::vector<double> x, y;
  std::vector<double> weights;
  int n_sets = -1;
  std::vector<int> set_of;  // node → 0-based set (GTSP)
  int set_section_line = 0;
  int n_sets_line = 0;
  const auto need_dimension = [&](int line) {
    if (dimension <= 0) ts.fail(line, "DIMENSION must come before the data sections");
  };
  // The keys that fix the data sections' layout: a second value would no longer match the data
  // already read (a later, larger DIMENSION read past the weights).
  std::unordered_set<std::string> layout_keys_seen;
  while (!ts.done()) {
    const Token key = ts.take("a keyword");
    if (key.text == "EOF") break;
    if (key.text == "NODE_COORD_SECTION") {
      ts.skip_section_colon(key);
      need_dimension(key.line);
      ts.need_tokens(key.line, 3LL * dimension, "NODE_COORD_SECTION");
      x.assign(static_cast<std::size_t>(dimension), 0.0);
      y.assign(static_cast<std::size_t>(dimension), 0.0);
      std::vector<char> seen(static_cast<std::size_t>(dimension), 0);
      for (int i = 0; i < dimension; ++i) {
        const Token id_token = ts.peek("a node number");
        const int id = ts.integer("a node number");
        if (id < 1 || id > dimension || seen[static_cast<std::size_t>(id - 1)])
          ts.fail(id_token.line, "expected a new node number in 1.." + std::to_string(dimension) + ", found " + std::to_string(id));
        seen[static_cast<std::size_t>(id - 1)] = 1;
        x[static_cast<std::size_t>(id - 1)] = ts.number("an x coordinate");
        y[static_cast<std::size_t>(id - 1)] = ts.number("a y coordinate");
      }
      continue;
    }
    if (key.text == "EDGE_WEIGHT_SECTION") {
      ts.skip_section_colon(key);
      need_dimension(key.line);
      const long long n = dimension;
      long long count = 0;
      if (weight_format == "FULL_MATRIX") count = n * n;
      else if (weight_format == "UPPER_ROW" || weight_format == "LOWER_ROW") count = n * (n - 1) / 2;
      else if (weight_format == "UPPER_DIAG_ROW" || weight_format == "LOWER_DIAG_ROW") count = n * (n + 1) / 2;
      else ts.fail(key.line, "EDGE_WEIGHT_FORMAT must be FULL_MATRIX, UPPER_ROW, LOWER_ROW, UPPER_DIAG_ROW or LOWER_DIAG_ROW before EDGE_WEIGHT_SECTION");
      ts.need_tokens(key.line, count, "EDGE_WEIGHT_SECTION");
      weights.resize(static_cast<std::size_t>(count));
      for (auto& w : weights) w = ts.number("an edge weight");
      continue;
    }
    if (key.text == "GTSP_SET_SECTION") {
      ts.skip_section_colon(key);
      need_dimension(key.line);
      if (n_sets <= 0) ts.fail(key.line, "GTSP_SETS must come before GTSP_SET_SECTION");
      if (n_sets > dimension)
        ts.fail(key.line, "GTSP_SETS " + std::to_string(n_sets) + " exceeds DIMENSION " + std::to_string(dimension));
      set_section_line = key.line;
      ts.need_tokens(key.line, dimension, "GTSP_SET_SECTION");  // every node is in a set
      set_of.assign(static_cast<std::size_t>(dimension), -1);
      std::vector<char> set_seen(static_cast<std::size_t>(n_sets), 0);
      for (int s = 0; s < n_sets; ++s) {
        const Token set_token = ts.peek("a set number");
        const int id = ts.integer("a set number");
        if (id < 1 || id > n_sets || set_seen[static_cast<std::size_t>(id - 1)])
          ts.fail(set_token.line, "expected a new set number in 1.." + std::to_string(n_sets) + ", found " + std::to_string(id));
        set_seen[static_cast<std::size_t>(id - 1)] = 1;
        int members = 0;
        while (true) {
          const Token node_token = ts.peek("a node number or -1");
          const int node = ts.integer("a node number or -1");
          if (node == -1) break;
          if (node < 1 || node > dimension)
            ts.fail(node_token.line, "node number " + std::to_string(node) + " out of range 1.." + std::to_string(dimension));
          int& owner = set_of[static_cast<std::size_t>(node - 1)];
          if (owner >= 0)
            ts.fail(node_token.line, "node " + std::to_string(node) + " is already in set " + std::to_string(owner + 1));
          owner = id - 1;
          ++members;
        }
        if (members == 0) ts.fail(set_token.line, "set " + std::to_string(id) + " has no node");
      }
      continue;
    }
    if (key.text == "DISPLAY_DATA_SECTION") {
      ts.skip_section_colon(key);
      need_dimension(key.line);
      for (int i = 0; i < dimension; ++i) {
        ts.integer("a node number");
        ts.number("an x coordinate");
        ts.number("a y coordinate");
      }
      continue;
    }
    const Token colon = ts.take("':'");
    if (colon.text != ":") ts.fail(key.line, "expected 'KEYWORD : value' or a section name, found '" + key.text + "'");
    const Token value = ts.take("a value");
    if ((key.text == "TYPE" || key.text == "DIMENSION" || key.text == "EDGE_WEIGHT_TYPE" ||
         key.text == "EDGE_WEIGHT_FORMAT" || key.text == "GTSP_SETS") &&
        !layout_keys_seen.insert(key.text).second)
      ts.fail(key.line, key.text + " is given twice");
    if (key.text == "NAME") inst.name = value.text;
    else if (key.text == "TYPE") {
      // GTSPLIB writes e.g. "GTSP (M.~Hofmeister)": the first word is the type. AGTSP is GLKH's
      // name for an asymmetric GTSPLIB instance.
      const std::string word = value.text.substr(0, value.text.find_first_of(" \t"));
      if (word != "TSP" && word != "ATSP" && word != "GTSP" && word != "AGTSP")
        ts.fail(key.line, "TYPE must be TSP, ATSP, GTSP or AGTSP, found '" + value.text + "'");
      inst.type = word;
    } else if (key.text == "DIMENSION") {
      dimension = ts.positive_int(key, value);
    } else if (key.text == "EDGE_WEIGHT_TYPE") {
      if (value.text != "EUC_2D" && value.text != "CEIL_2D" && value.text != "ATT" && value.text != "GEO" && value.text != "EXPLICIT")
        ts.fail(key.line, "EDGE_WEIGHT_TYPE must be EUC_2D, CEIL_2D, ATT, GEO or EXPLICIT, found '" + value.text + "'");
      weight_type = value.text;
      weight_type_line = key.line;
    } else if (key.text == "GTSP_SETS") {
      n_sets = ts.positive_int(key, value);
      n_sets_line = key.line;
    } else if (key.text == "EDGE_WEIGHT_FORMAT") {
      weight_format = value.text;
    } else if (key.text == "COMMENT" || key.text == "NODE_COORD_TYPE" || key.text == "DISPLAY_DATA_TYPE") {
      // Informational only.
    } else {
      ts.fail(key.line, "unknown keyword '" + key.text + "'");
    }
  }
  const int end_line = ts.last_line();
  if (inst.type.empty()) ts.fail(end_line, "missing TYPE (TSP, ATSP, GTSP or AGTSP)");
  if (dimension <= 0) ts.fail(end_line, "missing DIMENSION");
  // The sets make a clustered problem whatever TYPE says: GLNS distributes GTSPLIB instances as
  // "TYPE: TSP" with a GTSP_SETS line. (A GTSP_SET_SECTION without GTSP_SETS failed at its line.)
  if (inst.type == "GTSP" || inst.type == "AGTSP" || n_sets > 0) {
    if (n_sets <= 0) ts.fail(end_line, "missing GTSP_SETS for TYPE " + inst.type);
    if (set_of.empty())
      ts.fail(end_line, "missing GTSP_SET_SECTION for the " + std::to_string(n_sets) + " GTSP_SETS of line " +
                            std::to_string(n_sets_line));
    for (int v = 0; v < dimension; ++v)
      if (set_of[static_cast<std::size_t>(v)] < 0)
        ts.fail(set_section_line, "node " + std::to_string(v + 1) + " is in no set of GTSP_SET_SECTION");
    inst.problem.cluster = set_of;
    inst.type = "GTSP";
  }
  if (weight_type.empty()) ts.fail(end_line, "missing EDGE_WEIGHT_TYPE");
  const int n = dimension;
  if (weight_type == "EXPLICIT") {
    if (weights.empty()) ts.fail(end_line, "missing EDGE_WEIGHT_SECTION for EDGE_WEIGHT_TYPE EXPLICIT");
    Eigen::MatrixXd& c = inst.problem.cost;
    c = Eigen::MatrixXd::Zero(n, n);
    std::size_t k = 0;
    const auto set = [&](int i, int j) {
      const double w = weights[k++];
      if (i == j) return;
      c(i, j) = w;
      if (weight_format != "FULL_MATRIX") c(j, i) = w;
    };
    if (weight_format == "FULL_MATRIX") {
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) set(i, j);
    } else if (weight_format == "UPPER_ROW") {
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) set(i, j);
    } else if (weight_format == "LOWER_ROW") {
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < i; ++j) set(i, j);
    } else if (weight_format == "UPPER_DIAG_ROW") {
      for (int i = 0; i < n; ++i)
        for (int j = i; j < n; ++j) set(i, j);
    } else {
      for (int i = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j) set(i, j);
    }
  } else {
    if (x.empty()) ts.fail(weight_type_line, "EDGE_WEIGHT_TYPE " + weight_type + " needs a NODE_COORD_SECTION");
    inst.metric = weight_type == "CEIL_2D" ? PlanarMetric::ceil_2d
                  : weight_type == "ATT"   ? PlanarMetric::att
                  : weight_type == "GEO"   ? PlanarMetric::geo
                                           : PlanarMetric::euc_2d;
    inst.x = std::move(x);
    inst.y = std::move(y);
    if (matrix == TsplibMatrix::build) build_planar_matrix(inst);
  }
  return inst;
}

TourProblem read_tsplib(const std::string& path) { return read_tsplib_instance(path).problem; }

std::vector<int> read_tsplib_tour(const std::string& path) {
  TokenStream ts(path);
  int dimension = -1;
  while (!ts.done()) {
    const Token key = ts.take("a keyword");
    if (key.text == "EOF") break;
    if (key.text == "TOUR_SECTION") {
      ts.skip_section_colon(key);
      std::vector<int> tour;
      // A set, not a vector indexed by node: without DIMENSION a node number near INT_MAX would
      // make the vector gigabytes long (fuzz_tsplib).
      std::unordered_set<int> seen;
      while (true) {
        const Token t = ts.peek("a node number or -1");
        const int id = ts.integer("a node number or -1");
        if (id == -1) break;
        if (id < 1 || (dimension > 0 && id > dimension)) ts.fail(t.line, "node number " + std::to_string(id) + " out of range");
        if (!seen.insert(id).second) ts.fail(t.line, "node " + std::to_string(id) + " appears twice");
        tour.push_back(id - 1);
      }
      if (dimension > 0 && static_cast<int>(tour.size()) != dimension)
        ts.fail(ts.last_line(), "tour has " + std::to_string(tour.size()) + " nodes, DIMENSION says " + std::to_string(dimension));
      return tour;
    }
    const Token colon = ts.take("':'");
    if (colon.text != ":") ts.fail(key.line, "expected 'KEYWORD : value' or TOUR_SECTION, found '" + key.text + "'");
    const Token value = ts.take("a value");
    if (key.text == "DIMENSION") {
      dimension = ts.positive_int(key, value);
    } else if (key.text == "TYPE" && value.text != "TOUR") {
      ts.fail(key.line, "TYPE must be TOUR, found '" + value.text + "'");
    }
  }
  ts.fail(ts.last_line(), "missing TOUR_SECTION");
}

}  // namespace robotour
