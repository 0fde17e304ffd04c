#pragma once
// The transfer pairs the refinement tests run on (test_transfer_refinement,
// test_richer_path_refinement): elbow3's front_up configurations of seeded points on a work plane,
// the sharp grid they refine on, and the slack a sampled bound may show.
#include <random>
#include <vector>

#include "solvers/robot/ik.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/transfer/transfer_solver.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour::test_support {

inline constexpr int kRefineGrid = 200;
inline constexpr double kSampledBoundSlack = 1e-9;  // as test_trajectory_sampler: rounding only

inline PlaneObstacle work_plane() {
  PlaneObstacle p;
  p.point = Vec3(1.0, 0.0, 0.0);
  p.normal = Vec3::UnitX();
  return p;
}

// Seeded front_up configurations of points on the work plane x = 1 m (as the bench's random200).
inline std::vector<JointVec> plane_configurations(const RobotModel& model, int count) {
  std::mt19937_64 rng(24);
  std::uniform_real_distribution<double> du(-0.6, 0.6), dv(0.1, 1.1);
  std::vector<JointVec> out;
  while (static_cast<int>(out.size()) < count)
    for (const IkSolution& s : solve_ik(model, Vec3(1.0, du(rng), dv(rng))))
      if (s.branch == "front_up") {
        out.push_back(s.q);
        break;
      }
  return out;
}

struct Pairs {
  RobotModel model = make_elbow3();
  std::vector<PlaneObstacle> planes{work_plane()};
  TransferSettings settings;
  std::vector<JointVec> q = plane_configurations(model, 8);
};

// Each pair (q[a], q[a + 1]) of the set, solved both ways: f(a, qa, qb, ab, ba).
template <class F>
void for_each_pair_both_ways(const Pairs& p, TransferSolver& solver, F&& f) {
  for (std::size_t a = 0; a + 1 < p.q.size(); a += 2) {
    const JointVec &qa = p.q[a], &qb = p.q[a + 1];
    f(a, qa, qb, solver.solve(qa, qb), solver.solve(qb, qa));
  }
}

}  // namespace robotour::test_support
