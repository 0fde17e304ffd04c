// TOPP-RA on the two-sided discretisation: closed-form double-integrator times, agreement with two
// independent solvers of the same discrete problem on random paths (Ipopt over the whole velocity
// profile for the time optimum; a hand-written dense simplex whose feasible profile bounds it),
// conservative viscous friction, and clean failures.
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "solvers/path/hermite_path.hpp"
#include "solvers/path/path_grid.hpp"
#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/toppra/toppra.hpp"
#include "solvers/transfer/transfer_nlp.hpp"
#include "tests/support/toppra_reference.hpp"

using namespace robotour;

// The joint count of the 3-joint arms (elbow3, puma560) used here.
constexpr int kArmDof = 3;

namespace {

// TOPP-RA time of the straight joint-space line qa → qb on N = n stages (expects a solution).
double straight_line_time(const RobotModel& model, const JointVec& qa, const JointVec& qb, int n) {
  const HermitePath path(qa, qb, HermitePath::straight_slopes(qa, qb));
  PathGrid grid;
  grid.compute(model, path, n);
  Toppra toppra;
  const ToppraResult r = toppra.solve(model, grid);
  EXPECT_TRUE(r.ok()) << to_string(r.status);
  return r.time;
}

// q1 alone on elbow3 with the arm pose fixed: M11 is constant, no gravity or Coriolis on q1, so
// the waist is a double integrator (joints 2 and 3 given unlimited torque for the centrifugal load).
struct WaistTurn {
  RobotModel model = make_elbow3();
  Vec3 qa{-0.6, 0.3, -0.8}, qb{0.6, 0.3, -0.8};
  double theta = 1.2;
  WaistTurn() {
    model.torque_limits[1] = model.torque_limits[2] = 1e7;
    model.velocity_limits = Vec3::Constant(1e3);
  }
  double acceleration() const { return model.torque_limits[0] / mass_matrix(model, qa)(0, 0); }
  double solve(int n) { return straight_line_time(model, qa, qb, n); }
};

// Maximises c·x subject to A x ≤ b, x ≥ 0, with b ≥ 0 (x = 0 feasible): dense tableau simplex,
// Bland's rule (no cycling). Independent of TOPP-RA: it sees the whole discretised problem at once.
std::vector<double> simplex_maximise(const std::vector<std::vector<double>>& A, const std::vector<double>& b,
                                     const std::vector<double>& c) {
  const int m = static_cast<int>(A.size()), n = static_cast<int>(c.size());
  std::vector<std::vector<double>> t(m + 1, std::vector<double>(n + m + 1, 0.0));
  std::vector<int> basis(m);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) t[i][j] = A[i][j];
    t[i][n + i] = 1.0;
    t[i][n + m] = b[i];
    basis[i] = n + i;
  }
  for (int j = 0; j < n; ++j) t[m][j] = -c[j];
  for (int iter = 0; iter < 100000; ++iter) {
    int enter = -1;
    for (int j = 0; j < n + m && enter < 0; ++j)
      if (t[m][j] < -1e-12) enter = j;
    if (enter < 0) break;
    int leave = -1;
    double best = 0.0;
    for (int i = 0; i < m; ++i)
      if (t[i][enter] > 1e-12) {
        const double ratio = t[i][n + m] / t[i][enter];
        if (leave < 0 || ratio < best - 1e-15 || (ratio <= best + 1e-15 && basis[i] < basis[leave])) {
          best = ratio;
          leave = i;
        }
      }
    if (leave < 0) ADD_FAILURE() << "LP unbounded";
    if (leave < 0) break;
    const double piv = t[leave][enter];
    for (double& v : t[leave]) v /= piv;
    for (int i = 0; i <= m; ++i)
      if (i != leave && t[i][enter] != 0.0) {
        const double f = t[i][enter];
        for (int j = 0; j <= n + m; ++j) t[i][j] -= f * t[leave][j];
      }
    basis[leave] = enter;
  }
  std::vector<double> x(n, 0.0);
  for (int i = 0; i < m; ++i)
    if (basis[i] < n) x[basis[i]] = t[i][n + m];
  return x;
}

