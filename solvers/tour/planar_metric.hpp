#pragma once
// TSPLIB95's distance functions on (x, y) coordinates (EUC_2D, CEIL_2D, ATT, GEO) with their
// integer rounding rules. They live in the solvers so that the sparse sequencer can price an edge
// from the coordinates instead of storing an n² matrix; io/tsplib reads files with the same code.
#include <cmath>

namespace robotour {

enum class PlanarMetric { euc_2d, ceil_2d, att, geo };

// The metrics other than EUC_2D (out of line).
double planar_distance_other(PlanarMetric metric, double xi, double yi, double xj, double yj);

// EUC_2D inline: the sparse sequencer prices every edge it looks at through this call. sqrt of
// the exact sum rather than hypot: as exact for TSPLIB's coordinates and several times faster.
inline double planar_distance(PlanarMetric metric, double xi, double yi, double xj, double yj) {
  if (metric == PlanarMetric::euc_2d) {
    const double dx = xi - xj, dy = yi - yj;
    return std::floor(std::sqrt(dx * dx + dy * dy) + 0.5);
  }
  return planar_distance_other(metric, xi, yi, xj, yj);
}

// True when the metric is a non-decreasing function of the Euclidean distance of the coordinates,
// so that the K Euclidean nearest points are the K nearest under the metric (up to ties).
bool monotone_in_euclidean(PlanarMetric metric);

}  // namespace robotour
