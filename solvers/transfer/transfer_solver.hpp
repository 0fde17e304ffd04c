#pragma once
// The minimum-time transfer between two configurations at rest (DESIGN §2): straight joint line
// first, then the outer optimiser over the Hermite end slopes (settings.optimizer: the pattern
// search of solvers/transfer/pattern_search.hpp by default, or Ipopt) from several deterministic starts; every
// candidate is verified on a grid check_factor × finer than N and stretched by the smallest
// α ≥ 1 that makes it feasible there; the best verified result is reported, never a NaN.
#include <array>
#include <memory>
#include <span>
#include <vector>

#include "solvers/path/hermite_path.hpp"
#include "solvers/path/path_grid.hpp"
#include "solvers/robot/robot_model.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

// How much the TOPP-RA profile must be slowed down to respect every bound on a fine grid.
struct TimeStretch {
  bool feasible = false;   // false: gravity (and Coulomb friction) alone breaks a torque bound
  double alpha = 1.0;      // time scale ≥ 1
  double max_torque_ratio = 0.0;    // max |τ_j| / τ_b,j over the fine grid, after α
  double max_velocity_ratio = 0.0;  // max |q̇_j| / q̇_b,j, after α
  int joint = -1;          // when infeasible: the joint and the path parameter where it happens
  double s = 0.0;
};

// Evaluates the trajectory given by the coarse profile (x on N + 1 nodes, constant s̈ = a_k per
// interval) at every point of `fine` (N·F intervals: both ends of each coarse interval are checked
// with that interval's s̈) and returns the smallest α ≥ 1 such that the time-scaled trajectory
// s(t/α) satisfies |τ| ≤ τ_b and |q̇| ≤ q̇_b at every checked sample. Under the stretch the inertial
// terms scale by 1/α², viscous friction by 1/α, gravity and Coulomb friction not at all.
// Where a sample leaves the bounds and re-enters as α grows (only possible with viscous
// friction), α is the smallest value with every larger stretch feasible too.
TimeStretch stretch_to_bounds(const RobotModel& model, const PathGrid& fine, std::span<const double> x,
                              std::span<const double> a);

class TransferSolver {
 public:
  TransferSolver(const RobotModel& model, std::vector<PlaneObstacle> obstacles, TransferSettings settings);
  ~TransferSolver();
  TransferSolver(const TransferSolver&) = delete;
  TransferSolver& operator=(const TransferSolver&) = delete;

  // The full transfer qa → qb (status, straight-line time, optimised slopes, verification).
  TransferResult solve(const Vec3& qa, const Vec3& qb);
  // One fixed path, verified exactly like a candidate of solve(); status straight when feasible.
  TransferResult evaluate_path(const Vec3& qa, const Vec3& qb, const Slopes& slopes);

  // The deterministic start slopes solve() begins from for this pair (straight line first, then
  // the task-space starts when there are obstacles); seeded perturbations are taken around the
  // straight line here, whereas solve() centres every second one on its best path so far.
  std::vector<Slopes> start_slopes(const Vec3& qa, const Vec3& qb);

  const TransferSettings& settings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The qb → qa result of a model without velocity-dependent friction, from the qa → qb one:
// the same trajectory run backwards, slopes (−rb, −ra), every time and measure unchanged.
TransferResult mirror_result(const TransferResult& r);

}  // namespace robotour