// The constraints of the two-sided problem of docs/transfer.md as A x ≤ b in x_1..x_N−1 (x_0 = x_N = 0),
// written from the definition: τ_k = m_k a_k + c_k x_k + g_k and τ_k+1 = m_k+1 a_k + c_k+1 x_k+1
// + g_k+1 per interval, a_k = (x_k+1 − x_k)/(2Δs); velocity rows max_j (q'_j/q̇_b,j)² x_k ≤ 1.
struct DiscreteProblem {
  std::vector<std::vector<double>> A;
  std::vector<double> b;
};

DiscreteProblem discrete_problem(const RobotModel& model, const PathGrid& grid) {
  const int n = grid.intervals();
  const double ds = grid.ds();
  DiscreteProblem prob;
  auto& A = prob.A;
  auto& b = prob.b;
  auto var = [](int node) { return node - 1; };  // column of x_node; nodes 0 and N are fixed at 0
  for (int k = 0; k < n; ++k)
    for (int end = 0; end < 2; ++end) {
      const PathPoint& p = grid[k + end];
      for (int j = 0; j < kArmDof; ++j)
        for (int side = -1; side <= 1; side += 2) {
          // side·τ ≤ τ_b with a = (x_k+1 − x_k)/(2Δs)
          std::vector<double> row(n - 1, 0.0);
          const double ca = side * p.m[j] / (2.0 * ds);
          const double cx = side * p.c[j];
          if (k + 1 < n) row[var(k + 1)] += ca + (end == 1 ? cx : 0.0);
          if (k > 0) row[var(k)] += -ca + (end == 0 ? cx : 0.0);
          A.push_back(row);
          b.push_back(model.torque_limits[j] - side * p.g[j]);
        }
    }
  for (int k = 1; k < n; ++k) {
    std::vector<double> row(n - 1, 0.0);
    const double d2 = grid[k].dq.cwiseProduct(grid[k].dq).cwiseQuotient(model.velocity_limits.cwiseProduct(model.velocity_limits)).maxCoeff();
    if (d2 == 0.0) continue;
    row[var(k)] = d2;  // max_j (q'_j / q̇_b,j)² x_k ≤ 1
    A.push_back(row);
    b.push_back(1.0);
  }
  return prob;
}

// Maximises Σ x_k: equals the time optimum when a pointwise-maximal feasible profile exists.
std::vector<double> lp_profile(const DiscreteProblem& prob, int n) {
  std::vector<double> x = simplex_maximise(prob.A, prob.b, std::vector<double>(n - 1, 1.0));
  x.insert(x.begin(), 0.0);
  x.push_back(0.0);
  return x;
}

