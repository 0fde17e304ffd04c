#include "solvers/transfer/transfer_solver.hpp"

#include <chrono>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "solvers/transfer/detour_search.hpp"
#include "solvers/transfer/nlopt_optimizer.hpp"

namespace robotour {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDegenerateMove = 1e-12;  // rad: qa == qb below this
// Detour stops solved per pair (detour_search.hpp), at most. On the example cell's neighbour
// pairs 2 found every detour that no limit found, and a pair without one cost 3 s instead of 10 s.
constexpr int kDetourSolvedStops = 2;
// A start whose screening value is this much (relative) above the best optimised value so far is
// in a clearly worse basin and abandoned. The verification stretch α of the best path is below
// 1 + 1e-2 on every benchmark pair, so an abandoned start could not have won.
constexpr double kScreeningMargin = 0.02;
// The starts optimise T* on a grid this many times coarser than transfer.grid (TOPP-RA and the
// gradient cost O(N)), but not below kMinimumOptimiserGrid stages. Basins and their ranking
// carry over from N/2 to N; the optima themselves move by up to ~1 %, which the polish on the
// full grid takes back (bench/log/transfer_solver.md, "coarse starts, fine polish").
constexpr int kOptimiserGridDivisor = 2;
constexpr int kMinimumOptimiserGrid = 10;
// A start is polished when its verified time is at most this much (relative) above the best
// verified time of the starts before it: the coarse optima of different basins differ by a few
// 0.1 %, and a near-tie on the coarse grid can win on the full one (0 left p95 gaps of 0.4 %).
constexpr double kPolishMargin = 0.003;
// The fold start's basin is narrow and sharp, so the half grid misjudges it more: its coarse
// optimum verifies up to ~2 % above its polished time (0.3–0.5 % in the usual basin). It is
// polished within this margin; 0.5 % left random200 234–235 at 1.30 % above the best known.
constexpr double kFoldPolishMargin = 0.01;
// Whether u lies within `distance` (max-norm, in box half-widths) of one of `others`.
bool near_any(const Slopes& u, const std::vector<Slopes>& others, const Slopes& half_width, double distance) {
  for (const Slopes& o : others)
    if (((u - o).cwiseAbs().cwiseQuotient(half_width)).maxCoeff() < distance) return true;
  return false;
}

int optimiser_grid(int grid) { return std::min(grid, std::max(kMinimumOptimiserGrid, grid / kOptimiserGridDivisor)); }
}  // namespace

std::unique_ptr<PathShapeOptimizer> make_path_optimizer(PathOptimizer kind) {
  switch (kind) {
    case PathOptimizer::slsqp: return std::make_unique<NloptPathOptimizer>();
  }
  throw std::invalid_argument("unknown path optimizer");
}

namespace {
const TransferSettings& checked(const TransferSettings& s) {
  if (s.grid < 2) throw std::invalid_argument("transfer grid must have at least 2 intervals");
  if (s.check_factor < 1) throw std::invalid_argument("check_factor must be >= 1");
  if (s.starts < 1) throw std::invalid_argument("transfer starts must be >= 1");
  if (!(s.tolerance > 0.0)) throw std::invalid_argument("transfer tolerance must be > 0");
  if (!(s.start_tolerance > 0.0)) throw std::invalid_argument("transfer start_tolerance must be > 0");
  if (!(s.same_basin_distance >= 0.0)) throw std::invalid_argument("transfer same_basin_distance must be >= 0");
  if (s.max_iterations < 1) throw std::invalid_argument("transfer max_iterations must be >= 1");
  return s;
}
}  // namespace

TransferSolver::TransferSolver(const RobotModel& model, std::vector<PlaneObstacle> obstacles, TransferSettings settings,
                               std::shared_ptr<const CollisionModel> collision)
    : TransferSolver(model, std::move(obstacles), settings,
                     settings.optimize_path ? make_path_optimizer(settings.optimizer) : nullptr, std::move(collision)) {}

