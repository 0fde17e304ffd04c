// Robot-layer kernels for both presets: RNEA (double and forward-mode AutoDiff over q and q̇),
// path dynamics (three RNEA channels sharing one set of rotations, and the fused batched kernel),
// the mass matrix, and inverse kinematics (closed form; numerical on a chain outside the elbow
// family).
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <random>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/fused_path_dynamics.hpp"
#include "solvers/robot/ik.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/presets.hpp"

using namespace robotour;

// The joint count of the 3-joint arms (elbow3, puma560) used here.
constexpr int kArmDof = 3;

namespace {
constexpr int kStates = 256;  // cycled through so no call sees a constant input

RobotModel preset(int which) { return which == 0 ? make_elbow3() : make_puma560(); }

struct States {
  std::vector<Vec3> q, qd, qdd;
};
States random_states(unsigned seed) {
  States s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < kStates; ++k) {
    s.q.emplace_back(3 * u(rng), 3 * u(rng), 3 * u(rng));
    s.qd.emplace_back(3 * u(rng), 3 * u(rng), 3 * u(rng));
    s.qdd.emplace_back(10 * u(rng), 10 * u(rng), 10 * u(rng));
  }
  return s;
}

// Tip positions of random in-limit configurations: reachable targets.
std::vector<Vec3> reachable_targets(const RobotModel& m, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Vec3> out;
  for (int k = 0; k < kStates; ++k) {
    Vec3 q;
    for (int i = 0; i < kArmDof; ++i) q[i] = std::uniform_real_distribution<double>(m.lower[i], m.upper[i])(rng);
    out.push_back(tip_position(m, q));
  }
  return out;
}

void label(benchmark::State& state) { state.SetLabel(state.range(0) == 0 ? "elbow3" : "puma560"); }
}  // namespace

static void BM_RneaDouble(benchmark::State& state) {
  const RobotModel m = preset(static_cast<int>(state.range(0)));
  const States s = random_states(1);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rnea<double>(m, s.q[k], s.qd[k], s.qdd[k]));
    k = (k + 1) % kStates;
  }
  label(state);
}
BENCHMARK(BM_RneaDouble)->Arg(0)->Arg(1);

static void BM_RneaAutoDiff(benchmark::State& state) {  // τ and its 3×6 Jacobian wrt (q, q̇)
  using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
  const RobotModel m = preset(static_cast<int>(state.range(0)));
  const States s = random_states(2);
  int k = 0;
  for (auto _ : state) {
    Vec3T<Ad> q, qd, qdd;
    for (int i = 0; i < kArmDof; ++i) {
      q[i] = Ad(s.q[k][i], 6, i);
      qd[i] = Ad(s.qd[k][i], 6, kArmDof + i);
      qdd[i] = Ad(s.qdd[k][i]);
    }
    benchmark::DoNotOptimize(rnea<Ad>(m, q, qd, qdd));
    k = (k + 1) % kStates;
  }
  label(state);
}
BENCHMARK(BM_RneaAutoDiff)->Arg(0)->Arg(1);

static void BM_PathDynamics(benchmark::State& state) {
  const RobotModel m = preset(static_cast<int>(state.range(0)));
  const States s = random_states(3);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(path_dynamics(m, s.q[k], s.qd[k], s.qdd[k]));
    k = (k + 1) % kStates;
  }
  label(state);
}
BENCHMARK(BM_PathDynamics)->Arg(0)->Arg(1);

// The fused batched kernel on the same kind of states, all kStates points per call; the time is
// reported per point (items/s inverted), comparable with BM_PathDynamics.
static void BM_FusedPathDynamics(benchmark::State& state) {
  const RobotModel m = preset(static_cast<int>(state.range(0)));
  const States s = random_states(3);
  std::vector<double> soa(9 * kStates);  // q, q', q'' in, m, c, g out: 3 joints each
  std::vector<double> out(9 * kStates);
  PathSamplesSoa in;
  PathTermsSoa terms;
  for (int j = 0; j < kArmDof; ++j) {
    for (int k = 0; k < kStates; ++k) {
      soa[(3 * j + 0) * kStates + k] = s.q[k][j];
      soa[(3 * j + 1) * kStates + k] = s.qd[k][j];
      soa[(3 * j + 2) * kStates + k] = s.qdd[k][j];
    }
    in.q[j] = &soa[(3 * j + 0) * kStates];
    in.dq[j] = &soa[(3 * j + 1) * kStates];
    in.ddq[j] = &soa[(3 * j + 2) * kStates];
    terms.m[j] = &out[(3 * j + 0) * kStates];
    terms.c[j] = &out[(3 * j + 1) * kStates];
    terms.g[j] = &out[(3 * j + 2) * kStates];
  }
  const FusedPathDynamics kernel(m);
  for (auto _ : state) {
    kernel.evaluate(in, kStates, terms);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["per_point"] = benchmark::Counter(static_cast<double>(state.iterations()) * kStates,
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  label(state);
}
BENCHMARK(BM_FusedPathDynamics)->Arg(0)->Arg(1);

static void BM_MassMatrix(benchmark::State& state) {
  const RobotModel m = preset(static_cast<int>(state.range(0)));
  const States s = random_states(4);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(mass_matrix(m, s.q[k]));
    k = (k + 1) % kStates;
  }
  label(state);
}
BENCHMARK(BM_MassMatrix)->Arg(0)->Arg(1);

static void BM_SolveIkClosedForm(benchmark::State& state) {
  const RobotModel m = preset(static_cast<int>(state.range(0)));
  const std::vector<Vec3> targets = reachable_targets(m, 5);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve_ik(m, targets[k]));
    k = (k + 1) % kStates;
  }
  label(state);
}
BENCHMARK(BM_SolveIkClosedForm)->Arg(0)->Arg(1);

static void BM_SolveIkNumerical(benchmark::State& state) {  // elbow3 with its shoulder tilted 20°
  RobotModel m = make_elbow3();
  m.joints[1].rotation = Eigen::AngleAxisd(0.35, Vec3::UnitX()).toRotationMatrix();
  const std::vector<Vec3> targets = reachable_targets(m, 6);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve_ik(m, targets[k]));
    k = (k + 1) % kStates;
  }
  state.SetLabel("tilted elbow3");
}
BENCHMARK(BM_SolveIkNumerical)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
