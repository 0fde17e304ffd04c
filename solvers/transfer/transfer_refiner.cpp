#include "solvers/transfer/transfer_refiner.hpp"

#include <cmath>
#include <stdexcept>

#include "solvers/path/hermite_path.hpp"
#include "solvers/transfer/start_slopes.hpp"

namespace robotour {

namespace {
int checked_knots(int interior_knots, int refine_grid, int dof) {
  const int most = HermitePath::max_interior_knots(dof);
  if (interior_knots < 0 || interior_knots > most)
    throw std::invalid_argument("the refined path's interior knots must be 0.." + std::to_string(most));
  if (refine_grid % (interior_knots + 1) != 0)
    throw std::invalid_argument("the refined grid must be a multiple of the refined path's interior knots + 1");
  return interior_knots;
}

// The families the richer path runs: k alone, or the nested uniform chain that ends at k (k + 1
// halved while it stays even: 7 → 3 → 1), coarsest first.
std::vector<int> families(int k, bool continuation) {
  std::vector<int> out = {k};
  while (continuation && (out.front() + 1) % 2 == 0 && out.front() > 1) out.insert(out.begin(), (out.front() + 1) / 2 - 1);
  return out;
}

// A coarser family's grid under `family_grids`: the refine grid's intervals per knot span, kept
// for fewer spans (k = 1 and 3 under k = 7 on 200: 50 and 100). T* of a family with few knots
// gains little from the finer grid, and its run only has to lead the next family into its basin;
// the last family, on the refine grid, decides the time.
int family_grid(int refine_grid, int k, int last) { return refine_grid / (last + 1) * (k + 1); }
}  // namespace

TransferRefiner::TransferRefiner(const RobotModel& model, std::vector<PlaneObstacle> obstacles,
                                 const TransferSettings& settings, int refine_grid,
                                 std::shared_ptr<const CollisionModel> collision, int interior_knots, int restarts,
                                 bool continuation, double tolerance, bool family_grids)
    : model_(model),
      geometry_(model_, std::move(obstacles), std::move(collision)),
      settings_(settings),
      refine_grid_(refine_grid),
      interior_knots_(checked_knots(interior_knots, refine_grid, model.dof())),
      restarts_(restarts),
      families_(families(interior_knots_, continuation)),
      tolerance_(tolerance > 0.0 ? tolerance : settings.tolerance),
      family_grids_(family_grids),
      rich_(interior_knots_ > 0 && !geometry_.has_collision()),
      verifier_(model_, geometry_, refine_grid, settings.check_factor),
      evaluator_(model_, geometry_, refine_grid, refine_grid * settings.check_factor),
      optimizer_() {
  if (refine_grid <= settings.grid) throw std::invalid_argument("the refined grid must be finer than transfer.grid");
  if (restarts < 0) throw std::invalid_argument("the refined path's restarts must not be negative");
  if (tolerance < 0.0) throw std::invalid_argument("the refined path's tolerance must not be negative");
  if (family_grids_ && rich_)
    for (std::size_t family = 0; family + 1 < families_.size(); ++family)
      family_evaluators_.push_back(std::make_unique<SlopeEvaluator>(
          model_, geometry_, family_grid(refine_grid, families_[family], interior_knots_),
          refine_grid * settings.check_factor));
}

RefinedTransfer TransferRefiner::refine(const JointVec& qa, const JointVec& qb, const TransferResult& r) {
  RefinedTransfer out{r, settings_.grid, false};
  // A detour keeps its time: each of its legs would need its own law, and such pairs are rare.
  if (r.status == TransferStatus::degenerate || !is_feasible(r.status) || !std::isfinite(r.time) || r.has_detour())
    return out;
  // The solve certified this path's geometry on a check grid at least as fine as the one the
  // certificate needs (its bound holds between any samples), so only the time law is redone.
  const VerifiedProfile v = verifier_.verify(HermitePath(qa, qb, r.slopes), Verifier::Geometry::certified, r.time);
  if (v.feasible && v.time < r.time) {
    out.result.time = v.time;
    out.result.alpha = v.alpha;
    out.result.max_torque_ratio = v.max_torque_ratio;
    out.result.max_velocity_ratio = v.max_velocity_ratio;
    out.grid = refine_grid_;
    out.refined = true;
  }
  if (!rich_) return out;
  // The richer optimisation runs in the canonical direction, as the verifier does, so that a model
  // without friction gets the same path (reversed) and the same time both ways.
  const int dof = model_.dof();
  const bool reverse = verifier_.symmetric() && !is_canonical_direction(qa, qb);
  Slopes u;
  const VerifiedProfile rich = reverse ? rich_path(qb, qa, HermitePath::reversed_slopes(r.slopes), out.result.time, u)
                                       : rich_path(qa, qb, r.slopes, out.result.time, u);
  if (!rich.feasible) return out;
  if (reverse) u = HermitePath::reversed_parameters(u, dof);
  const HermitePath path(qa, qb, u);
  out.result.slopes = u;
  out.result.time = rich.time;
  out.result.alpha = rich.alpha;
  out.result.max_torque_ratio = rich.max_torque_ratio;
  out.result.max_velocity_ratio = rich.max_velocity_ratio;
  out.result.path_length = tip_path_length(model_, path);
  out.result.angular_travel = path.angular_travel();
  out.grid = refine_grid_;
  out.refined = true;
  out.interior_knots = HermitePath::interior_knots_of(static_cast<int>(u.size()), dof);
  return out;
}

VerifiedProfile TransferRefiner::rich_path(const JointVec& qa, const JointVec& qb, const Slopes& slopes,
                                           double incumbent, Slopes& u) {
  evaluator_.set_pair(qa, qb);
  OptimizerLimits limits;
  limits.max_iterations = settings_.max_iterations;
  limits.tolerance = tolerance_;
  VerifiedProfile best;  // not feasible until a run's point verifies faster than the incumbent
  Slopes from = HermitePath::with_interior_knots(slopes, families_.front());
  for (std::size_t family = 0; family < families_.size(); ++family) {
    if (family > 0) from = HermitePath::with_knots(HermitePath(qa, qb, from), families_[family]);
    // The end slopes keep the solve's box; the offsets get the same half-width (the scale of the
    // move), which also scales them for the optimiser.
    limits.half_width = Slopes::Constant(from.size(), StartSlopes::box_half_widths(qa, qb)[0]);
    // With `family_grids`, a coarser family runs once, at the solve's tolerance, on its own grid
    // (family_grid); the last family takes the refine grid, the restarts and `tolerance`.
    const bool last = family + 1 == families_.size();
    const bool light = family_grids_ && !last;
    SlopeEvaluator& evaluator = light ? *family_evaluators_[family] : evaluator_;
    if (light) evaluator.set_pair(qa, qb);
    limits.tolerance = light ? settings_.tolerance : tolerance_;
    double last_value = 0.0;
    for (int attempt = 0; attempt <= (light ? 0 : restarts_); ++attempt) {
      const OptimizerRun run = optimizer_.run(evaluator, from, limits);
      if (!run.found || (attempt > 0 && !(run.value < last_value))) break;
      // The run's point passed the certified check on the fine check grid (SlopeEvaluator::certified).
      const double bound = best.feasible ? best.time : incumbent;
      const VerifiedProfile v = verifier_.verify(HermitePath(qa, qb, run.slopes), Verifier::Geometry::certified, bound);
      if (v.feasible && v.time < bound) {
        best = v;
        u = run.slopes;
      }
      last_value = run.value;
      from = run.slopes;
    }
  }
  return best;
}

TransferSettings settings_of(const RefinedTransfer& t, const TransferSettings& settings) {
  TransferSettings s = settings;
  s.grid = t.grid;
  return s;
}

}  // namespace robotour