TransferSolver::TransferSolver(const RobotModel& model, std::vector<PlaneObstacle> obstacles, TransferSettings settings,
                               std::unique_ptr<PathShapeOptimizer> optimizer,
                               std::shared_ptr<const CollisionModel> collision)
    : model_(model),
      geometry_(model_, std::move(obstacles), std::move(collision)),
      settings_(checked(settings)),
      verifier_(model_, geometry_, settings_.grid, settings_.check_factor),
      evaluator_(model_, geometry_, settings_.grid, settings_.grid * settings_.check_factor),
      coarse_evaluator_(model_, geometry_, optimiser_grid(settings_.grid), settings_.grid * settings_.check_factor),
      starts_(model_, geometry_),
      optimizer_(settings_.optimize_path ? std::move(optimizer) : nullptr) {
  if (settings_.optimize_path && !optimizer_) throw std::invalid_argument("path optimisation needs a path optimiser");
}

TransferResult TransferSolver::solve(const JointVec& qa, const JointVec& qb) {
  const auto started = std::chrono::steady_clock::now();
  geometry_.start_pair();
  TransferResult out = verifier_.symmetric() && !is_canonical_direction(qa, qb) ? mirror_result(solve_canonical(qb, qa))
                                                                                 : solve_canonical(qa, qb);
  out.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

TransferResult TransferSolver::solve_canonical(const JointVec& qa, const JointVec& qb) {
  TransferResult out = solve_path(qa, qb);
  if (!is_feasible(out.status)) try_detour(qa, qb, out);
  return out;
}

TransferResult TransferSolver::solve_path(const JointVec& qa, const JointVec& qb) {
  evaluator_.set_pair(qa, qb);
  coarse_evaluator_.set_pair(qa, qb);
  verifications_ = 0;
  TransferResult out;
  if (!degenerate(qa, qb, out) && !endpoints_infeasible(qa, qb, out)) optimise(qa, qb, out);
  out.evaluations = evaluator_.evaluations() + coarse_evaluator_.evaluations() + verifications_;
  return out;
}

bool TransferSolver::degenerate(const JointVec& qa, const JointVec& qb, TransferResult& out) const {
  if (!qa.allFinite() || !qb.allFinite()) return false;  // maxCoeff would skip a NaN
  if ((qb - qa).cwiseAbs().maxCoeff() > kDegenerateMove) return false;
  out.status = TransferStatus::degenerate;
  out.time = out.straight_time = 0.0;
  out.slopes = Slopes::Zero(2 * qa.size());
  out.alpha = 1.0;
  return true;
}

bool TransferSolver::endpoints_infeasible(const JointVec& qa, const JointVec& qb, TransferResult& out) const {
  if (!qa.allFinite() || !qb.allFinite()) {  // a NaN never enters the matrix
    out.status = TransferStatus::infeasible;
    out.message = "end configuration is not finite";
    out.slopes = Slopes::Zero(2 * qa.size());
    return true;
  }
  std::string why;
  if (geometry_.endpoint_violation(qa, qb, &why) <= PathGeometry::kTolerance) return false;
  out.status = TransferStatus::infeasible;
  out.message = why;
  out.slopes = HermitePath::straight_slopes(qa, qb);
  return true;
}

void TransferSolver::fill(const JointVec& qa, const JointVec& qb, const Slopes& u, const VerifiedProfile& v,
                          TransferResult& out) const {
  const HermitePath path(qa, qb, u);
  out.slopes = u;
  out.time = v.feasible ? v.time : kInf;
  out.alpha = v.feasible ? v.alpha : 1.0;
  out.max_torque_ratio = v.feasible ? v.max_torque_ratio : 0.0;
  out.max_velocity_ratio = v.feasible ? v.max_velocity_ratio : 0.0;
  out.path_length = tip_path_length(model_, path);
  out.angular_travel = path.angular_travel();
}

void TransferSolver::optimise(const JointVec& qa, const JointVec& qb, TransferResult& out) {
  const Slopes straight = HermitePath::straight_slopes(qa, qb);
  ++verifications_;
  const VerifiedProfile line = verifier_.verify(HermitePath(qa, qb, straight));
  out.straight_time = line.feasible ? line.time : kInf;
  Slopes best_u = straight;
  VerifiedProfile best = line;
  if (!settings_.optimize_path) {
    out.status = line.feasible ? TransferStatus::straight : TransferStatus::infeasible;
    out.message = line.message;
    fill(qa, qb, best_u, best, out);
    return;
  }
  OptimizerLimits limits;
  limits.half_width = StartSlopes::box_half_widths(qa, qb);
  limits.max_iterations = settings_.max_iterations;
  limits.tolerance = settings_.start_tolerance;
  OptimizerLimits polish = limits;
  polish.tolerance = settings_.tolerance;
  double best_value = kInf;  // best optimised (coarse) value so far, for screening
  bool converged_any = false;
  std::string failure;
  auto note = [&](const OptimizerRun& run) {
    out.iterations += run.iterations;
    converged_any = converged_any || run.converged;
    if (!run.converged && !run.abandoned) failure = run.failure;
  };
  const StartSlopes::TimeOf coarse_time = [this](const Slopes& u) { return coarse_evaluator_.time(u); };
  std::vector<Slopes> polished;  // the coarse optima that were polished
  // Start i's fate depends only on the starts before it (screening, polish), so a smaller
  // `starts` is a prefix of a larger one and more starts are never slower.
  for (int i = 0; i < settings_.starts; ++i) {
    if (i == StartSlopes::kFoldStart && !starts_.fold_applies(qa, qb)) continue;
    const Slopes u0 = starts_.start(i, qa, qb, best_u, limits.half_width, coarse_time);
    limits.cutoff = best_value * (1.0 + kScreeningMargin);
    const OptimizerRun run = optimizer_->run(coarse_evaluator_, u0, limits);
    note(run);
    if (!run.found || run.abandoned) continue;
    best_value = std::min(best_value, run.value);
    const double margin = i == StartSlopes::kFoldStart ? kFoldPolishMargin : kPolishMargin;
    const double to_beat = best.feasible ? best.time * (1.0 + margin) : kInf;
    const double verified = compete(qa, qb, run, best, best_u, to_beat);
    if (!(verified < to_beat) || near_any(run.slopes, polished, limits.half_width, settings_.same_basin_distance)) continue;
    polished.push_back(run.slopes);
    const OptimizerRun fine = optimizer_->run(evaluator_, run.slopes, polish);
    note(fine);
    if (fine.found) compete(qa, qb, fine, best, best_u, best.feasible ? best.time : kInf);
  }
  if (!best.feasible) {
    out.status = TransferStatus::infeasible;
    out.message = line.message.empty() ? "no start found a feasible path" : line.message;
  } else if (converged_any) {
    out.status = TransferStatus::optimal;
  } else {
    out.status = TransferStatus::fallback;
    out.message = "path optimiser did not converge (" + failure + "); best verified path kept";
  }
  fill(qa, qb, best_u, best, out);
}

double TransferSolver::compete(const JointVec& qa, const JointVec& qb, const OptimizerRun& run, VerifiedProfile& best,
                               Slopes& best_u, double cutoff) {
  ++verifications_;
  // A candidate not below `cutoff` neither wins nor is polished: the verifier may stop early.
  VerifiedProfile v = verifier_.verify(HermitePath(qa, qb, run.slopes), Verifier::Geometry::certified, cutoff);
  if (!v.feasible) return kInf;
  const double t = v.time;
  if (!best.feasible || t < best.time) {
    best = std::move(v);
    best_u = run.slopes;
  }
  return t;
}

TransferResult TransferSolver::evaluate_path(const JointVec& qa, const JointVec& qb, const Slopes& slopes) {
  const auto started = std::chrono::steady_clock::now();
  geometry_.start_pair();
  evaluator_.set_pair(qa, qb);
  TransferResult out;
  if (!degenerate(qa, qb, out) && !endpoints_infeasible(qa, qb, out)) {
    const VerifiedProfile line = verifier_.verify(HermitePath(qa, qb, HermitePath::straight_slopes(qa, qb)));
    out.straight_time = line.feasible ? line.time : kInf;
    const VerifiedProfile v = verifier_.verify(HermitePath(qa, qb, slopes));
    out.status = v.feasible ? TransferStatus::straight : TransferStatus::infeasible;
    out.message = v.message;
    out.evaluations = 2;
    fill(qa, qb, slopes, v, out);
  }
  out.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

VerifiedProfile TransferSolver::verify(const JointVec& qa, const JointVec& qb, const Slopes& slopes) {
  geometry_.start_pair();
  return verifier_.verify(HermitePath(qa, qb, slopes));
}

std::vector<Slopes> TransferSolver::start_slopes(const JointVec& qa, const JointVec& qb) {
  const Slopes straight = HermitePath::straight_slopes(qa, qb);
  const Slopes w = StartSlopes::box_half_widths(qa, qb);
  std::vector<Slopes> out;
  coarse_evaluator_.set_pair(qa, qb);  // the fold start ranks its family by the optimiser's T*
  const StartSlopes::TimeOf coarse_time = [this](const Slopes& u) { return coarse_evaluator_.time(u); };
  for (int i = 0; i < settings_.starts; ++i)
    if (i != StartSlopes::kFoldStart || starts_.fold_applies(qa, qb))
      out.push_back(starts_.start(i, qa, qb, straight, w, coarse_time));
  return out;
}

void TransferSolver::try_detour(const JointVec& qa, const JointVec& qb, TransferResult& out) {
  const CollisionModel* cell = geometry_.collision_model();
  if (cell == nullptr || cell->cell().settings.detour_samples <= 0) return;
  // A detour cannot help a pair whose own ends collide or leave the limits.
  if (!qa.allFinite() || !qb.allFinite() || geometry_.endpoint_violation(qa, qb, nullptr) > PathGeometry::kTolerance)
    return;
  const auto is_clear = [this](const JointVec& via) {
    return geometry_.stop_violation(via) <= PathGeometry::kTolerance;
  };
  // A stop is worth two solves only if the straight line to it or from it is certified clear
  // (then that leg is feasible: the straight line is every solve's first candidate), and only
  // kDetourSolvedStops stops are solved: near a part most stops fail, and a failed stop costs two
  // sweeps instead of two solves.
  const int check_intervals = settings_.grid * settings_.check_factor;
  const auto line_is_clear = [&](const JointVec& a, const JointVec& b) {
    return geometry_.certified_violation(HermitePath(a, b, HermitePath::straight_slopes(a, b)), check_intervals,
                                         nullptr) <= PathGeometry::kTolerance;
  };
  // The way out of the closest contact at both ends.
  const JointVec escape =
      geometry_.clearance_gradient(qa).normalized() + geometry_.clearance_gradient(qb).normalized();
  const std::vector<DetourCandidate> candidates =
      detour_candidates(model_, qa, qb, cell->cell().settings.detour_samples, escape, is_clear);
  TransferResult best;
  int solved = 0;
  // In draw order, so that the stops solved for a smaller sample count are solved for a larger
  // one too: more samples never give a slower detour.
  for (const DetourCandidate& c : candidates) {
    if (solved == kDetourSolvedStops) break;
    if (!(c.time_bound < best.time)) continue;
    if (!line_is_clear(qa, c.via) && !line_is_clear(c.via, qb)) continue;
    ++solved;
    const TransferResult first = solve_path(qa, c.via);
    out.iterations += first.iterations;
    out.evaluations += first.evaluations;
    if (!is_feasible(first.status) || !(first.time + c.second_leg_bound < best.time)) continue;
    const TransferResult second = solve_path(c.via, qb);
    out.iterations += second.iterations;
    out.evaluations += second.evaluations;
    if (!is_feasible(second.status) || !(first.time + second.time < best.time)) continue;
    best = first;
    best.time = first.time + second.time;
    // Both legs optimal (or both straight, without path optimisation): the detour is too.
    best.status = first.status == second.status ? first.status : TransferStatus::fallback;
    best.alpha = std::max(first.alpha, second.alpha);
    best.max_torque_ratio = std::max(first.max_torque_ratio, second.max_torque_ratio);
    best.max_velocity_ratio = std::max(first.max_velocity_ratio, second.max_velocity_ratio);
    best.path_length = first.path_length + second.path_length;
    best.angular_travel = first.angular_travel + second.angular_travel;
    best.via = c.via;
    best.via_slopes = second.slopes;
    best.message = first.message.empty() ? second.message : first.message;
  }
  if (!best.has_detour()) {
    out.message += "; no detour found (" + std::to_string(candidates.size()) + " clear stops sampled, " +
                   std::to_string(solved) + " solved)";
    return;
  }
  best.straight_time = out.straight_time;
  best.iterations = out.iterations;
  best.evaluations = out.evaluations;
  best.message = "detour: no single path was found (" + out.message + ")" +
                 (best.message.empty() ? "" : "; " + best.message);
  out = std::move(best);
}

TransferResult mirror_result(const TransferResult& r) {
  TransferResult m = r;
  if (r.has_detour()) {
    m.slopes = HermitePath::reversed_slopes(r.via_slopes);
    m.via_slopes = HermitePath::reversed_slopes(r.slopes);
  } else {
    m.slopes = HermitePath::reversed_slopes(r.slopes);
  }
  return m;
}

}  // namespace robotour
