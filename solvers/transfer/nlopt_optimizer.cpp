#include "solvers/transfer/nlopt_optimizer.hpp"

#include <algorithm>
#include <array>
#include <utility>
#include <cmath>
#include <limits>
#include <vector>

#include "solvers/transfer/sampled_constraints.hpp"
#include "solvers/transfer/slsqp_line_search.hpp"

namespace robotour {

namespace {
// Interior samples of the geometry rows (as for Ipopt).
constexpr int kGeometrySamples = 20;
// T is scaled by this objective value at the start so that NLopt sees O(1) numbers; a path
// without a time law gets this many start times (a wall the optimiser backs off from).
constexpr double kNoTimeLaw = 10.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Problem {
  SlopeEvaluator& f;
  SampledConstraints& rows;
  const Slopes& w;
  double scale;
  std::vector<int> index;  // constraint row, sign (+1: g ≤ upper, −1: g ≥ lower) in `sign`
  std::vector<double> sign, bound;
  std::vector<std::array<int, 2>> constraints_of_row;  // the (at most two) constraints on each row, −1: none
  std::vector<double> g, jac;
  // Every evaluated point with a time law. The certified geometry check (the fine grid with
  // refinement, several times a TOPP-RA solve) runs only after the optimiser stopped, on these in
  // order of time until one passes: one check per start instead of one per improving iterate.
  std::vector<std::pair<double, Slopes>> visited;
  int evaluations = 0;
  // The start's value (and gradient), computed once for `scale` and handed to the optimiser's
  // first request at the same point instead of solving TOPP-RA there a second time.
  struct Cached {
    bool valid = false;
    Slopes u, du;
    double t = 0.0;
  } start;
  // Skips the gradients SLSQP never reads (slsqp_line_search.hpp).
  bool lazy_gradient = false;
  SlsqpLineSearch line_search;
  bool gradient_skipped = false;  // at the point of the last objective call

  int dimension() const { return static_cast<int>(w.size()); }
  Slopes unscale(const double* y) const {
    Slopes u(dimension());
    for (int i = 0; i < dimension(); ++i) u[i] = y[i] * w[i];
    return u;
  }
  // T/scale at y, with its gradient in y when `grad` is given (exact, SlopeEvaluator); every
  // evaluated point with a time law is kept as a candidate.
  double time_at(const double* y, double* grad) {
    gradient_skipped = false;
    const Slopes u = unscale(y);
    Slopes du = Slopes::Zero(dimension());
    double t = kInf;
    bool finite_y = true;
    for (int i = 0; i < dimension(); ++i) finite_y = finite_y && std::isfinite(y[i]);
    if (!finite_y) {
      if (lazy_gradient) track(y, kNoTimeLaw, grad);
    } else if (start.valid && u == start.u) {
      t = start.t;
      du = start.du;
      if (lazy_gradient) track(y, scaled(t), grad);
    } else if (lazy_gradient) {
      t = f.time(u);  // kept by the evaluator for a gradient at u
      track(y, scaled(t), grad);
      if (grad && !gradient_skipped) t = f.time_and_gradient(u, du);
    } else {
      t = grad ? f.time_and_gradient(u, du) : f.time(u);
    }
    start.valid = false;  // only the optimiser's first point can be the start
    if (finite_y) ++evaluations;
    if (std::isfinite(t)) visited.emplace_back(t, u);
    if (grad) {
      for (int i = 0; i < dimension(); ++i) grad[i] = std::isfinite(t) ? du[i] * w[i] / scale : 0.0;
      if (lazy_gradient && !gradient_skipped) {
        line_search.gradient_computed(Eigen::Map<const Slopes>(grad, dimension()));
        if (index.empty()) line_search.constraints_at_last_gradient(true);  // NLopt makes no constraint call
      }
    }
    return scaled(t);
  }
  double scaled(double t) const { return std::isfinite(t) ? t / scale : kNoTimeLaw; }
  void track(const double* y, double value, const double* grad) {
    const Slopes x = Eigen::Map<const Slopes>(y, dimension());
    if (grad)
      gradient_skipped = line_search.gradient_unused(x, value);
    else
      line_search.value_call(x);
  }
};

double objective(unsigned, const double* y, double* grad, void* data) {
  return static_cast<Problem*>(data)->time_at(y, grad);
}

void constraints(unsigned m, double* result, unsigned n, const double* y, double* grad, void* data) {
  Problem& p = *static_cast<Problem*>(data);
  const Slopes u = p.unscale(y);
  // NLopt evaluates the constraints right after the objective, at the same point.
  const bool jacobian = grad && !p.gradient_skipped;
  p.rows.evaluate(u, p.g.data(), jacobian ? p.jac.data() : nullptr);
  for (unsigned c = 0; c < m; ++c) result[c] = p.sign[c] * (p.g[p.index[c]] - p.bound[c]);
  if (jacobian && p.lazy_gradient)
    p.line_search.constraints_at_last_gradient(std::all_of(result, result + m, [](double r) { return r <= 0.0; }));
  if (!grad) return;
  std::fill(grad, grad + m * n, 0.0);  // never read where the objective's gradient was skipped
  if (!jacobian) return;
  // Row-major m × n: d result_c / d y_i = sign · d g / d u_i · w_i.
  const std::vector<int>& jr = p.rows.jacobian_rows();
  const std::vector<int>& jc = p.rows.jacobian_cols();
  for (std::size_t e = 0; e < jr.size(); ++e)
    for (int c : p.constraints_of_row[jr[e]])
      if (c >= 0) grad[c * n + jc[e]] += p.sign[c] * p.jac[e] * p.w[jc[e]];
}
}  // namespace

OptimizerRun NloptPathOptimizer::run(SlopeEvaluator& f, const Slopes& start, const OptimizerLimits& limits) {
  OptimizerRun first = run_once(f, start, limits, false);
  if (!f.geometry().has_collision() || first.abandoned || first.fastest_certified) return first;
  OptimizerRun second = run_once(f, start, limits, true);
  second.iterations += first.iterations;
  if (!second.found || (first.found && first.value <= second.value)) {
    first.iterations = second.iterations;
    return first;
  }
  return second;
}

OptimizerRun NloptPathOptimizer::run_once(SlopeEvaluator& f, const Slopes& start, const OptimizerLimits& limits,
                                          bool collision_rows) {
  OptimizerRun out;
  SampledConstraints rows(f.model(), f.geometry(), kGeometrySamples, collision_rows,
                          HermitePath::interior_knots_of(static_cast<int>(start.size()), f.model().dof()));
  rows.set_endpoints(f.qa(), f.qb());
  rows.drop_unreachable_limits(limits.half_width);
  const int dimension = static_cast<int>(start.size());
  std::vector<double> y(dimension);
  for (int i = 0; i < dimension; ++i) y[i] = std::clamp(start[i] / limits.half_width[i], -1.0, 1.0);
  Problem p{f, rows, limits.half_width, 1.0, {}, {}, {}, {}, {}, {}, {}, 0, {}, skip_unread_, {}, false};
  // The optimiser's first point is y, at u0 = y·w: where that is the start to the bit (not
  // clamped, no rounding in u/w·w), its evaluation (with the gradient, which SLSQP asks for
  // there) also gives the scale.
  const Slopes u0 = p.unscale(y.data());
  double t_start;
  if (u0 == start) {
    p.start.valid = true;
    p.start.u = u0;
    p.start.du = Slopes::Zero(dimension);
    p.start.t = f.time_and_gradient(u0, p.start.du);
    t_start = p.start.t;
  } else {
    t_start = f.time(start);
  }
  p.scale = std::isfinite(t_start) ? t_start : 1.0;
  for (int r = 0; r < rows.count(); ++r) {
    if (rows.upper()[r] < SampledConstraints::kNoBound) {
      p.index.push_back(r);
      p.sign.push_back(1.0);
      p.bound.push_back(rows.upper()[r]);
    }
    if (rows.lower()[r] > -SampledConstraints::kNoBound) {
      p.index.push_back(r);
      p.sign.push_back(-1.0);
      p.bound.push_back(rows.lower()[r]);
    }
  }
  p.constraints_of_row.assign(rows.count(), {-1, -1});
  for (std::size_t c = 0; c < p.index.size(); ++c) {
    std::array<int, 2>& slot = p.constraints_of_row[p.index[c]];
    (slot[0] < 0 ? slot[0] : slot[1]) = static_cast<int>(c);
  }
  p.g.resize(rows.count());
  p.jac.resize(rows.jacobian_nonzeros());
  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(dimension));
  opt.set_lower_bounds(std::vector<double>(dimension, -1.0));
  opt.set_upper_bounds(std::vector<double>(dimension, 1.0));
  opt.set_min_objective(objective, &p);
  if (!p.index.empty())
    opt.add_inequality_mconstraint(constraints, &p, std::vector<double>(p.index.size(), PathGeometry::kTolerance));
  opt.set_ftol_rel(limits.tolerance);
  opt.set_maxeval(limits.max_iterations * (dimension + 1));  // evaluations per iteration: one per variable + 1
  double value = 0.0;
  try {
    const nlopt::result r = opt.optimize(y, value);
    out.converged = r == nlopt::FTOL_REACHED || r == nlopt::XTOL_REACHED || r == nlopt::SUCCESS;
    // get_errmsg() is null unless NLopt set a message: name the result code instead.
    if (!out.converged) out.failure = "nlopt: stopped with result code " + std::to_string(static_cast<int>(r));
  } catch (const std::exception& e) {
    out.failure = std::string("nlopt: ") + e.what();
  }
  out.iterations = p.evaluations;
  // The fastest visited point that passes the certified check (stable: ties keep visiting order).
  std::stable_sort(p.visited.begin(), p.visited.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  // Screening: a start whose fastest point (certified or not) is above the cutoff cannot win;
  // it is abandoned without paying for the certified check.
  if (!p.visited.empty() && p.visited.front().first > limits.cutoff) {
    out.abandoned = true;
    return out;
  }
  // A point evaluated twice (SLSQP's line search, then its gradient at the accepted point) sits
  // twice in a row after the sort, with the same time: a failed check is not repeated on it.
  const Slopes* failed = nullptr;
  // Without the cell's rows only the fastest point is worth a check: when it collides, the slower
  // points mostly cut through the same obstacle, and the run with the rows (run()) finds a
  // faster certified path than the rest of this list would.
  const bool fastest_only = !collision_rows && f.geometry().has_collision();
  for (const auto& [t, u] : p.visited) {
    if (failed && same_bits(*failed, u)) continue;
    if (failed && fastest_only) break;
    if (f.certified(u)) {
      out.found = true;
      out.slopes = u;
      out.value = t;
      out.fastest_certified = t == p.visited.front().first;
      break;
    }
    failed = &u;
  }
  return out;
}

}  // namespace robotour
