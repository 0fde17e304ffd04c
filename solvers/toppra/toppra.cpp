#include "solvers/toppra/toppra.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace robotour {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// A row whose y-dependence over the whole admissible y range is below this fraction of its own
// size is treated as a constraint on x alone (with the y term bounded conservatively): dividing
// by its near-zero y coefficient would turn rounding noise into huge bounds on y.
constexpr double kPureRow = 1e-12;
// Relative gap tolerated between the ends of a controllable set (rounding of the elimination).
constexpr double kSetSlack = 1e-9;
// An interval whose mean √x is below this fraction of the peak √x is a stall (zero speed).
constexpr double kStall = 1e-6;
}  // namespace

const char* to_string(ToppraStatus s) {
  switch (s) {
    case ToppraStatus::ok: return "ok";
    case ToppraStatus::not_startable: return "cannot start from rest";
    case ToppraStatus::empty_set: return "empty controllable set";
    case ToppraStatus::stalled: return "stalls at zero speed";
    case ToppraStatus::unbounded: return "speed unbounded (stationary path)";
  }
  return "unknown";
}

double profile_time(std::span<const double> x) {
  const int n = static_cast<int>(x.size()) - 1;
  const double two_ds = 2.0 / n;
  double t = 0.0;
  for (int k = 0; k < n; ++k) t += two_ds / (std::sqrt(x[k]) + std::sqrt(x[k + 1]));
  return t;
}

void Toppra::build_rows(const RobotModel& model, const PathGrid& grid, int k, bool with_viscous, Row* rows) const {
  const double h = 0.5 * grid.intervals();  // 1 / (2Δs): a = (y − x)·h
  const PathPoint& p0 = grid[k];
  const PathPoint& p1 = grid[k + 1];
  for (int j = 0; j < kDof; ++j) {
    const double tb = model.torque_limits[j];
    // τ at s_k   = m0 a + c0 x + g0 + v0 √x  = (m0 h) y + (c0 − m0 h) x + g0 + v0 √x
    // τ at s_k+1 = m1 a + c1 y + g1 + v1 √y  = (m1 h + c1) y − (m1 h) x + g1 + v1 √y
    double py0 = p0.m[j] * h, qx0 = p0.c[j] - p0.m[j] * h;
    double py1 = p1.m[j] * h + p1.c[j], qx1 = -p1.m[j] * h;
    // Upper rows (τ ≤ tb) and lower rows (−τ ≤ tb), viscous bound added per side.
    double up_p0 = py0, up_q0 = qx0, up_r0 = tb - p0.g[j];
    double lo_p0 = -py0, lo_q0 = -qx0, lo_r0 = tb + p0.g[j];
    double up_p1 = py1, up_q1 = qx1, up_r1 = tb - p1.g[j];
    double lo_p1 = -py1, lo_q1 = -qx1, lo_r1 = tb + p1.g[j];
    if (with_viscous) {
      const double v0 = p0.v[j], v1 = p1.v[j];
      if (v0 > 0.0) {  // friction raises τ: bound v0√x from above on the upper row
        up_q0 += v0 * tan1_[k];
        up_r0 -= v0 * tan0_[k];
      } else if (v0 < 0.0) {  // friction lowers τ: bound v0√x from below on the lower row
        lo_q0 -= v0 * tan1_[k];
        lo_r0 += v0 * tan0_[k];
      }
      if (v1 > 0.0) {
        up_p1 += v1 * tan1_[k + 1];
        up_r1 -= v1 * tan0_[k + 1];
      } else if (v1 < 0.0) {
        lo_p1 -= v1 * tan1_[k + 1];
        lo_r1 += v1 * tan0_[k + 1];
      }
    }
    Row* r = rows + 4 * j;
    r[0] = {up_p0, up_q0, up_r0};
    r[1] = {lo_p0, lo_q0, lo_r0};
    r[2] = {up_p1, up_q1, up_r1};
    r[3] = {lo_p1, lo_q1, lo_r1};
  }
}

