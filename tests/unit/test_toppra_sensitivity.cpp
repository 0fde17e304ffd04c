// The exact slope gradient of the greedy TOPP-RA time (toppra_sensitivity.hpp): its value equals
// the greedy time of Toppra, and its gradient equals central finite differences of that time
// wherever the active branch structure does not change within the difference step.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "solvers/path/hermite_path.hpp"
#include "solvers/path/path_grid.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/toppra/toppra.hpp"
#include "solvers/toppra/toppra_sensitivity.hpp"

using namespace robotour;

namespace {

struct Greedy {
  bool ok = false;
  double time = 0.0;
  std::vector<Toppra::BoundSource> hi, lo;
  std::vector<std::int8_t> steps;
};

Greedy greedy(const RobotModel& model, const JointVec& qa, const JointVec& qb, const Slopes& u, int n, Toppra& toppra) {
  PathGrid grid;
  grid.compute(model, HermitePath(qa, qb, u), n);
  const ToppraResult r = toppra.solve(model, grid, false);
  Greedy g;
  g.ok = r.ok();
  g.time = r.time;
  g.hi.assign(toppra.hi_sources().begin(), toppra.hi_sources().end());
  g.lo.assign(toppra.lo_sources().begin(), toppra.lo_sources().end());
  g.steps.assign(toppra.step_sources().begin(), toppra.step_sources().end());
  return g;
}

PathGrid grid_of(const RobotModel& model, const JointVec& qa, const JointVec& qb, const Slopes& u, int n) {
  PathGrid grid;
  grid.compute(model, HermitePath(qa, qb, u), n);
  return grid;
}

bool same_structure(const Greedy& a, const Greedy& b) {
  auto same = [](const Toppra::BoundSource& x, const Toppra::BoundSource& y) {
    return x.kind == y.kind && x.lower == y.lower && x.upper == y.upper;
  };
  for (std::size_t k = 0; k < a.hi.size(); ++k)
    if (!same(a.hi[k], b.hi[k]) || !same(a.lo[k], b.lo[k])) return false;
  return a.steps == b.steps;
}

// A random task-like pair: the arm's three joints in the region of the task jobs, the wrist anywhere.
void random_pair(std::mt19937& rng, std::uniform_real_distribution<double>& uni, JointVec& qa, JointVec& qb) {
  qa.head(3) = Vec3(uni(rng) * 1.5, 0.4 + 0.5 * uni(rng), -1.2 + 0.6 * uni(rng));
  qb.head(3) = Vec3(uni(rng) * 1.5, 0.4 + 0.5 * uni(rng), -1.2 + 0.6 * uni(rng));
  for (int j = 3; j < qa.size(); ++j) {  // the wrist
    qa[j] = uni(rng);
    qb[j] = uni(rng);
  }
}

// Compares lane i of the exact gradient with the central difference of the greedy time over ±h.
// Returns false, comparing nothing, when a branch switches inside the step: T* is not
// differentiable there.
bool agrees_with_central_difference(const RobotModel& model, const JointVec& qa, const JointVec& qb, const Slopes& u,
                                    int n, const Greedy& g, double h, int i, double gradient, const std::string& what) {
  Slopes up = u, down = u;
  up[i] += h;
  down[i] -= h;
  Toppra t_up, t_down;
  const Greedy gu = greedy(model, qa, qb, up, n, t_up), gd = greedy(model, qa, qb, down, n, t_down);
  if (!gu.ok || !gd.ok || !same_structure(g, gu) || !same_structure(g, gd)) return false;
  const double fd = (gu.time - gd.time) / (2.0 * h);
  EXPECT_NEAR(gradient, fd, 1e-7 * (g.time + std::abs(fd))) << what << " lane " << i;
  return true;
}

std::vector<RobotModel> models() {
  RobotModel coulomb = make_elbow3();
  coulomb.coulomb = Vec3(0.5, 0.3, 0.2);  // piecewise constant along a path: its derivative is 0
  // Gravity off the base joint's axis: m, c, g depend on q_0, which the vertical arms' gradient
  // leaves out (toppra_sensitivity.cpp, differentiate_dynamics).
  RobotModel tilted = make_elbow3();
  tilted.gravity = Vec3(2.5, -1.0, -9.4);
  return {make_elbow3(), make_puma560(Vec3(0.3, -0.7, 1.1)), coulomb, make_puma560_6dof(), tilted};
}

}  // namespace

