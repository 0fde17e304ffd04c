#pragma once
// The proven optima of tests/data/tsplib (OPTIMA.tsv: name, type, dimension, optimal_length),
// shared by tests/unit/test_tsplib.cpp and bench/bench_tsp.cpp.
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace robotour::test_support {

struct TsplibOptimum {
  std::string name, type;  // type: TSP or ATSP
  int dimension = 0;
  double optimum = 0;
  std::string path;        // the instance file in `dir`
};

// Empty when the table is missing.
inline std::vector<TsplibOptimum> read_tsplib_optima(const std::string& dir) {
  std::vector<TsplibOptimum> out;
  std::ifstream table(dir + "/OPTIMA.tsv");
  std::string line;
  std::getline(table, line);  // header
  while (std::getline(table, line)) {
    std::istringstream row(line);
    TsplibOptimum o;
    if (!(row >> o.name >> o.type >> o.dimension >> o.optimum)) continue;
    o.path = dir + "/" + o.name + (o.type == "ATSP" ? ".atsp" : ".tsp");
    out.push_back(o);
  }
  return out;
}

}  // namespace robotour::test_support