// Minimum time over the same constraints, solved directly by Ipopt (exact gradient and
// tridiagonal Hessian of T = Σ 2Δs/(√x_k + √x_k+1), dense constant constraint Jacobian).
class VelocityProfileNlp : public Ipopt::TNLP {
 public:
  VelocityProfileNlp(const DiscreteProblem& prob, int n, std::vector<double> start)
      : prob_(prob), n_(n), start_(std::move(start)) {}
  std::vector<double> solution;

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = n_ - 1;
    m = static_cast<int>(prob_.A.size());
    nnz_jac = m * n;
    nnz_h = 2 * n - 1;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m, Ipopt::Number* gl,
                       Ipopt::Number* gu) override {
    for (int i = 0; i < n; ++i) {
      xl[i] = 1e-12;
      xu[i] = 1e19;
    }
    for (int r = 0; r < m; ++r) {
      gl[r] = -1e19;
      gu[r] = prob_.b[r];
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*, Ipopt::Index,
                          bool, Ipopt::Number*) override {
    for (int i = 0; i < n; ++i) x[i] = start_[i + 1];
    return true;
  }
  double node(const Ipopt::Number* x, int k) const { return k == 0 || k == n_ ? 0.0 : x[k - 1]; }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = 0.0;
    for (int k = 0; k < n_; ++k) f += 2.0 / n_ / (std::sqrt(node(x, k)) + std::sqrt(node(x, k + 1)));
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    std::fill(g, g + n, 0.0);
    const double ds = 1.0 / n_;
    for (int k = 0; k < n_; ++k) {
      const double u = std::sqrt(node(x, k)), w = std::sqrt(node(x, k + 1)), s = u + w;
      if (k > 0) g[k - 1] -= ds / (u * s * s);
      if (k + 1 < n_) g[k] -= ds / (w * s * s);
    }
    return true;
  }
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    for (int r = 0; r < m; ++r) {
      g[r] = 0.0;
      for (int i = 0; i < n; ++i) g[r] += prob_.A[r][i] * x[i];
    }
    return true;
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Index m, Ipopt::Index, Ipopt::Index* row,
                  Ipopt::Index* col, Ipopt::Number* v) override {
    int e = 0;
    for (int r = 0; r < m; ++r)
      for (int i = 0; i < n; ++i, ++e) {
        if (v) v[e] = prob_.A[r][i];
        else {
          row[e] = r;
          col[e] = i;
        }
      }
    return true;
  }
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number sigma, Ipopt::Index, const Ipopt::Number*,
              bool, Ipopt::Index, Ipopt::Index* row, Ipopt::Index* col, Ipopt::Number* v) override {
    if (!v) {
      for (int i = 0; i < n; ++i) row[i] = col[i] = i;
      for (int i = 0; i + 1 < n; ++i) {
        row[n + i] = i + 1;
        col[n + i] = i;
      }
      return true;
    }
    std::fill(v, v + 2 * n - 1, 0.0);
    const double ds = 1.0 / n_;
    for (int k = 0; k < n_; ++k) {
      const double u = std::sqrt(node(x, k)), w = std::sqrt(node(x, k + 1)), s = u + w;
      if (k > 0) v[k - 1] += sigma * ds * (0.5 / (u * u * u * s * s) + 1.0 / (u * u * s * s * s));
      if (k + 1 < n_) v[k] += sigma * ds * (0.5 / (w * w * w * s * s) + 1.0 / (w * w * s * s * s));
      if (k > 0 && k + 1 < n_) v[n + k - 1] += sigma * ds / (u * w * s * s * s);
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solution.assign(n_ + 1, 0.0);
    for (int i = 0; i < n; ++i) solution[i + 1] = x[i];
  }

 private:
  const DiscreteProblem& prob_;
  int n_;
  std::vector<double> start_;
};

std::vector<double> ipopt_min_time_profile(const DiscreteProblem& prob, int n, const std::vector<double>& start) {
  const std::lock_guard<std::mutex> lock(ipopt_mutex());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetNumericValue("tol", 1e-12);
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("jac_d_constant", "yes");
  EXPECT_EQ(app->Initialize(""), Ipopt::Solve_Succeeded);
  Ipopt::SmartPtr<VelocityProfileNlp> nlp = new VelocityProfileNlp(prob, n, start);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  EXPECT_TRUE(status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level) << status;
  return nlp->solution;
}

}  // namespace

TEST(Toppra, WaistBangBangTimeIsExact) {
  WaistTurn w;
  const double exact = 2.0 * std::sqrt(w.theta / w.acceleration());
  for (int n : {50, 200, 1000}) EXPECT_NEAR(w.solve(n) / exact, 1.0, 1e-9) << "N = " << n;
  EXPECT_NEAR(w.solve(1001) / exact, 1.0, 1e-4);  // the peak falls between nodes
}

