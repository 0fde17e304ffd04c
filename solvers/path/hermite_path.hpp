#pragma once
// The cubic Hermite joint path of a transfer (docs/transfer.md): q(s) for s ∈ [0, 1] from the end
// configurations qa, qb and the free end slopes u = (ra, rb), with its derivatives and the
// path measures reported per transfer (tool-tip path length, angular travel, joint range).
#include <array>

#include "solvers/robot/robot_model.hpp"

namespace robotour {

// The Hermite end slopes (ra, rb) are the 2·dof free path variables, Slopes (robot_model.hpp).

class HermitePath {
 public:
  HermitePath() = default;
  HermitePath(const JointVec& qa, const JointVec& qb, const Slopes& slopes);

  // The straight joint line: ra = rb = qb − qa.
  static Slopes straight_slopes(const JointVec& qa, const JointVec& qb);
  // Slopes of the same path run backwards, q̃(s) = q(1 − s): (−rb, −ra).
  static Slopes reversed_slopes(const Slopes& slopes);

  const JointVec& start() const { return qa_; }
  const JointVec& end() const { return qb_; }
  const Slopes& slopes() const { return slopes_; }
  int dof() const { return static_cast<int>(qa_.size()); }

  // Power-basis evaluation q = c0 + c1 s + c2 s² + c3 s³ (cheaper than the Hermite basis).
  JointVec position(double s) const { return c0_ + s * (c1_ + s * (c2_ + s * c3_)); }
  JointVec first_derivative(double s) const { return c1_ + s * (2.0 * c2_ + s * (3.0 * c3_)); }
  JointVec second_derivative(double s) const { return 2.0 * c2_ + s * (6.0 * c3_); }
  void evaluate(double s, JointVec& q, JointVec& dq, JointVec& ddq) const {
    q = position(s);
    dq = first_derivative(s);
    ddq = second_derivative(s);
  }
  // The same for joint j alone, in the same arithmetic (bit-identical to evaluate()'s entry j):
  // the grids fill their struct-of-arrays rows with it, without a joint vector per point.
  void evaluate_joint(int j, double s, double& q, double& dq, double& ddq) const {
    q = c0_[j] + s * (c1_[j] + s * (c2_[j] + s * c3_[j]));
    dq = c1_[j] + s * (2.0 * c2_[j] + s * (3.0 * c3_[j]));
    ddq = 2.0 * c2_[j] + s * (6.0 * c3_[j]);
  }

  // Σ_j ∫₀¹ |q'_j(s)| ds, exact (q'_j is a quadratic: integrate between its roots).
  double angular_travel() const;
  // Exact extremes of every joint over s ∈ [0, 1] (endpoints and interior stationary points).
  void joint_range(JointVec& lowest, JointVec& highest) const;

 private:
  JointVec qa_, qb_;
  Slopes slopes_;
  JointVec c0_, c1_, c2_, c3_;
};

// Hermite basis functions at s: q = h00 qa + h10 ra + h01 qb + h11 rb.
struct HermiteBasis {
  double h00, h10, h01, h11;
};
HermiteBasis hermite_basis(double s);

// Length of the tool-tip curve in task space (composite Simpson on |J(q) q'| with `intervals`
// panels, rounded up to an even number).
double tip_path_length(const RobotModel& model, const HermitePath& path, int intervals = 128);

}  // namespace robotour
