#pragma once
// The cubic Hermite joint path of a transfer (docs/transfer.md): q(s) for s ∈ [0, 1] from the end
// configurations qa, qb and the free end slopes u = (ra, rb), with its derivatives and the
// path measures reported per transfer (tool-tip path length, angular travel, joint range).
#include <array>

#include "solvers/robot/robot_model.hpp"

namespace robotour {

// Hermite end slopes (ra, rb) packed as the 6 free path variables u = (ra_1..3, rb_1..3).
using Slopes = std::array<double, 6>;

class HermitePath {
 public:
  HermitePath() = default;
  HermitePath(const Vec3& qa, const Vec3& qb, const Slopes& slopes);

  // The straight joint line: ra = rb = qb − qa.
  static Slopes straight_slopes(const Vec3& qa, const Vec3& qb);
  // Slopes of the same path run backwards, q̃(s) = q(1 − s): (−rb, −ra).
  static Slopes reversed_slopes(const Slopes& slopes);

  const Vec3& start() const { return qa_; }
  const Vec3& end() const { return qb_; }
  const Slopes& slopes() const { return slopes_; }

  // Power-basis evaluation q = c0 + c1 s + c2 s² + c3 s³ (cheaper than the Hermite basis).
  Vec3 position(double s) const { return c0_ + s * (c1_ + s * (c2_ + s * c3_)); }
  Vec3 first_derivative(double s) const { return c1_ + s * (2.0 * c2_ + s * (3.0 * c3_)); }
  Vec3 second_derivative(double s) const { return 2.0 * c2_ + s * (6.0 * c3_); }
  void evaluate(double s, Vec3& q, Vec3& dq, Vec3& ddq) const {
    q = position(s);
    dq = first_derivative(s);
    ddq = second_derivative(s);
  }

  // Σ_j ∫₀¹ |q'_j(s)| ds, exact (q'_j is a quadratic: integrate between its roots).
  double angular_travel() const;
  // Exact extremes of every joint over s ∈ [0, 1] (endpoints and interior stationary points).
  void joint_range(Vec3& lowest, Vec3& highest) const;

 private:
  Vec3 qa_ = Vec3::Zero(), qb_ = Vec3::Zero();
  Slopes slopes_{};
  Vec3 c0_ = Vec3::Zero(), c1_ = Vec3::Zero(), c2_ = Vec3::Zero(), c3_ = Vec3::Zero();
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
