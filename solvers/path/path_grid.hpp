#pragma once
// Dynamics projected on a Hermite path, sampled on the uniform grid s_k = k/N (docs/transfer.md):
// τ(s_k) = m_k s̈ + c_k ṡ² + v_k ṡ + g_k. The grid object is a reusable workspace: computing
// it again for another path or a smaller N does not allocate.
#include <vector>

#include "solvers/path/hermite_path.hpp"
#include "solvers/robot/robot_model.hpp"

namespace robotour {

// Joint-space terms of one grid point, dof() entries each.
struct PathPoint {
  JointVec dq;  // q'(s_k), for the velocity bound (q'_k)² ṡ² ≤ q̇_b²
  JointVec m;   // M q'
  JointVec c;   // M q'' + C(q, q') q'
  JointVec v;   // viscous ∘ q'
  JointVec g;   // g(q) + coulomb ∘ sign(q')
};

class PathGrid {
 public:
  // Samples `path` at s_k = k / intervals, k = 0..intervals, with the fused batched kernel
  // (FusedPathDynamics: all points, one sweep over the chain per batch of points).
  void compute(const RobotModel& model, const HermitePath& path, int intervals);
  // The same with the reference RNEA path_dynamics() point by point (tests and benchmarks).
  void compute_reference(const RobotModel& model, const HermitePath& path, int intervals);

  int intervals() const { return intervals_; }
  int dof() const { return dof_; }
  double ds() const { return 1.0 / intervals_; }
  const PathPoint& operator[](int k) const { return points_[k]; }

 private:
  void resize(int intervals, int dof);

  std::vector<PathPoint> points_;
  int intervals_ = 0;
  int dof_ = 0;
  // Struct-of-arrays workspace of the fused kernel, padded to whole batches: per joint j,
  // soa_[(6·j + what)·stride + k] for what = q, q', q'', m, c, g.
  std::vector<double> soa_;
  int stride_ = 0;
};

}  // namespace robotour
