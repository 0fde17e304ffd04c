#pragma once
// A certified upper bound of a plane function along a Hermite path with few forward-kinematics
// evaluations (docs/transfer.md, "Geometry").
//
// f(s) = n·(tip(q(s)) − p) + 4c·s(1 − s). Its second derivative is bounded on any interval by the
// arm's reach and the path's derivatives there: with R_j the distance from joint j to the tip
// (at most the sum of the link offsets after it and the tool offset), |∂tip/∂q_j| ≤ R_j and
// |∂²tip/∂q_i∂q_j| ≤ R_max(i,j), so
//     f'' ≤ Σ_ij R_max(i,j) |q'_i| |q'_j| + Σ_j R_j |q''_j| − 8c =: M   on the interval,
// and from the values and slopes at both ends, f ≤ min(two Taylor parabolas of curvature M) on
// it. An interval whose bound is inside the tolerance is certified; others are bisected. Near a
// contact (an end point on the plane with the path tangent to it, or a path pressed against the
// plane) the bound cannot close, and below the verification grid's spacing the interval's maximum
// is found by a golden-section search instead, as the dense check did on every local maximum.
#include "solvers/path/hermite_path.hpp"
#include "solvers/robot/robot_model.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

class PlaneCertificate {
 public:
  // The reach bounds R_j of `model`, which every call of maximum() must be given.
  explicit PlaneCertificate(const RobotModel& model);

  struct Maximum {
    double value;  // ≤ tolerance: the path is clear (certified); > tolerance: a violation found
    double s;      // where that value was found
    int evaluations = 0;  // forward-kinematics evaluations spent (the cost, for tests and benchmarks)
  };
  // The largest value of the plane function found, stopping at the first violation above
  // `tolerance`; `min_width` is the interval width below which the golden search decides.
  Maximum maximum(const RobotModel& model, const PlaneObstacle& plane, const HermitePath& path, double tolerance,
                  double min_width) const;

 private:
  struct Node {
    double s, f, df;
  };
  struct Call;  // the arguments of one maximum() call
  Node node(const Call& c, double s) const;
  double value(const Call& c, double s) const;
  // Upper bound of f'' on [a, b] (the reach bound above, clearance term included).
  double curvature_bound(const Call& c, double a, double b) const;
  // Upper bound of f on [a, b] from the nodes at both ends and the curvature bound.
  double interval_bound(const Call& c, const Node& a, const Node& b) const;
  double golden_maximum(const Call& c, double lo, double hi) const;

  JointVec reach_;  // R_j
};

}  // namespace robotour