// The uncertified path (docs/transfer.md) and random ones, on the presets (the six-joint PUMA: 12 slopes) and N = 24 / 100.
TEST(ToppraSensitivity, ValueIsTheGreedyTimeAndGradientMatchesCentralDifferences) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  constexpr double kStep = 1e-6;  // relative to the slope scale: smooth T* is accurate to ~1e-10 there
  int compared = 0, kinked = 0;
  for (const RobotModel& model : models()) {
    for (int trial = 0; trial < 12; ++trial) {
      const int dof = model.dof();
      JointVec qa = joint_values({0.1, -0.4, 0.9}), qb = joint_values({0.9, 0.3, -0.2});
      Slopes u = slope_values({1.99, 1.73, -1.49, 2.0, -1.06, -0.41});
      if (trial > 0 || dof != 3) {
        qa = JointVec::Zero(dof);
        qb = JointVec::Zero(dof);
        random_pair(rng, uni, qa, qb);
        u = HermitePath::straight_slopes(qa, qb);
        for (double& v : u) v *= 1.0 + 0.8 * uni(rng);
        u[trial % (2 * dof)] += 1.5 * uni(rng);
      }
      const int n = trial % 2 ? 24 : 100;
      Toppra toppra;
      const Greedy g = greedy(model, qa, qb, u, n, toppra);
      if (!g.ok) continue;
      ToppraSensitivity sensitivity;
      double time = 0.0;
      Slopes grad{};
      ASSERT_TRUE(sensitivity.gradient(model, grid_of(model, qa, qb, u, n), toppra, time, grad)) << "trial " << trial;
      EXPECT_NEAR(time / g.time, 1.0, 1e-12) << "trial " << trial;
      double scale = 0.0;
      for (double v : u) scale = std::max(scale, std::abs(v));
      const double h = kStep * std::max(scale, 1.0);
      ASSERT_EQ(grad.size(), 2 * dof);
      for (int i = 0; i < 2 * dof; ++i) {
        if (agrees_with_central_difference(model, qa, qb, u, n, g, h, i, grad[i], "trial " + std::to_string(trial)))
          ++compared;
        else
          ++kinked;
      }
    }
  }
  EXPECT_GE(compared, 100) << kinked << " differences straddled a kink";
}

// A model with viscous friction has no branch-structure gradient: the call says so.
TEST(ToppraSensitivity, ViscousFrictionIsDeclined) {
  RobotModel model = make_elbow3();
  model.viscous = Vec3(0.4, 0.3, 0.2);
  const Vec3 qa(0.1, -0.4, 0.9), qb(0.9, 0.3, -0.2);
  const Slopes u = HermitePath::straight_slopes(qa, qb);
  Toppra toppra;
  ASSERT_TRUE(greedy(model, qa, qb, u, 50, toppra).ok);
  ToppraSensitivity sensitivity;
  double time = 0.0;
  Slopes grad{};
  EXPECT_FALSE(sensitivity.gradient(model, grid_of(model, qa, qb, u, 50), toppra, time, grad));
}