TEST(Toppra, WaistTrapezoidTimeConvergesWithN) {
  WaistTurn w;
  w.model.velocity_limits[0] = 3.0;
  const double a = w.acceleration(), v = 3.0;
  ASSERT_GT(w.theta, v * v / a);  // the speed limit binds
  const double exact = w.theta / v + v / a;
  double previous = 1.0;
  for (int n : {25, 100, 400, 2000}) {
    const double err = std::abs(w.solve(n) / exact - 1.0);
    EXPECT_LE(err, previous + 1e-12) << "N = " << n;
    previous = err;
  }
  EXPECT_LT(previous, 1e-4);
}

TEST(Toppra, AgreesWithDenseLpOnRandomPaths) {
  const RobotModel model = make_elbow3();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 16; ++trial) {
    const Vec3 qa(u(rng) * 1.5, 0.4 + 0.5 * u(rng), -1.2 + 0.6 * u(rng));
    const Vec3 qb(u(rng) * 1.5, 0.4 + 0.5 * u(rng), -1.2 + 0.6 * u(rng));
    Slopes s = HermitePath::straight_slopes(qa, qb);
    for (double& v : s) v *= 1.0 + 0.8 * u(rng);
    s[trial % 6] += 1.5 * u(rng);
    const HermitePath path(qa, qb, s);
    PathGrid grid;
    const int n = 24;
    grid.compute(model, path, n);
    bool gravity_ok = true;
    for (int k = 0; k <= n; ++k) gravity_ok = gravity_ok && (grid[k].g.cwiseAbs().array() < model.torque_limits.array()).all();
    if (!gravity_ok) continue;
    Toppra toppra;
    const ToppraResult r = toppra.solve(model, grid);
    ASSERT_TRUE(r.ok()) << to_string(r.status) << " at " << r.stage;
    const DiscreteProblem prob = discrete_problem(model, grid);
    // The dense LP's profile is feasible, so the exact time optimum can only be faster.
    const std::vector<double> lp = lp_profile(prob, n);
    EXPECT_LE(r.time, profile_time(lp) * (1.0 + 1e-9)) << "trial " << trial;
    // Ipopt on the whole velocity profile, started from the LP vertex (a different point).
    std::vector<double> start = lp;
    for (double& v : start) v = 0.5 * v + 1e-3;
    const std::vector<double> opt = ipopt_min_time_profile(prob, n, start);
    ASSERT_EQ(opt.size(), static_cast<std::size_t>(n + 1));
    EXPECT_NEAR(r.time / profile_time(opt), 1.0, 1e-6) << "trial " << trial;
    for (int k = 0; k <= n; ++k) EXPECT_NEAR(toppra.x()[k], opt[k], 1e-5 * (1.0 + opt[k])) << "trial " << trial << " node " << k;
    ++compared;
  }
  EXPECT_GE(compared, 8);
}

TEST(Toppra, ProfileMeetsEveryTwoSidedConstraint) {
  const RobotModel model = make_elbow3();
  const Vec3 qa(-0.5, 0.48, -1.48), qb(0.5, 0.93, -1.52);
  const HermitePath path(qa, qb, slope_values({0.6, 1.2, -2.1, 0.6, -0.8, 2.0}));
  PathGrid grid;
  grid.compute(model, path, 50);
  Toppra toppra;
  ASSERT_TRUE(toppra.solve(model, grid).ok());
  const auto x = toppra.x();
  const auto a = toppra.a();
  EXPECT_EQ(x.front(), 0.0);
  EXPECT_EQ(x.back(), 0.0);
  for (int k = 0; k < 50; ++k) {
    EXPECT_NEAR(x[k + 1], x[k] + 2.0 * a[k] * grid.ds(), 1e-9 * (1.0 + x[k]));
    for (int end = 0; end < 2; ++end) {
      const PathPoint& p = grid[k + end];
      const double xe = x[k + end];
      for (int j = 0; j < kArmDof; ++j) {
        EXPECT_LE(std::abs(p.m[j] * a[k] + p.c[j] * xe + p.g[j]) / model.torque_limits[j], 1.0 + 1e-9);
        EXPECT_LE(std::abs(p.dq[j]) * std::sqrt(xe) / model.velocity_limits[j], 1.0 + 1e-9);
      }
    }
  }
}

