// Robot-layer kernels for both presets: RNEA (double and forward-mode AutoDiff over q and q̇),
// path dynamics (three RNEA channels sharing one set of rotations, and the fused batched kernel),
// the mass matrix, inverse kinematics (closed form; numerical on a chain outside the elbow
// family), and six-joint pose IK (closed form on the spherical-wrist PUMA 560 and ABB IRB 120,
// numerical on those and on the offset-wrist UR5).
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <algorithm>
#include <random>
#include <string>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include "io/urdf_loader.hpp"
#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/fused_path_dynamics.hpp"
#include "solvers/robot/ik.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/pose_ik.hpp"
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

namespace {
// The six-joint arms: 0 the PUMA 560 preset, 1 the ABB IRB 120 and 2 the UR5 from jobs/robots/.
const char* const kPoseArms[3] = {"puma560_6dof", "abb_irb120", "ur5"};
RobotModel pose_arm(int which) {
  if (which == 0) return make_puma560_6dof();
  UrdfChainSpec spec;
  spec.file = std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/robots/" + kPoseArms[which] + ".urdf";
  spec.joints = which == 1 ? std::vector<std::string>{"joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6"}
                           : std::vector<std::string>{"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"};
  return load_urdf_model(spec);
}

// Tool poses of random in-limit configurations: reachable pose targets.
std::vector<PoseTarget> reachable_poses(const RobotModel& m, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<PoseTarget> out;
  for (int k = 0; k < kStates; ++k) {
    JointVec q(m.dof());
    for (int i = 0; i < m.dof(); ++i) q[i] = std::uniform_real_distribution<double>(m.lower[i], m.upper[i])(rng);
    out.push_back(tool_pose(m, q));
  }
  return out;
}
}  // namespace

static void BM_SolvePoseIkClosedForm(benchmark::State& state) {
  const RobotModel m = pose_arm(static_cast<int>(state.range(0)));
  const std::vector<PoseTarget> targets = reachable_poses(m, 7);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve_pose_ik(m, targets[k]));
    k = (k + 1) % kStates;
  }
  state.SetLabel(kPoseArms[state.range(0)]);
}
BENCHMARK(BM_SolvePoseIkClosedForm)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The numerical solver; for the spherical-wrist arms also `complete`, the fraction of the targets
// on which it finds exactly the closed form's solution set.
static void BM_SolvePoseIkNumerical(benchmark::State& state) {
  const RobotModel m = pose_arm(static_cast<int>(state.range(0)));
  const std::vector<PoseTarget> targets = reachable_poses(m, 8);
  if (has_closed_form_pose_ik(m)) {
    int complete = 0;
    for (const PoseTarget& t : targets) {
      const auto closed = solve_pose_ik(m, t), numerical = solve_pose_ik_numerical(m, t);
      bool same = closed.size() == numerical.size();
      for (const IkSolution& c : closed)
        same = same && std::any_of(numerical.begin(), numerical.end(),
                                   [&](const IkSolution& n) { return same_configuration(n.q, c.q, 1e-6); });
      complete += same;
    }
    state.counters["complete"] = static_cast<double>(complete) / kStates;
  }
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve_pose_ik_numerical(m, targets[k]));
    k = (k + 1) % kStates;
  }
  state.SetLabel(kPoseArms[state.range(0)]);
}
BENCHMARK(BM_SolvePoseIkNumerical)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