// Without Coulomb friction the pass takes the unperturbed dynamics from a fused grid instead of
// running the kernel on them again; on a grid from the reference RNEA (values ~1e-12 off the
// kernel's) it runs them itself. Both give the same gradient to the differences' accuracy.
TEST(ToppraSensitivity, FusedAndReferenceGridsGiveTheSameGradient) {
  for (const RobotModel& model : {make_elbow3(), make_puma560_6dof()}) {
    const int dof = model.dof();
    JointVec qa = JointVec::Zero(dof), qb = JointVec::Zero(dof);
    qa.head(3) = Vec3(0.1, 0.6, -0.9);
    qb.head(3) = Vec3(0.9, 0.3, -1.4);
    Slopes u = HermitePath::straight_slopes(qa, qb);
    u[0] += 0.4;
    const HermitePath path(qa, qb, u);
    PathGrid fused, reference;
    fused.compute(model, path, 60);
    reference.compute_reference(model, path, 60);
    Toppra toppra;
    ASSERT_TRUE(toppra.solve(model, fused, false).ok());
    ToppraSensitivity sensitivity;
    double t_fused = 0.0, t_reference = 0.0;
    Slopes g_fused, g_reference;
    ASSERT_TRUE(sensitivity.gradient(model, fused, toppra, t_fused, g_fused));
    ASSERT_TRUE(sensitivity.gradient(model, reference, toppra, t_reference, g_reference));
    EXPECT_NEAR(t_reference / t_fused, 1.0, 1e-11) << model.name;
    ASSERT_EQ(g_fused.size(), 2 * dof);
    EXPECT_LE((g_fused - g_reference).norm(), 1e-9 * g_fused.norm()) << model.name;
  }
}

// The richer path family (the cubic B-spline with k = 1..3 interior knots, and for three joints
// 7 and 9, the continuation's finest): the same pass gives the (2 + k)·dof parameter derivatives,
// the offsets' lanes included, equal to central differences of the greedy time where the branch
// structure holds; on the presets (joint 0 about gravity: its lanes folded into one kernel
// sample), Coulomb friction and the tilted gravity.
TEST(ToppraSensitivity, RicherFamilyGradientMatchesCentralDifferences) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  constexpr double kStep = 1e-6;
  // Trials 6 and 7, on three-joint models only: the families past the job key's kMaxInteriorKnots.
  constexpr int kTrials = 6, kThreeJointTrials = 8;
  int compared = 0, kinked = 0, offsets_compared = 0, many_knots_compared = 0;
  for (const RobotModel& model : models()) {
    for (int trial = 0; trial < (model.dof() == 3 ? kThreeJointTrials : kTrials); ++trial) {
      const int dof = model.dof();
      const int knots = trial < kTrials ? 1 + trial % kMaxInteriorKnots
                                        : (trial == kTrials ? 7 : HermitePath::max_interior_knots(dof));
      JointVec qa = JointVec::Zero(dof), qb = JointVec::Zero(dof);
      random_pair(rng, uni, qa, qb);
      Slopes u = HermitePath::with_interior_knots(HermitePath::straight_slopes(qa, qb), knots);
      for (int i = 2 * dof; i < u.size(); ++i) u[i] = 0.3 * uni(rng);  // offsets off the cubic
      const int n = (knots + 1) * (trial % 2 ? 12 : 40);  // the knots on nodes, or not:
      const int m = n + (trial == 5 ? 1 : 0);             // the node values are C2 either way
      Toppra toppra;
      const Greedy g = greedy(model, qa, qb, u, m, toppra);
      if (!g.ok) continue;
      ToppraSensitivity sensitivity;
      double time = 0.0;
      Slopes grad{};
      ASSERT_TRUE(sensitivity.gradient(model, grid_of(model, qa, qb, u, m), toppra, time, grad, nullptr, knots))
          << model.name << " trial " << trial;
      EXPECT_NEAR(time / g.time, 1.0, 1e-12);
      ASSERT_EQ(grad.size(), (2 + knots) * dof);
      double scale = 1.0;
      for (double v : u) scale = std::max(scale, std::abs(v));
      const double h = kStep * scale;
      for (int i = 0; i < grad.size(); ++i) {
        if (!agrees_with_central_difference(model, qa, qb, u, m, g, h, i, grad[i],
                                            model.name + " trial " + std::to_string(trial))) {
          ++kinked;
          continue;
        }
        ++compared;
        if (i >= 2 * dof) ++offsets_compared;
        if (knots > kMaxInteriorKnots) ++many_knots_compared;
      }
    }
  }
  EXPECT_GE(compared, 100) << kinked << " differences straddled a kink";
  EXPECT_GE(offsets_compared, 40);
  EXPECT_GE(many_knots_compared, 20);
}
