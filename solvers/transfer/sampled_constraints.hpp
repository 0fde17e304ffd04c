#pragma once
// The path geometry as smooth constraint rows g_l ≤ g(u) ≤ g_u for gradient-based optimisers
// (Ipopt, SLSQP): joint limits at `samples` interior points s_i = i / (samples + 1) (q(s) is
// linear in u, for either path family), each obstacle plane at the same points (one block per guarded point: the tip, and the
// flange behind a tool), and, when an end point lies on the plane, the
// end-slope conditions d/ds[n·tip] ≤ −4c at s = 0 and ≥ 4c at s = 1 (without them a path can dip
// through the plane between s = 0 and the first sample), and, in a robot cell, the clearance of the
// closest link pair at kCollisionRowSamples points of their own (PathGeometry::collision_row). The
// plane function itself is PathGeometry's; the verification still certifies every candidate on its
// fine grid.
#include <vector>

#include "solvers/path/hermite_path.hpp"
#include "solvers/robot/batched_kinematics.hpp"
#include "solvers/transfer/path_geometry.hpp"

namespace robotour {

class SampledConstraints {
 public:
  // A bound at least this large is no bound (Ipopt treats |bound| ≥ 1e19 as none).
  static constexpr double kNoBound = 1e20;
  // The cell's collision rows sit at this many evenly spaced points s = i / (kCollisionRowSamples
  // + 1). Each is a look-up of the cell's ClearanceProxy (no FCL query), so they can be as dense
  // as the joint and plane rows: on the example cell 20 rows instead of 7 give certified times
  // 0.2 % and 0.6 % lower (geometric means over the two pair sets) for about 10 % more FCL queries
  // in the certified checks; 40 rows gained no more and left one pair infeasible
  // (bench/RESULTS.md, "Robot cell").
  static constexpr int kCollisionRowSamples = 20;

  // `collision_rows`: carry the cell's collision rows (when the geometry has a cell).
  // `interior_knots`: the path family of u (hermite_path.hpp): 0 for the cubic's 2·dof end slopes,
  // k for the B-spline's (2 + k)·dof parameters (q(s) is linear in them too).
  SampledConstraints(const RobotModel& model, const PathGeometry& geometry, int samples, bool collision_rows = true,
                     int interior_knots = 0);
  void set_endpoints(const JointVec& qa, const JointVec& qb);
  // After set_endpoints: removes the bounds of the joint-limit rows that no slopes with
  // |u_i| ≤ half_width_i can reach (q(s) is linear in u, so its range over the box is exact).
  // Such a row can never be active or violated; an SQP carries every bound row in each
  // subproblem, so dropping them is the same problem at a fraction of the cost.
  void drop_unreachable_limits(const Slopes& half_width);

  int count() const { return static_cast<int>(lower_.size()); }
  int jacobian_nonzeros() const { return static_cast<int>(jac_row_.size()); }
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }
  // Sparsity (row, column in u) of the Jacobian, in the order jacobian() fills it.
  const std::vector<int>& jacobian_rows() const { return jac_row_; }
  const std::vector<int>& jacobian_cols() const { return jac_col_; }

  void evaluate(const Slopes& u, double* g) const { evaluate(u, g, nullptr); }
  void jacobian(const Slopes& u, double* values) const { evaluate(u, nullptr, values); }
  // Values and Jacobian in one pass (either may be null): the forward kinematics of each sample
  // serve every plane, guarded point and both outputs. The SQP asks for both at every iterate.
  void evaluate(const Slopes& u, double* g, double* values) const;

 private:
  double sample(int i) const { return static_cast<double>(i + 1) / (samples_ + 1); }
  // The plane rows, from `row` and Jacobian value `v` on (both advanced).
  void evaluate_planes(const Slopes& u, double* g, double* values, int& row, int& v) const;

  const RobotModel& model_;
  const PathGeometry& geometry_;
  int samples_;
  bool collision_rows_;
  int inputs_;  // joint vectors in u: 2 + interior knots
  std::vector<PathWeights> weights_;  // of u at each sample
  std::vector<double> collision_s_;   // where the collision rows sit
  std::vector<PathWeights> collision_weights_;  // of u there
  JointVec qa_, qb_;
  // nᵀ d x / d q at qa and qb, per (obstacle, guarded point) block: the end-slope rows.
  std::vector<JointVec> end_gradient_a_, end_gradient_b_;
  std::vector<double> lower_, upper_;
  std::vector<int> jac_row_, jac_col_;
  // The kinematics of every sample in one batched pass (the sampled rows are an approximation the
  // certified check backs up, so they need not round like forward_kinematics).
  BatchedKinematics batched_;
  mutable std::vector<std::vector<double>> sample_q_;  // [joint][sample], padded
  mutable BatchedFrames kinematics_;
  // The slopes kinematics_ belongs to: the SQP asks for the values at a line-search point and
  // then for the Jacobian at the accepted one, the same point, whose kinematics are reused.
  mutable Slopes kinematics_u_;
  mutable bool kinematics_valid_ = false;
};

}  // namespace robotour