ToppraResult Toppra::solve(const RobotModel& model, const PathGrid& grid, bool exact) {
  const int n = grid.intervals();
  n_ = n;
  const std::size_t nodes = static_cast<std::size_t>(n) + 1;
  if (lo_.size() < nodes) {
    lo_.resize(nodes);
    hi_.resize(nodes);
    x_.resize(nodes);
    a_.resize(nodes);
    x_vel_.resize(nodes);
    tan0_.resize(nodes);
    tan1_.resize(nodes);
    up_rows_.resize(nodes * (kRowsPerStage + 1));
    all_rows_.resize(nodes * kRowsPerStage);
    grad_.resize(nodes);
    diag_.resize(nodes);
    off_.resize(nodes);
    step_.resize(nodes);
    trial_.resize(nodes);
    greedy_.resize(nodes);
    up_count_.resize(nodes);
  }
  for (int k = 0; k <= n; ++k) {
    double xv = kInf;
    for (int j = 0; j < kDof; ++j) {
      const double d = grid[k].dq[j];
      if (d != 0.0) xv = std::min(xv, model.velocity_limits[j] * model.velocity_limits[j] / (d * d));
    }
    x_vel_[k] = xv;
  }

  ToppraResult result = solve_pass(model, grid, false, exact);
  bool viscous = false;
  if (result.ok() && model.viscous.any())
    for (int k = 0; k <= n && !viscous; ++k) viscous = grid[k].v.any();
  if (!viscous) return result;

  // Conservative viscous passes, each linearised around the previous profile.
  if (saved_x_.size() < nodes) {
    saved_x_.resize(nodes);
    saved_a_.resize(nodes);
  }
  for (int pass = 0; pass < kViscousPasses; ++pass) {
    double peak = 0.0;
    for (int k = 0; k <= n; ++k) peak = std::max(peak, x_[k]);
    const double floor = 1e-4 * peak;
    for (int k = 0; k <= n; ++k) {
      const double xb = std::max(x_[k], floor);
      const double root = std::sqrt(xb);
      tan0_[k] = 0.5 * root;        // √x ≤ √x̄/2 + x/(2√x̄) for every x ≥ 0
      tan1_[k] = 0.5 / root;
    }
    // Keep the previous profile in case this pass is infeasible (too conservative).
    std::copy(x_.begin(), x_.begin() + n + 1, saved_x_.begin());
    std::copy(a_.begin(), a_.begin() + n, saved_a_.begin());
    const ToppraResult r = solve_pass(model, grid, true, exact);
    if (!r.ok()) {
      std::copy(saved_x_.begin(), saved_x_.begin() + n + 1, x_.begin());
      std::copy(saved_a_.begin(), saved_a_.begin() + n, a_.begin());
      break;
    }
    result = r;
  }
  return result;
}

