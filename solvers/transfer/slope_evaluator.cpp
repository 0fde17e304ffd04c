#include "solvers/transfer/slope_evaluator.hpp"

#include <limits>

namespace robotour {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Plane samples of the cheap pre-check before TOPP-RA: a violation seen here is real, and ten
// samples already reject most paths that bulge through the plane.
constexpr int kPrefilterIntervals = 10;
// Samples of the repair objective: fine enough that a path this far inside at every sample
// also passes the certified check between them (see kRepairMargin in the optimisers).
constexpr int kRepairSamples = 100;
}  // namespace

SlopeEvaluator::SlopeEvaluator(const RobotModel& model, const PathGeometry& geometry, int grid, int check_intervals)
    : model_(model), geometry_(geometry), grid_(grid), check_intervals_(check_intervals) {}

void SlopeEvaluator::set_pair(const Vec3& qa, const Vec3& qb) {
  qa_ = qa;
  qb_ = qb;
  evaluations_ = 0;
}

double SlopeEvaluator::time(const Slopes& u) {
  path_grid_.compute(model_, HermitePath(qa_, qb_, u), grid_);
  ++evaluations_;
  const ToppraResult r = toppra_.solve(model_, path_grid_, false);
  return r.ok() ? r.time : kInf;
}

double SlopeEvaluator::value(const Slopes& u, double incumbent) {
  const HermitePath path(qa_, qb_, u);
  if (geometry_.sampled_violation(path, kPrefilterIntervals) > PathGeometry::kTolerance) return kInf;
  const double t = time(u);
  if (!(t < incumbent) || !geometry_.has_obstacles()) return t;
  return certified(u) ? t : kInf;
}

bool SlopeEvaluator::certified(const Slopes& u) const {
  return geometry_.certified_violation(HermitePath(qa_, qb_, u), check_intervals_, nullptr) <= PathGeometry::kTolerance;
}

double SlopeEvaluator::violation(const Slopes& u) const {
  return geometry_.sampled_violation(HermitePath(qa_, qb_, u), kRepairSamples);
}

}  // namespace robotour
