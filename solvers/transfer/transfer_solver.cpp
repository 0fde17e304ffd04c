#include "solvers/transfer/transfer_solver.hpp"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "solvers/robot/kinematics.hpp"
#include "solvers/transfer/pattern_search.hpp"
#include "solvers/toppra/toppra.hpp"
#include "solvers/transfer/transfer_nlp.hpp"

namespace robotour {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kGeometrySamples = 20;     // interior s samples of the NLP's geometry constraints
constexpr double kDegenerateMove = 1e-12;  // rad: qa == qb below this
constexpr std::uint64_t kStartSeed = 0x5eed7a5f3e5c0ffeULL;
// Pattern search: each start is screened with this many evaluations, then only the best
// screened search continues to convergence (the starts mostly differ in which basin they find,
// which a short run already shows; see bench/RESULTS.md, "pattern").
constexpr int kScreeningEvaluations = 30;
// Plane samples of the pattern search's cheap geometry pre-check (before TOPP-RA).
constexpr int kPrefilterIntervals = 10;
// Repair of an all-infeasible start set: the violation is sampled at this many intervals and
// minimised until the path is this far (m or rad) inside every constraint, so that the refined
// plane check between the samples passes too.
constexpr int kRepairSamples = 100;
constexpr double kRepairMargin = 1e-4;
// One iteration of max_iterations buys a full poll's worth of evaluations (±6 directions).
constexpr int kEvaluationsPerIteration = 2 * kSearchDimension;

// First β ∈ (0, ∞) with A β² + B β + E = 0 when E < 0 (the bound is not yet reached at β = 0);
// +inf when the quadratic never reaches it, 0 when E ≥ 0.
double first_exit(double A, double B, double E) {
  if (E >= 0.0) return 0.0;
  const double disc = B * B - 4.0 * A * E;
  if (disc < 0.0) return kInf;
  const double den = B + std::sqrt(disc);
  return den > 0.0 ? -2.0 * E / den : kInf;  // stable form of the smallest positive root
}

// Deterministic uniform numbers in [−1, 1] (splitmix64): identical on every platform.
struct StartRng {
  std::uint64_t state;
  double symmetric() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-52 - 1.0;
  }
};

const char* ipopt_status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "solve succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "solved to acceptable level";
    case Ipopt::Infeasible_Problem_Detected: return "infeasible problem detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "search direction too small";
    case Ipopt::Diverging_Iterates: return "diverging iterates";
    case Ipopt::Maximum_Iterations_Exceeded: return "maximum iterations exceeded";
    case Ipopt::Restoration_Failed: return "restoration failed";
    case Ipopt::Error_In_Step_Computation: return "error in step computation";
    case Ipopt::Invalid_Number_Detected: return "evaluation failed (infeasible start path)";
    default: return "failed";
  }
}

// Largest value of n·(tip(s) − p) + 4c·s(1 − s) over s ∈ [0, 1] and every obstacle: sampled at
// `intervals` + 1 points (the verification's grid, so the result is never below its check), and
// each sampled local maximum near the boundary refined by a golden-section search over its two
// neighbouring intervals. The pattern search presses paths against the plane, and a path that
// touches it tangentially can dip through between the grid points (by ~1e-7 m at the 500 of the
// verification); the refinement catches that.
double plane_violation(const RobotModel& model, const std::vector<PlaneObstacle>& obstacles, const HermitePath& path,
                       int intervals) {
  // m: a sampled maximum this far inside cannot reach the plane between samples (at 500
  // intervals that would take a second derivative of n·tip(s) above 2e4 m per unit s²).
  constexpr double kRefineAbove = -1e-3;
  constexpr int kGoldenSteps = 30;
  const double inv_phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double worst = -kInf;
  for (const PlaneObstacle& o : obstacles) {
    auto value = [&](double s) {
      return o.normal.dot(tip_position(model, path.position(s)) - o.point) + 4.0 * o.clearance * s * (1.0 - s);
    };
    auto refine = [&](double lo, double hi) {
      double a = hi - inv_phi * (hi - lo), b = lo + inv_phi * (hi - lo);
      double fa = value(a), fb = value(b);
      for (int i = 0; i < kGoldenSteps; ++i) {
        if (fa > fb) {
          hi = b;
          b = a;
          fb = fa;
          a = hi - inv_phi * (hi - lo);
          fa = value(a);
        } else {
          lo = a;
          a = b;
          fa = fb;
          b = lo + inv_phi * (hi - lo);
          fb = value(b);
        }
      }
      return std::max(fa, fb);
    };
    const double ds = 1.0 / intervals;
    double previous = -kInf, current = value(0.0);
    for (int k = 0; k <= intervals; ++k) {
      const double next = k < intervals ? value((k + 1) * ds) : -kInf;
      worst = std::max(worst, current);
      if (current >= previous && current >= next && current > kRefineAbove)
        worst = std::max(worst, refine(std::max(0.0, (k - 1) * ds), std::min(1.0, (k + 1) * ds)));
      previous = current;
      current = next;
    }
  }
  return worst;
}

