#include "solvers/path/path_grid.hpp"

#include <stdexcept>

#include "solvers/robot/dynamics.hpp"

namespace robotour {

void PathGrid::compute(const RobotModel& model, const HermitePath& path, int intervals) {
  if (intervals < 1) throw std::invalid_argument("path grid needs at least one interval");
  if (points_.size() < static_cast<std::size_t>(intervals) + 1) points_.resize(intervals + 1);
  intervals_ = intervals;
  const double ds = 1.0 / intervals;
  for (int k = 0; k <= intervals; ++k) {
    Vec3 q, dq, ddq;
    path.evaluate(k * ds, q, dq, ddq);
    const PathDynamicsPoint p = path_dynamics(model, q, dq, ddq);
    PathPoint& out = points_[k];
    out.dq = dq;
    out.m = p.m;
    out.c = p.c;
    out.v = p.v;
    out.g = p.g;
  }
}

}  // namespace robotour