TEST(Toppra, ViscousFrictionIsHandledConservatively) {
  RobotModel model = make_elbow3();
  model.viscous = Vec3(6.0, 8.0, 4.0);
  model.coulomb = Vec3(2.0, 3.0, 1.0);
  const Vec3 qa(-0.6, 0.2, -0.9), qb(0.8, 0.7, -1.4);
  const HermitePath path(qa, qb, HermitePath::straight_slopes(qa, qb));
  PathGrid grid;
  grid.compute(model, path, 60);
  Toppra toppra;
  const ToppraResult r = toppra.solve(model, grid);
  ASSERT_TRUE(r.ok());
  double worst = 0.0;
  for (int k = 0; k < 60; ++k)
    for (int end = 0; end < 2; ++end) {
      const PathPoint& p = grid[k + end];
      const double xe = toppra.x()[k + end];
      for (int j = 0; j < kArmDof; ++j) {
        const double tau = p.m[j] * toppra.a()[k] + p.c[j] * xe + p.v[j] * std::sqrt(xe) + p.g[j];
        worst = std::max(worst, std::abs(tau) / model.torque_limits[j]);
      }
    }
  EXPECT_LE(worst, 1.0 + 1e-9);  // exact friction at every node: the linearisation is conservative
  EXPECT_GT(worst, 0.97);        // ... and not wastefully so
  // Friction makes the robot slower than without it.
  RobotModel frictionless = model;
  frictionless.viscous.setZero();
  frictionless.coulomb.setZero();
  grid.compute(frictionless, path, 60);
  const ToppraResult r0 = toppra.solve(frictionless, grid);
  ASSERT_TRUE(r0.ok());
  EXPECT_GT(r.time, r0.time);
}

TEST(Toppra, GravityBeyondTheBoundIsInfeasible) {
  RobotModel model = make_elbow3();
  model.torque_limits[1] = 30.0;  // far below the shoulder's gravity load
  const Vec3 qa(-0.5, 0.0, -0.3), qb(0.5, 0.2, -0.3);
  const HermitePath path(qa, qb, HermitePath::straight_slopes(qa, qb));
  PathGrid grid;
  grid.compute(model, path, 40);
  Toppra toppra;
  const ToppraResult r = toppra.solve(model, grid);
  EXPECT_FALSE(r.ok());
  EXPECT_GE(r.stage, 0);
  EXPECT_LT(r.stage, 40);
}

TEST(Toppra, ExtremePathsNeverCrashOrReturnNaN) {
  const RobotModel model = make_elbow3();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PathGrid grid;
  Toppra toppra;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 qa(u(rng) * 2.5, u(rng) * 1.5, u(rng) * 2.5), qb(u(rng) * 2.5, u(rng) * 1.5, u(rng) * 2.5);
    Slopes s(6);  // a 3-joint arm
    for (double& v : s) v = 12.0 * u(rng);
    if (trial % 5 == 0) s.setZero();                          // stops at both ends with zero slope
    if (trial % 7 == 0) s = HermitePath::straight_slopes(qa, qb);
    const HermitePath path(qa, qb, s);
    grid.compute(model, path, 30 + trial % 20);
    const ToppraResult r = toppra.solve(model, grid);
    if (r.ok()) {
      EXPECT_TRUE(std::isfinite(r.time) && r.time > 0.0);
    } else {
      EXPECT_GE(r.stage, 0);
    }
  }
}

