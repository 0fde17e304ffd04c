#include "solvers/robot/lane_math.hpp"

// See lane_math.hpp: GCC reports the by-value Pack ABI at the end of the file.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace robotour::lanes {

ROBOTOUR_LANE_KERNEL void sincos_array(const double* x, double* s, double* c, int count) {
  for (int k = 0; k < count; k += kLanes) {
    Pack vs, vc;
    sincos(load(x + k), vs, vc);
    store(s + k, vs);
    store(c + k, vc);
  }
}

}  // namespace robotour::lanes