bool converged(Ipopt::ApplicationReturnStatus s) {
  return s == Ipopt::Solve_Succeeded || s == Ipopt::Solved_To_Acceptable_Level;
}

}  // namespace

TimeStretch stretch_to_bounds(const RobotModel& model, const PathGrid& fine, std::span<const double> x,
                              std::span<const double> a) {
  const int n = static_cast<int>(x.size()) - 1;
  const int nf = fine.intervals();
  if (n < 1 || nf % n != 0 || static_cast<int>(a.size()) != n)
    throw std::invalid_argument("stretch_to_bounds: fine grid must refine the profile's grid");
  const int factor = nf / n;
  TimeStretch out;
  bool feasible_unscaled = true;
  double beta = kInf;  // smallest first exit over all samples, in β = 1/α
  int beta_joint = 0, beta_index = 0;
  auto for_each_sample = [&](auto&& visit) {
    for (int k = 0; k < n; ++k)
      for (int i = 0; i <= factor; ++i) {
        const double xs = std::max(0.0, x[k] + (x[k + 1] - x[k]) * (static_cast<double>(i) / factor));
        visit(k * factor + i, xs, std::sqrt(xs), a[k]);
      }
  };
  bool gravity_broken = false;
  for_each_sample([&](int idx, double xs, double root, double acc) {
    if (gravity_broken) return;
    const PathPoint& p = fine[idx];
    for (int j = 0; j < kDof; ++j) {
      const double tb = model.torque_limits[j], vb = model.velocity_limits[j];
      const double D = p.m[j] * acc + p.c[j] * xs, V = p.v[j] * root, G = p.g[j];
      if (std::abs(G) >= tb) {
        gravity_broken = true;
        out.joint = j;
        out.s = static_cast<double>(idx) / nf;
        return;
      }
      if (std::abs(D + V + G) > tb) feasible_unscaled = false;
      const double e = std::min(first_exit(D, V, G - tb), first_exit(-D, -V, -G - tb));
      const double w = std::abs(p.dq[j]) * root;
      if (w > vb) feasible_unscaled = false;
      const double ev = w > 0.0 ? vb / w : kInf;
      if (std::min(e, ev) < beta) {
        beta = std::min(e, ev);
        beta_joint = j;
        beta_index = idx;
      }
    }
  });
  if (gravity_broken) return out;
  out.alpha = feasible_unscaled || beta >= 1.0 ? 1.0 : 1.0 / beta;
  if (!(beta > 0.0) || !std::isfinite(out.alpha)) {
    out.joint = beta_joint;
    out.s = static_cast<double>(beta_index) / nf;
    return out;
  }
  out.feasible = true;
  const double b = 1.0 / out.alpha;
  for_each_sample([&](int idx, double xs, double root, double acc) {
    const PathPoint& p = fine[idx];
    for (int j = 0; j < kDof; ++j) {
      const double tau = (p.m[j] * acc + p.c[j] * xs) * b * b + p.v[j] * root * b + p.g[j];
      out.max_torque_ratio = std::max(out.max_torque_ratio, std::abs(tau) / model.torque_limits[j]);
      out.max_velocity_ratio = std::max(out.max_velocity_ratio, std::abs(p.dq[j]) * root * b / model.velocity_limits[j]);
    }
  });
  return out;
}