ToppraResult Toppra::solve_pass(const RobotModel& model, const PathGrid& grid, bool with_viscous, bool exact) {
  const int n = grid.intervals();
  ToppraResult result;
  Row lower[kRowsPerStage + 1], upper[kRowsPerStage + 1];

  // Backward pass: K_N = {0}; K_k = {x ∈ [0, x_vel_k] : ∃ y ∈ K_k+1 satisfying stage k's rows}.
  lo_[n] = 0.0;
  hi_[n] = 0.0;
  for (int k = n - 1; k >= 0; --k) {
    Row* rows = &all_rows_[static_cast<std::size_t>(k) * kRowsPerStage];  // built in place, kept for the polish
    build_rows(model, grid, k, with_viscous, rows);
    const double ylo = lo_[k + 1], yhi = hi_[k + 1];
    const bool y_bounded = std::isfinite(yhi);
    double xl = 0.0, xu = x_vel_[k];
    bool empty = false;
    auto bound_x = [&](double e, double r, double scale) {  // e·x ≤ r
      if (e > 0.0) xu = std::min(xu, r / e);
      else if (e < 0.0) xl = std::max(xl, r / e);
      else if (r < -kSetSlack * scale) empty = true;
    };
    int nl = 0, nu = 0;
    Row* up = &up_rows_[static_cast<std::size_t>(k) * (kRowsPerStage + 1)];
    int n_up = 0;
    for (int i = 0; i < kRowsPerStage; ++i) {
      const Row& row = rows[i];
      const bool pure = row.p == 0.0 ||
                        (y_bounded && std::abs(row.p) * yhi <= kPureRow * (std::abs(row.r) + std::abs(row.q) * yhi));
      if (pure) {
        const double y_term = row.p == 0.0 ? 0.0 : std::max(row.p * ylo, row.p * yhi);
        bound_x(row.q, row.r - y_term, std::abs(row.r));
      } else if (row.p > 0.0) {
        upper[nu++] = row;
        up[n_up++] = row;
      } else {
        lower[nl++] = row;
      }
    }
    if (y_bounded) upper[nu++] = {1.0, 0.0, yhi};
    lower[nl++] = {-1.0, 0.0, -ylo};
    // Eliminate y: p_u·(lower row) − p_l·(upper row), both multipliers positive.
    for (int i = 0; i < nl; ++i)
      for (int j = 0; j < nu; ++j) {
        const Row& l = lower[i];
        const Row& u = upper[j];
        const double e = u.p * l.q - l.p * u.q;
        const double r = u.p * l.r - l.p * u.r;
        bound_x(e, r, std::abs(u.p * l.r) + std::abs(l.p * u.r));
      }
    up_count_[k] = n_up;
    if (!empty && xl > xu) {
      if (xl - xu <= kSetSlack * std::max(std::abs(xl), std::abs(xu))) xl = xu;
      else empty = true;
    }
    if (empty) {
      result.status = ToppraStatus::empty_set;
      result.stage = k;
      return result;
    }
    lo_[k] = xl;
    hi_[k] = xu;
  }
  if (lo_[0] > kSetSlack * hi_[0]) {
    result.status = ToppraStatus::not_startable;
    result.stage = 0;
    return result;
  }

  // Greedy forward pass: the largest reachable x_k+1 inside K_k+1.
  // The greedy profile is the pointwise maximum of all feasible profiles (hence optimal) when every
  // x_k+1 is set by K_k+1 or by a row that does not tighten as x_k grows (q ≤ 0): by induction no
  // feasible profile can exceed it anywhere. A binding row with q > 0 couples x_k and x_k+1 like a
  // bound on their sum; there the greedy choice can be beaten and the profile is polished below.
  x_[0] = 0.0;
  double peak = 0.0;
  bool pointwise_max = true;
  for (int k = 0; k < n; ++k) {
    const double x = x_[k];
    double y = hi_[k + 1];
    bool monotone = true;
    const Row* up = &up_rows_[static_cast<std::size_t>(k) * (kRowsPerStage + 1)];
    for (int i = 0; i < up_count_[k]; ++i) {
      const double bound = (up[i].r - up[i].q * x) / up[i].p;
      if (bound < y) {
        monotone = up[i].q <= 0.0 || bound >= y - 1e-12 * std::abs(y);
        y = bound;
      } else if (up[i].q <= 0.0 && bound <= y + 1e-12 * std::abs(y)) {
        monotone = true;  // a tie with a monotone row certifies the node just as well
      }
    }
    pointwise_max = pointwise_max && monotone;
    y = std::max(y, lo_[k + 1]);  // rounding only: K_k+1 is reachable from any x ∈ K_k
    if (!std::isfinite(y)) {
      result.status = ToppraStatus::unbounded;
      result.stage = k;
      return result;
    }
    x_[k + 1] = y;
    a_[k] = (y - x) * 0.5 * n;
    peak = std::max(peak, y);
  }
  if (exact && !pointwise_max && polish(n)) {
    result.polished = true;
    peak = 0.0;
    for (int k = 0; k < n; ++k) {
      a_[k] = (x_[k + 1] - x_[k]) * 0.5 * n;
      peak = std::max(peak, x_[k + 1]);
    }
  }
  const double two_ds = 2.0 / n;
  const double stall = kStall * std::sqrt(peak);
  double time = 0.0;
  for (int k = 0; k < n; ++k) {
    const double mean_root = std::sqrt(x_[k]) + std::sqrt(x_[k + 1]);
    if (!(mean_root > stall)) {
      result.status = ToppraStatus::stalled;
      result.stage = k;
      return result;
    }
    time += two_ds / mean_root;
  }
  result.status = ToppraStatus::ok;
  result.time = time;
  return result;
}

}  // namespace robotour