// The fused path-dynamics kernel (PathGrid::compute) leaves TOPP-RA where the reference RNEA grid
// (compute_reference) puts it: same status, T to 1e-12 relative, on both presets with payload and
// friction, greedy and exact.
TEST(Toppra, FusedGridGivesTheReferenceTime) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<RobotModel> models = {make_elbow3(), make_puma560(Vec3(0.3, -0.7, 1.1))};
  for (int i = 0; i < 2; ++i) {
    RobotModel m = models[i];
    m.add_payload(1.5);
    m.viscous = Vec3(2.0, 3.0, 1.0);
    m.coulomb = Vec3(1.0, 2.0, 0.5);
    models.push_back(m);
  }
  PathGrid fused, reference;
  Toppra toppra;
  int solved = 0;
  for (const RobotModel& model : models)
    for (int trial = 0; trial < 60; ++trial) {
      const Vec3 qa(u(rng) * 1.5, 0.4 + 0.5 * u(rng), -1.2 + 0.6 * u(rng));
      const Vec3 qb(u(rng) * 1.5, 0.4 + 0.5 * u(rng), -1.2 + 0.6 * u(rng));
      Slopes s = HermitePath::straight_slopes(qa, qb);
      for (double& v : s) v = v * (1.0 + 0.8 * u(rng)) + 0.5 * u(rng);
      const HermitePath path(qa, qb, s);
      const int n = 20 + trial % 90;
      fused.compute(model, path, n);
      reference.compute_reference(model, path, n);
      for (bool exact : {false, true}) {
        const ToppraResult a = toppra.solve(model, fused, exact);
        const ToppraResult b = toppra.solve(model, reference, exact);
        ASSERT_EQ(a.status, b.status) << model.name << " trial " << trial;
        if (!a.ok()) continue;
        EXPECT_NEAR(a.time / b.time, 1.0, 1e-12) << model.name << " trial " << trial << " exact " << exact;
        ++solved;
      }
    }
  EXPECT_GE(solved, 200);
}

// The uncertified path (docs/transfer.md), whose greedy profile is not certified optimal: the
// solver's polish (primal–dual) gives the same time as the barrier polish alone (the reference of
// tests/support/toppra_reference.hpp; 1e-9) and as Ipopt on the whole velocity profile (1e-6), and it beats
// the greedy profile.
TEST(Toppra, PrimalDualPolishMatchesBarrierAndIpopt) {
  const RobotModel model = make_elbow3();
  const HermitePath path(Vec3(0.1, -0.4, 0.9), Vec3(0.9, 0.3, -0.2), slope_values({1.99, 1.73, -1.49, 2.0, -1.06, -0.41}));
  PathGrid grid;
  for (int n : {50, 100, 200}) {
    grid.compute(model, path, n);
    Toppra toppra;
    const ToppraResult greedy = toppra.solve(model, grid, false);
    const ToppraResult pd = toppra.solve(model, grid, true);
    const std::vector<double> pd_x(toppra.x().begin(), toppra.x().end());
    Toppra reference = ToppraReference::barrier_polish();
    const ToppraResult barrier = reference.solve(model, grid, true);
    ASSERT_TRUE(greedy.ok() && pd.ok() && barrier.ok()) << "N = " << n;
    EXPECT_TRUE(pd.polished && barrier.polished) << "N = " << n;
    EXPECT_LT(pd.time, greedy.time) << "N = " << n;
    if (n == 50) {
      EXPECT_LT(pd.time, greedy.time * (1.0 - 1e-5));  // 3e-5 on this path
    }
    EXPECT_NEAR(pd.time / barrier.time, 1.0, 1e-9) << "N = " << n;
    for (int k = 0; k <= n; ++k) EXPECT_NEAR(pd_x[k], reference.x()[k], 1e-6 * (1.0 + reference.x()[k])) << "node " << k;
    if (n == 50) {
      const DiscreteProblem prob = discrete_problem(model, grid);
      std::vector<double> start = pd_x;
      for (double& v : start) v = 0.9 * v + 1e-3;
      const std::vector<double> opt = ipopt_min_time_profile(prob, n, start);
      EXPECT_NEAR(pd.time / profile_time(opt), 1.0, 1e-6);
    }
  }
}