struct TransferSolver::Impl final : SlopeObjective, SearchObjective {
  // A verified candidate path.
  struct Verified {
    bool feasible = false;
    double time = kInf;
    double coarse_time = kInf;  // TOPP-RA time before α (kInf when TOPP-RA failed)
    TimeStretch stretch;
    std::string message;
  };

  RobotModel model;
  TransferSettings settings;
  PathConstraints constraints;
  PathGrid grid, fine;
  Toppra toppra;
  RobotData data;
  Vec3 qa = Vec3::Zero(), qb = Vec3::Zero();
  Slopes search_scale{};  // pattern search: u_i = y_i · search_scale_i (the box half-widths)
  bool seeking_feasibility = false;  // pattern search objective = geometric violation, not T
  int evaluations = 0;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<TransferNlp> nlp;

  Impl(const RobotModel& m, std::vector<PlaneObstacle> obstacles, TransferSettings s)
      : model(m), settings(s), constraints(m, std::move(obstacles), kGeometrySamples) {
    if (settings.grid < 2) throw std::invalid_argument("transfer grid must have at least 2 intervals");
    if (settings.check_factor < 1) throw std::invalid_argument("check_factor must be >= 1");
    if (settings.starts < 1) throw std::invalid_argument("transfer starts must be >= 1");
    if (!(settings.tolerance > 0.0)) throw std::invalid_argument("transfer tolerance must be > 0");
    if (settings.max_iterations < 1) throw std::invalid_argument("transfer max_iterations must be >= 1");
    if (settings.optimizer == PathOptimizer::ipopt) create_ipopt();
  }