namespace robotour {

// Exact minimiser of T(x) = Σ 2Δs/(√x_k + √x_k+1) over the stage rows, by a primal log-barrier
// method started from the (feasible, nearly optimal) greedy profile. T is strictly convex and every
// row couples two neighbouring nodes, so each Newton system is tridiagonal (O(N) per step). The
// final duality gap is below 1e-11·T. Returns false (greedy profile kept) when no strictly feasible
// start exists near the greedy profile, e.g. where gravity alone sits on a bound.
bool Toppra::polish(int n) {
  const int m = n - 1;  // unknowns x_1..x_N−1
  if (m < 1) return true;
  const double ds = 1.0 / n;
  double* x = x_.data();  // x[0] = x[n] = 0 stay fixed
  auto row_slack = [&](const Row& r, int k, const double* v) { return r.r - r.p * v[k + 1] - r.q * v[k]; };
  // Barrier value at profile v; +inf outside the strictly feasible set. Σ log(slack) is taken as
  // the log of a running product renormalised with frexp: one log call instead of one per row.
  auto barrier = [&](const double* v, double t) {
    double time = 0.0, product = 1.0;
    long exponent = 0;
    auto take = [&](double slack) {
      product *= slack;
      int e;
      product = std::frexp(product, &e);
      exponent += e;
    };
    for (int k = 0; k < n; ++k) {
      time += 2.0 * ds / (std::sqrt(v[k]) + std::sqrt(v[k + 1]));
      const Row* rows = &all_rows_[static_cast<std::size_t>(k) * kRowsPerStage];
      for (int i = 0; i < kRowsPerStage; ++i) {
        const double sl = row_slack(rows[i], k, v);
        if (!(sl > 0.0)) return kInf;
        take(sl);
      }
    }
    for (int k = 1; k < n; ++k) {
      if (!(v[k] > 0.0)) return kInf;
      take(v[k]);
      if (std::isfinite(x_vel_[k])) {
        if (!(x_vel_[k] - v[k] > 0.0)) return kInf;
        take(x_vel_[k] - v[k]);
      }
    }
    return t * time - (std::log(product) + exponent * std::numbers::ln2);
  };
  // Largest step along d (d[i] ↔ node i + 1) keeping every slack positive, times 0.99.
  auto max_step = [&](const double* d) {
    double alpha = 1.0;
    auto limit = [&](double slack, double decrease) {
      if (decrease > 0.0) alpha = std::min(alpha, 0.99 * slack / decrease);
    };
    for (int k = 0; k < n; ++k) {
      const double dk = k > 0 ? d[k - 1] : 0.0, dk1 = k + 1 < n ? d[k] : 0.0;
      const Row* rows = &all_rows_[static_cast<std::size_t>(k) * kRowsPerStage];
      for (int i = 0; i < kRowsPerStage; ++i) limit(row_slack(rows[i], k, x), rows[i].p * dk1 + rows[i].q * dk);
    }
    for (int k = 1; k < n; ++k) {
      limit(x[k], -d[k - 1]);
      if (std::isfinite(x_vel_[k])) limit(x_vel_[k] - x[k], d[k - 1]);
    }
    return alpha;
  };
  // Strictly feasible start: the greedy profile pulled slightly towards x = 0.
  const double greedy_time = profile_time({x, static_cast<std::size_t>(n + 1)});
  std::copy(x, x + n + 1, greedy_.begin());
  bool started = false;
  for (double theta : {1.0 - 1e-3, 0.99, 0.9}) {
    for (int k = 0; k <= n; ++k) trial_[k] = theta * greedy_[k];
    if (std::isfinite(barrier(trial_.data(), 1.0))) {
      started = true;
      break;
    }
  }
  if (!started) return false;
  std::copy(trial_.begin(), trial_.begin() + n + 1, x);
  const int constraints = n * kRowsPerStage + 2 * m;
  double t = constraints / (1e-3 * greedy_time);  // duality gap ≈ the start's distance to the bounds
  for (int outer = 0; outer < 40; ++outer) {
    for (int newton = 0; newton < 30; ++newton) {
      // Gradient and tridiagonal Hessian of t·T − Σ log(slack); index i ↔ node i + 1.
      std::fill(grad_.begin(), grad_.begin() + m, 0.0);
      std::fill(diag_.begin(), diag_.begin() + m, 0.0);
      std::fill(off_.begin(), off_.begin() + m, 0.0);
      for (int k = 0; k < n; ++k) {
        const double u = std::sqrt(x[k]), w = std::sqrt(x[k + 1]), sum = u + w;
        if (k > 0) {
          grad_[k - 1] += t * (-ds / (u * sum * sum));
          diag_[k - 1] += t * ds * (0.5 / (u * u * u * sum * sum) + 1.0 / (u * u * sum * sum * sum));
        }
        if (k + 1 < n) {
          grad_[k] += t * (-ds / (w * sum * sum));
          diag_[k] += t * ds * (0.5 / (w * w * w * sum * sum) + 1.0 / (w * w * sum * sum * sum));
        }
        if (k > 0 && k + 1 < n) off_[k - 1] += t * ds / (u * w * sum * sum * sum);
        const Row* rows = &all_rows_[static_cast<std::size_t>(k) * kRowsPerStage];
        for (int i = 0; i < kRowsPerStage; ++i) {
          const double inv = 1.0 / row_slack(rows[i], k, x);
          const double cq = k > 0 ? rows[i].q * inv : 0.0, cp = k + 1 < n ? rows[i].p * inv : 0.0;
          if (k > 0) {
            grad_[k - 1] += cq;
            diag_[k - 1] += cq * cq;
          }
          if (k + 1 < n) {
            grad_[k] += cp;
            diag_[k] += cp * cp;
          }
          if (k > 0 && k + 1 < n) off_[k - 1] += cq * cp;
        }
      }
      for (int k = 1; k < n; ++k) {
        grad_[k - 1] -= 1.0 / x[k];
        diag_[k - 1] += 1.0 / (x[k] * x[k]);
        if (std::isfinite(x_vel_[k])) {
          const double inv = 1.0 / (x_vel_[k] - x[k]);
          grad_[k - 1] += inv;
          diag_[k - 1] += inv * inv;
        }
      }
      // Solve H d = −g (tridiagonal SPD: LDLᵀ sweep).
      for (int i = 0; i < m; ++i) step_[i] = -grad_[i];
      for (int i = 1; i < m; ++i) {
        const double l = off_[i - 1] / diag_[i - 1];
        diag_[i] -= l * off_[i - 1];
        step_[i] -= l * step_[i - 1];
      }
      step_[m - 1] /= diag_[m - 1];
      for (int i = m - 2; i >= 0; --i) step_[i] = (step_[i] - off_[i] * step_[i + 1]) / diag_[i];
      double decrement = 0.0;
      for (int i = 0; i < m; ++i) decrement -= grad_[i] * step_[i];
      if (!(decrement > 1e-8)) break;  // centred: the remaining error is ~decrement / t in T
      // Backtracking line search on the barrier function (it is +inf outside the domain).
      const double b0 = barrier(x, t);
      double alpha = max_step(step_.data());
      bool moved = false;
      for (int ls = 0; ls < 60; ++ls, alpha *= 0.5) {
        trial_[0] = 0.0;
        trial_[n] = 0.0;
        for (int i = 0; i < m; ++i) trial_[i + 1] = x[i + 1] + alpha * step_[i];
        // Armijo; below the resolution of b0 (t·T is large near the end) any non-increase will do.
        const double expected = 0.25 * alpha * decrement;
        const double b1 = barrier(trial_.data(), t);
        if (b1 <= b0 - expected || (expected < 1e-13 * std::abs(b0) && b1 <= b0)) {
          moved = true;
          break;
        }
      }
      if (!moved) break;
      std::copy(trial_.begin() + 1, trial_.begin() + n, x + 1);
      if (decrement < 1e-8) break;
    }
    if (constraints / t < 1e-11 * greedy_time) break;
    t *= 20.0;
  }
  if (profile_time({x, static_cast<std::size_t>(n + 1)}) > greedy_time) {  // never worse than greedy
    std::copy(greedy_.begin(), greedy_.begin() + n + 1, x);
    return false;
  }
  return true;
}

}  // namespace robotour
