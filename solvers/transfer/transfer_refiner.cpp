#include "solvers/transfer/transfer_refiner.hpp"

#include <cmath>
#include <stdexcept>

#include "solvers/path/hermite_path.hpp"

namespace robotour {

TransferRefiner::TransferRefiner(const RobotModel& model, std::vector<PlaneObstacle> obstacles,
                                 const TransferSettings& settings, int refine_grid,
                                 std::shared_ptr<const CollisionModel> collision)
    : model_(model),
      geometry_(model_, std::move(obstacles), std::move(collision)),
      settings_(settings),
      refine_grid_(refine_grid),
      verifier_(model_, geometry_, refine_grid, settings.check_factor) {
  if (refine_grid <= settings.grid) throw std::invalid_argument("the refined grid must be finer than transfer.grid");
}

RefinedTransfer TransferRefiner::refine(const JointVec& qa, const JointVec& qb, const TransferResult& r) {
  RefinedTransfer out{r, settings_.grid, false};
  // A detour keeps its time: each of its legs would need its own law, and such pairs are rare.
  if (r.status == TransferStatus::degenerate || !is_feasible(r.status) || !std::isfinite(r.time) || r.has_detour())
    return out;
  // The solve certified this path's geometry on a check grid at least as fine as the one the
  // certificate needs (its bound holds between any samples), so only the time law is redone.
  const VerifiedProfile v = verifier_.verify(HermitePath(qa, qb, r.slopes), Verifier::Geometry::certified, r.time);
  if (!v.feasible || !(v.time < r.time)) return out;
  out.result.time = v.time;
  out.result.alpha = v.alpha;
  out.result.max_torque_ratio = v.max_torque_ratio;
  out.result.max_velocity_ratio = v.max_velocity_ratio;
  out.grid = refine_grid_;
  out.refined = true;
  return out;
}

TransferSettings settings_of(const RefinedTransfer& t, const TransferSettings& settings) {
  TransferSettings s = settings;
  s.grid = t.grid;
  return s;
}

}  // namespace robotour