// Wherever the polish triggers on random bent paths (both presets, with and without friction),
// the primal–dual polish agrees with the barrier polish to 1e-9 in T.
TEST(Toppra, PrimalDualPolishMatchesBarrierOnRandomPaths) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<RobotModel> models = {make_elbow3(), make_puma560(Vec3(0.3, -0.7, 1.1))};
  RobotModel rough = make_elbow3();
  rough.viscous = Vec3(2.0, 3.0, 1.0);
  rough.coulomb = Vec3(1.0, 2.0, 0.5);
  models.push_back(rough);
  PathGrid grid;
  Toppra pd;
  Toppra barrier = ToppraReference::barrier_polish();
  int polished = 0;
  for (const RobotModel& model : models)
    for (int trial = 0; trial < 150; ++trial) {
      const Vec3 qa(u(rng) * 1.5, 0.4 + 0.5 * u(rng), -1.2 + 0.6 * u(rng));
      const Vec3 qb(u(rng) * 1.5, 0.4 + 0.5 * u(rng), -1.2 + 0.6 * u(rng));
      Slopes s(6);  // a 3-joint arm
      for (double& v : s) v = 2.0 * u(rng);
      grid.compute(model, HermitePath(qa, qb, s), 30 + trial % 40);
      const ToppraResult a = pd.solve(model, grid), b = barrier.solve(model, grid);
      ASSERT_EQ(a.status, b.status);
      if (!a.ok() || !b.polished) continue;
      EXPECT_NEAR(a.time / b.time, 1.0, 1e-9) << model.name << " trial " << trial;
      ++polished;
    }
  EXPECT_GE(polished, 20);
  std::printf("polished profiles compared: %d\n", polished);
}

// The envelope (Newton) elimination of the backward pass gives Fourier–Motzkin's controllable
// sets: same status and failing stage, T to 1e-12, on ordinary and extreme random paths, both
// presets, with friction and payload, greedy and exact.
TEST(Toppra, EnvelopeEliminationMatchesFourierMotzkin) {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<RobotModel> models = {make_elbow3(), make_puma560(Vec3(0.3, -0.7, 1.1))};
  for (int i = 0; i < 2; ++i) {
    RobotModel m = models[i];
    m.add_payload(3.0);
    m.viscous = Vec3(4.0, 6.0, 2.0);
    m.coulomb = Vec3(2.0, 3.0, 1.0);
    models.push_back(m);
  }
  PathGrid grid;
  Toppra envelope, pairs = ToppraReference::fourier_motzkin();
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  int solved = 0, failed = 0, near_stall = 0;
  for (const RobotModel& model : models)
    for (int trial = 0; trial < 150; ++trial) {
      const bool extreme = trial % 3 == 0;
      const Vec3 qa = extreme ? Vec3(u(rng) * 2.5, u(rng) * 1.5, u(rng) * 2.5)
                              : Vec3(u(rng) * 1.5, 0.4 + 0.5 * u(rng), -1.2 + 0.6 * u(rng));
      const Vec3 qb = extreme ? Vec3(u(rng) * 2.5, u(rng) * 1.5, u(rng) * 2.5)
                              : Vec3(u(rng) * 1.5, 0.4 + 0.5 * u(rng), -1.2 + 0.6 * u(rng));
      Slopes s(6);  // a 3-joint arm
      for (double& v : s) v = (extreme ? 12.0 : 2.0) * u(rng);
      if (trial % 10 == 1) s.setZero();
      grid.compute(model, HermitePath(qa, qb, s), 20 + trial % 90);
      bool stalls = false;
      for (bool exact : {false, true}) {
        const ToppraResult a = envelope.solve(model, grid, exact), b = pairs.solve(model, grid, exact);
        ASSERT_EQ(a.status, b.status) << model.name << " trial " << trial;
        ASSERT_EQ(a.stage, b.stage) << model.name << " trial " << trial;
        if (!a.ok()) {
          ++failed;
          continue;
        }
        // A profile that touches zero speed inside the path (gravity or Coulomb friction right at
        // a torque bound) is ill-conditioned: x_k = 0 or 1e-18 is rounding, √x_k is not, and the
        // polish cannot start from x_k = 0 exactly. Such profiles are compared at 1e-8 greedy.
        if (!exact) {  // judged on the greedy profile (the polish may lift the stall)
          double peak = 0.0, lowest = kInfinity;
          for (int k = 0; k <= grid.intervals(); ++k) peak = std::max(peak, pairs.x()[k]);
          for (int k = 1; k < grid.intervals(); ++k) lowest = std::min(lowest, pairs.x()[k]);
          stalls = lowest < 1e-12 * peak;
        }
        if (stalls) {
          if (!exact) {
            EXPECT_NEAR(a.time / b.time, 1.0, 1e-8) << model.name << " trial " << trial;
          }
          ++near_stall;
          continue;
        }
        EXPECT_NEAR(a.time / b.time, 1.0, 1e-12) << model.name << " trial " << trial << " exact " << exact;
        ++solved;
      }
    }
  EXPECT_GE(solved, 400);
  std::printf("envelope vs Fourier-Motzkin: %d solved, %d failed alike, %d near-stall\n", solved, failed, near_stall);
}

