#pragma once
// TSPLIB95 reader: TSP and ATSP instances (EUC_2D, CEIL_2D, ATT, GEO, and EXPLICIT matrices in
// FULL_MATRIX, UPPER_ROW, LOWER_ROW, UPPER_DIAG_ROW, LOWER_DIAG_ROW), with TSPLIB95's integer
// distance rules, and .tour files. A malformed file raises InputError naming the line.
#include <string>
#include <vector>

#include "solvers/tour/tour_problem.hpp"

namespace robotour {

struct TsplibInstance {
  std::string name;
  std::string type;  // "TSP" or "ATSP"
  TourProblem problem;
};

TsplibInstance read_tsplib_instance(const std::string& path);
TourProblem read_tsplib(const std::string& path);

// The TOUR_SECTION of a .tour file as 0-based node indices.
std::vector<int> read_tsplib_tour(const std::string& path);

// TSPLIB95 distance functions on (x, y) coordinates, exposed for tests.
double tsplib_euc_2d(double xi, double yi, double xj, double yj);
double tsplib_ceil_2d(double xi, double yi, double xj, double yj);
double tsplib_att(double xi, double yi, double xj, double yj);
double tsplib_geo(double xi, double yi, double xj, double yj);

}  // namespace robotour
