#pragma once
// TSPLIB95 reader: TSP and ATSP instances (EUC_2D, CEIL_2D, ATT, GEO, and EXPLICIT matrices in
// FULL_MATRIX, UPPER_ROW, LOWER_ROW, UPPER_DIAG_ROW, LOWER_DIAG_ROW), with TSPLIB95's integer
// distance rules, and .tour files; GTSPLIB instances (GTSP_SETS and a GTSP_SET_SECTION, under
// TYPE GTSP, AGTSP, or TSP/ATSP as GLNS distributes them) give a clustered problem (every node in
// exactly one set). CRLF line ends and "SECTION:" headers are read (docs/formats.md, "TSPLIB").
// A malformed file raises InputError naming the line.
#include <optional>
#include <string>
#include <vector>

#include "solvers/tour/planar_metric.hpp"

#include "solvers/tour/tour_problem.hpp"

namespace robotour {

struct TsplibInstance {
  std::string name;
  std::string type;  // "TSP", "ATSP" or "GTSP" (any file with GTSPLIB sets, whatever its TYPE line)
  TourProblem problem;  // cost is empty for a coordinate instance read with TsplibMatrix::skip
  // Coordinate instances (NODE_COORD_SECTION): the coordinates and their metric, so that a large
  // instance can be priced edge by edge instead of through an n² matrix.
  std::vector<double> x, y;
  std::optional<PlanarMetric> metric;
};

// Whether a coordinate instance's n² cost matrix is built while reading (explicit matrices are
// always stored, they come as n² numbers anyway).
enum class TsplibMatrix { build, skip };

TsplibInstance read_tsplib_instance(const std::string& path, TsplibMatrix matrix = TsplibMatrix::build);
// Fills problem.cost from the coordinates (no-op for an explicit instance).
void build_planar_matrix(TsplibInstance& instance);
TourProblem read_tsplib(const std::string& path);

// The TOUR_SECTION of a .tour file as 0-based node indices.
std::vector<int> read_tsplib_tour(const std::string& path);

// TSPLIB95 distance functions on (x, y) coordinates, exposed for tests.
double tsplib_euc_2d(double xi, double yi, double xj, double yj);
double tsplib_ceil_2d(double xi, double yi, double xj, double yj);
double tsplib_att(double xi, double yi, double xj, double yj);
double tsplib_geo(double xi, double yi, double xj, double yj);

}  // namespace robotour