  void create_ipopt() {
    const std::lock_guard<std::mutex> lock(ipopt_mutex());
    app = new Ipopt::IpoptApplication();
    Ipopt::OptionsList& o = *app->Options();
    o.SetStringValue("sb", "yes");  // no banner
    o.SetIntegerValue("print_level", 0);
    o.SetStringValue("hessian_approximation", "limited-memory");
    o.SetNumericValue("tol", settings.tolerance);
    o.SetIntegerValue("max_iter", settings.max_iterations);
    // T*(u) has kinks, so the KKT error often stalls well above tol: accept a point once the
    // relative change of T has stayed below the tolerance for a few iterations instead.
    o.SetNumericValue("acceptable_tol", 1e10);
    o.SetNumericValue("acceptable_obj_change_tol", settings.tolerance);
    o.SetIntegerValue("acceptable_iter", 3);
    o.SetStringValue("mu_strategy", "adaptive");
    o.SetStringValue("nlp_scaling_method", "none");  // variables and objective are scaled here
    o.SetStringValue("linear_system_scaling", "none");
    o.SetIntegerValue("mumps_mem_percent", 5);  // tiny KKT systems: MUMPS' default 10× workspace only costs page faults
    if (app->Initialize("") != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt failed to initialise");
    nlp = new TransferNlp(*this, constraints);
  }

  void set_pair(const Vec3& a, const Vec3& b) {
    qa = a;
    qb = b;
    constraints.set_endpoints(a, b);
    evaluations = 0;
  }

  double time(const Slopes& u) override {
    const HermitePath path(qa, qb, u);
    grid.compute(model, path, settings.grid);
    ++evaluations;
    const ToppraResult r = toppra.solve(model, grid, false);  // greedy: verification polishes
    return r.ok() ? r.time : kInf;
  }

  // The pattern search objective on scaled slopes: T*(u) of the greedy TOPP-RA profile, +inf
  // (extreme barrier) when the path leaves the joint limits or crosses a plane anywhere (the
  // refined maximum of the continuous path), so every accepted point passes verify()'s
  // geometry check. Cheapest first: exact joint ranges and the plane at a few points (any sample
  // of a violated constraint is a true violation), then TOPP-RA, and the refined plane check only
  // for a point that improves on the incumbent.
  double value(const SearchPoint& y, double incumbent) override {
    if (seeking_feasibility) return std::max(geometry_violation(y), -kRepairMargin);
    Slopes u;
    for (int i = 0; i < 6; ++i) u[i] = y[i] * search_scale[i];
    const HermitePath path(qa, qb, u);
    if (constraints.fine_violation(path, kPrefilterIntervals, nullptr) > PathConstraints::kGeometryTolerance) return kInf;
    grid.compute(model, path, settings.grid);
    ++evaluations;
    const ToppraResult r = toppra.solve(model, grid, false);
    if (!r.ok()) return kInf;
    if (!(r.time < incumbent) || constraints.obstacles().empty()) return r.time;
    // On the verification's own grid (an accepted point must pass its check), refined between
    // the grid points (a path pressed against the plane may dip through there).
    const int nf = settings.grid * settings.check_factor;
    return plane_violation(model, constraints.obstacles(), path, nf) > PathConstraints::kGeometryTolerance ? kInf
                                                                                                          : r.time;
  }

  // Largest joint-limit or plane violation of the path with scaled slopes y (< 0: inside).
  double geometry_violation(const SearchPoint& y) const {
    Slopes u;
    for (int i = 0; i < 6; ++i) u[i] = y[i] * search_scale[i];
    return constraints.fine_violation(HermitePath(qa, qb, u), kRepairSamples, nullptr);
  }

  Verified verify(const Slopes& u) {
    Verified v;
    const HermitePath path(qa, qb, u);
    const int nf = settings.grid * settings.check_factor;
    std::string why;
    if (constraints.fine_violation(path, nf, &why) > PathConstraints::kGeometryTolerance) {
      v.message = why;
      return v;
    }
    grid.compute(model, path, settings.grid);
    ++evaluations;
    const ToppraResult r = toppra.solve(model, grid);
    if (!r.ok()) {
      v.message = std::string("no feasible time law on this path: ") + to_string(r.status) + " at stage " +
                  std::to_string(r.stage) + " of " + std::to_string(settings.grid);
      return v;
    }
    v.coarse_time = r.time;
    fine.compute(model, path, nf);
    v.stretch = stretch_to_bounds(model, fine, toppra.x(), toppra.a());
    if (!v.stretch.feasible) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "gravity alone exceeds the torque bound of joint %d at s = %.4f",
                    v.stretch.joint + 1, v.stretch.s);
      v.message = buf;
      return v;
    }
    v.feasible = true;
    v.time = v.stretch.alpha * r.time;
    return v;
  }

  void fill(TransferResult& out, const Slopes& u, const Verified& v) const {
    const HermitePath path(qa, qb, u);
    out.slopes = u;
    out.time = v.feasible ? v.time : kInf;
    out.alpha = v.feasible ? v.stretch.alpha : 1.0;
    out.max_torque_ratio = v.feasible ? v.stretch.max_torque_ratio : 0.0;
    out.max_velocity_ratio = v.feasible ? v.stretch.max_velocity_ratio : 0.0;
    out.path_length = tip_path_length(model, path);
    out.angular_travel = path.angular_travel();
  }

  // Box half-widths of the slopes: a few times the largest joint move (every joint may bend,
  // e.g. fold the elbow, or curve around a plane), with a floor so that a tiny move still has room.
  Slopes half_widths() const {
    const double width = 3.0 * std::max((qb - qa).cwiseAbs().maxCoeff(), 0.05);
    Slopes w;
    w.fill(width);
    return w;
  }

  // Joint slopes whose tool-tip tangent is `tip_velocity` at q (damped least squares).
  Vec3 joint_slope_for(const Vec3& q, const Vec3& tip_velocity) {
    const Mat3 j = tip_jacobian(model, data, q);
    const Mat3 jjt = j * j.transpose() + 1e-6 * Mat3::Identity();
    return j.transpose() * jjt.ldlt().solve(tip_velocity);
  }

  // A start for paths whose end points lie on obstacle planes (the straight joint line usually
  // bulges through such a plane): end slopes that follow the task-space chord, tilted away from
  // every plane the end point touches by `retreat` chord lengths.
  Slopes task_space_start(double retreat, const Slopes& w) {
    const Vec3 pa = tip_position(model, qa), pb = tip_position(model, qb);
    const Vec3 chord = pb - pa;
    Vec3 va = chord, vb = chord;
    for (const PlaneObstacle& o : constraints.obstacles()) {
      const double push = retreat * chord.norm() + 4.0 * o.clearance;
      if (std::abs(o.normal.dot(pa - o.point)) <= PathConstraints::kGeometryTolerance) va -= push * o.normal;
      if (std::abs(o.normal.dot(pb - o.point)) <= PathConstraints::kGeometryTolerance) vb += push * o.normal;
    }
    const Vec3 ra = joint_slope_for(qa, va), rb = joint_slope_for(qb, vb);
    Slopes u{ra[0], ra[1], ra[2], rb[0], rb[1], rb[2]};
    for (int i = 0; i < 6; ++i) u[i] = std::clamp(u[i], -0.9 * w[i], 0.9 * w[i]);
    return u;
  }

  // Start 0 is the straight line. With obstacles, starts 1 and 2 follow the task-space chord
  // (retreating 0.5 and 1 chord length from the planes). The others perturb the best verified
  // path so far (the straight line when there is none) with a fixed-seed generator, restarted
  // for every pair, so results do not depend on which pairs this object solved before.
  Slopes start_point(int index, const Slopes& straight, const Slopes& around, const Slopes& w, StartRng& rng) {
    if (index == 0) return straight;
    if (!constraints.obstacles().empty() && index <= 2) return task_space_start(0.5 * index, w);
    Slopes u;
    for (int i = 0; i < 6; ++i) {
      const double y = (index % 2 ? straight[i] : around[i]) / w[i] * (1.0 + 0.6 * rng.symmetric()) + 0.3 * rng.symmetric();
      u[i] = std::clamp(y, -0.9, 0.9) * w[i];
    }
    return u;
  }

  bool degenerate(TransferResult& out) const {
    if (!qa.allFinite() || !qb.allFinite()) return false;  // maxCoeff would skip a NaN
    if ((qb - qa).cwiseAbs().maxCoeff() > kDegenerateMove) return false;
    out.status = TransferStatus::degenerate;
    out.time = out.straight_time = 0.0;
    out.slopes = {};
    out.alpha = 1.0;
    return true;
  }

  bool endpoints_infeasible(TransferResult& out) const {
    if (!qa.allFinite() || !qb.allFinite()) {  // a NaN never enters the matrix
      out.status = TransferStatus::infeasible;
      out.message = "end configuration is not finite";
      out.slopes = {};
      return true;
    }
    std::string why;
    if (constraints.endpoint_violation(&why) <= PathConstraints::kGeometryTolerance) return false;
    out.status = TransferStatus::infeasible;
    out.message = why;
    out.slopes = HermitePath::straight_slopes(qa, qb);
    return true;
  }

  TransferResult solve(const Vec3& a, const Vec3& b) {
    const auto started = std::chrono::steady_clock::now();
    set_pair(a, b);
    TransferResult out;
    if (!degenerate(out) && !endpoints_infeasible(out)) optimise(out);
    out.evaluations = evaluations;
    out.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return out;
  }

  void optimise(TransferResult& out) {
    const Slopes straight = HermitePath::straight_slopes(qa, qb);
    const Verified line = verify(straight);
    out.straight_time = line.feasible ? line.time : kInf;
    Slopes best_u = straight;
    Verified best = line;
    if (!settings.optimize_path) {
      out.status = line.feasible ? TransferStatus::straight : TransferStatus::infeasible;
      out.message = line.message;
      fill(out, best_u, best);
      return;
    }
    const Slopes w = half_widths();
    bool converged_any = false;
    std::string failure;
    if (settings.optimizer == PathOptimizer::pattern)
      converged_any = optimise_pattern(out, straight, w, best_u, best, failure);
    else
      converged_any = optimise_ipopt(out, straight, w, line, best_u, best, failure);
    if (!best.feasible) {
      out.status = TransferStatus::infeasible;
      out.message = line.message.empty() ? "no start found a feasible path" : line.message;
    } else if (converged_any) {
      out.status = TransferStatus::optimal;
    } else {
      out.status = TransferStatus::fallback;
      out.message = "path optimiser did not converge (" + failure + "); best verified path kept";
    }
    fill(out, best_u, best);
  }

  // Screens every start with a short pattern search, continues the best one to convergence (or
  // the budget) and verifies its end point. True when that search converged.
  bool optimise_pattern(TransferResult& out, const Slopes& straight, const Slopes& w, Slopes& best_u,
                        Verified& best, std::string& failure) {
    search_scale = w;
    PatternSearchSettings ps;
    // Where T*(u) is smooth (quadratic near the optimum) a relative change of T of the tolerance
    // corresponds to a step of about its square root; 3·√tol (3e-3 of the box at the default
    // 1e-6) costs ~0.05 % of T against 1·√tol and saves ~1/6 of the evaluations (bench/RESULTS.md).
    ps.min_step = std::clamp(3.0 * std::sqrt(settings.tolerance), 1e-6, 0.05);
    ps.expansion = 1.0;  // the speculative step already lengthens successful moves
    ps.failed_polls_per_halving = 1;
    const int budget = settings.max_iterations * kEvaluationsPerIteration;
    StartRng rng{kStartSeed};
    std::vector<PatternSearch> searches;
    searches.reserve(settings.starts + 1);
    int leader = -1;
    Slopes around = straight;
    SearchPoint least_violating{};
    double least_violation = kInf;
    for (int start = 0; start < settings.starts; ++start) {
      const Slopes u0 = start_point(start, straight, around, w, rng);
      SearchPoint y0;
      for (int i = 0; i < 6; ++i) y0[i] = u0[i] / w[i];
      const double violation = geometry_violation(y0);
      if (violation < least_violation) {
        least_violation = violation;
        least_violating = y0;
      }
      PatternSearch& search = searches.emplace_back(*this, ps);
      if (!search.start(y0)) continue;
      search.run(std::min(kScreeningEvaluations, budget));
      if (leader < 0 || search.value() < searches[leader].value()) {
        leader = static_cast<int>(searches.size()) - 1;
        for (int i = 0; i < 6; ++i) around[i] = search.point()[i] * w[i];
      }
    }
    if (leader < 0) {
      // Every start crosses a plane or leaves the joint limits, and the extreme barrier gives the
      // search no direction out: first minimise the geometric violation from the least violating
      // start (no TOPP-RA), then search T from the repaired path. Ipopt does the same implicitly
      // with its constraint multipliers.
      seeking_feasibility = true;
      PatternSearch repair(*this, ps);
      repair.start(least_violating);
      repair.run(budget);
      seeking_feasibility = false;
      out.iterations += repair.iterations();
      if (repair.value() <= -kRepairMargin) {
        PatternSearch& search = searches.emplace_back(*this, ps);
        if (search.start(repair.point())) leader = static_cast<int>(searches.size()) - 1;
      }
    }
    if (leader >= 0) {
      PatternSearch& search = searches[leader];
      search.run(budget - search.evaluations());
    }
    for (const PatternSearch& search : searches) out.iterations += search.iterations();
    if (leader < 0) {
      failure = "pattern search: every start path is infeasible";
      return false;
    }
    const PatternSearch& search = searches[leader];
    Slopes u;
    for (int i = 0; i < 6; ++i) u[i] = search.point()[i] * w[i];
    if (u != best_u) {
      Verified v = verify(u);
      if (v.feasible && v.time < best.time) {
        best = std::move(v);
        best_u = u;
      }
    }
    if (!search.converged()) failure = "pattern search: evaluation budget exhausted";
    return search.converged();
  }

  bool optimise_ipopt(TransferResult& out, const Slopes& straight, const Slopes& w, const Verified& line,
                      Slopes& best_u, Verified& best, std::string& failure) {
    const double time_scale = std::isfinite(line.coarse_time) ? line.coarse_time : 1.0;
    StartRng rng{kStartSeed};
    bool any_converged = false;
    Ipopt::ApplicationReturnStatus last = Ipopt::Internal_Error;
    for (int start = 0; start < settings.starts; ++start) {
      nlp->reset(start_point(start, straight, best_u, w, rng), w, time_scale, settings.grid * settings.check_factor);
      {
        const std::lock_guard<std::mutex> lock(ipopt_mutex());
        last = app->OptimizeTNLP(nlp);
        if (IsValid(app->Statistics())) out.iterations += app->Statistics()->IterationCount();
      }
      any_converged = any_converged || converged(last);
      if (!nlp->has_best() || nlp->best() == best_u) continue;  // nothing new to verify
      Verified v = verify(nlp->best());
      if (v.feasible && v.time < best.time) {
        best = std::move(v);
        best_u = nlp->best();
      }
    }
    if (!any_converged) failure = std::string("ipopt: ") + ipopt_status_name(last);
    return any_converged;
  }

  std::vector<Slopes> starts(const Vec3& a, const Vec3& b) {
    set_pair(a, b);
    const Slopes straight = HermitePath::straight_slopes(qa, qb);
    const Slopes w = half_widths();
    StartRng rng{kStartSeed};
    std::vector<Slopes> out;
    for (int start = 0; start < settings.starts; ++start) out.push_back(start_point(start, straight, straight, w, rng));
    return out;
  }

  TransferResult evaluate(const Vec3& a, const Vec3& b, const Slopes& u) {
    const auto started = std::chrono::steady_clock::now();
    set_pair(a, b);
    TransferResult out;
    if (!degenerate(out) && !endpoints_infeasible(out)) {
      const Verified line = verify(HermitePath::straight_slopes(qa, qb));
      out.straight_time = line.feasible ? line.time : kInf;
      const Verified v = verify(u);
      out.status = v.feasible ? TransferStatus::straight : TransferStatus::infeasible;
      out.message = v.message;
      fill(out, u, v);
    }
    out.evaluations = evaluations;
    out.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return out;
  }
};

TransferSolver::TransferSolver(const RobotModel& model, std::vector<PlaneObstacle> obstacles, TransferSettings settings)
    : impl_(std::make_unique<Impl>(model, std::move(obstacles), settings)) {}

TransferSolver::~TransferSolver() {
  const std::lock_guard<std::mutex> lock(ipopt_mutex());  // Ipopt's destructors touch MUMPS state
  impl_.reset();
}

TransferResult TransferSolver::solve(const Vec3& qa, const Vec3& qb) { return impl_->solve(qa, qb); }

TransferResult TransferSolver::evaluate_path(const Vec3& qa, const Vec3& qb, const Slopes& slopes) {
  return impl_->evaluate(qa, qb, slopes);
}

std::vector<Slopes> TransferSolver::start_slopes(const Vec3& qa, const Vec3& qb) { return impl_->starts(qa, qb); }

const TransferSettings& TransferSolver::settings() const { return impl_->settings; }

TransferResult mirror_result(const TransferResult& r) {
  TransferResult m = r;
  m.slopes = HermitePath::reversed_slopes(r.slopes);
  return m;
}

}  // namespace robotour