// The analytic single-joint cases on the six-joint PUMA 560: the waist (joint 1) or the wrist
// swivel (joint 6) turns alone. Neither feels gravity (a vertical axis; link 6's centre of mass
// lies on its axis) and neither's diagonal inertia M_jj changes along its own motion, so with the
// other joints' bounds out of the way the minimum time is bang-bang, 2√(θ/a) with a = τ_j / M_jj,
// or a trapezoid θ/v + v/a once the speed bound v binds.
namespace {
struct SixJointTurn {
  RobotModel model = make_puma560_6dof();
  int joint;
  JointVec qa, qb;
  double theta = 1.2;
  explicit SixJointTurn(int j) : joint(j) {
    qa = joint_values({0.3, 0.5, -1.9, 0.4, 0.8, -0.6});
    qb = qa;
    qb[joint] += theta;
    for (int i = 0; i < 6; ++i)
      if (i != joint) model.torque_limits[i] = 1e7;
    model.velocity_limits = JointVec::Constant(6, 1e3);
  }
  double acceleration() const { return model.torque_limits[joint] / mass_matrix(model, qa)(joint, joint); }
  double solve(int n) { return straight_line_time(model, qa, qb, n); }
};
}  // namespace

TEST(ToppraSixJoints, SingleJointBangBangTimeIsExact) {
  for (int joint : {0, 5}) {
    SixJointTurn w(joint);
    EXPECT_NEAR(mass_matrix(w.model, w.qa)(joint, joint), mass_matrix(w.model, w.qb)(joint, joint),
                1e-12 * mass_matrix(w.model, w.qa)(joint, joint));
    EXPECT_NEAR(gravity_torques(w.model, w.qa)[joint], 0.0, 1e-12);
    const double exact = 2.0 * std::sqrt(w.theta / w.acceleration());
    for (int n : {50, 200, 1000}) EXPECT_NEAR(w.solve(n) / exact, 1.0, 1e-9) << "joint " << joint + 1 << " N = " << n;
  }
}

TEST(ToppraSixJoints, SingleJointTrapezoidTimeConvergesWithN) {
  for (int joint : {0, 5}) {
    SixJointTurn w(joint);
    const double a = w.acceleration(), v = std::sqrt(w.theta * a) / 2.0;  // binds: v² / a < θ
    w.model.velocity_limits[joint] = v;
    const double exact = w.theta / v + v / a;
    double previous = 1.0;
    for (int n : {25, 100, 400, 2000}) {
      const double err = std::abs(w.solve(n) / exact - 1.0);
      EXPECT_LE(err, previous + 1e-12) << "joint " << joint + 1 << " N = " << n;
      previous = err;
    }
    EXPECT_LT(previous, 1e-4) << "joint " << joint + 1;
  }
}
