#pragma once
// The joint path of a transfer (docs/transfer.md): q(s) for s ∈ [0, 1] from the end
// configurations qa, qb and the path parameters u, with its derivatives and the path measures
// reported per transfer (tool-tip path length, angular travel, joint range).
//
// u = (ra, rb), 2·dof values, is the cubic Hermite path with end slopes ra and rb: the path of the
// matrix search. The refinement's richer family (docs/path_optimisers.md, "The richer path
// family") appends k = 1..max_interior_knots(dof) joint vectors d_1..d_k: the path is then the clamped
// cubic B-spline on the uniform knots i/(k+1) whose end slopes are ra and rb and whose k free
// control points are those of the cubic (ra, rb) (knot insertion reproduces the cubic exactly)
// plus d_1..d_k. It is C2: q, its first and its second derivative are continuous at the knots,
// only the third derivative jumps there, so the path dynamics a time law sees are continuous.
// Offsets that are all zero give the cubic itself, evaluated exactly as u = (ra, rb): a record
// padded with zeros to a richer record's width keeps its path to the bit.
#include <array>
#include <vector>

#include "solvers/robot/robot_model.hpp"

namespace robotour {

// The Hermite end slopes (ra, rb) are the first 2·dof path parameters, Slopes (robot_model.hpp).

class HermitePath {
 public:
  HermitePath() = default;
  // `slopes`: 2·dof values (the cubic) or (2 + k)·dof with 1 ≤ k ≤ max_interior_knots(dof) (the
  // B-spline with k interior knots). Throws std::invalid_argument for any other length.
  HermitePath(const JointVec& qa, const JointVec& qb, const Slopes& slopes);

  // The straight joint line: ra = rb = qb − qa.
  static Slopes straight_slopes(const JointVec& qa, const JointVec& qb);
  // Slopes of the same cubic run backwards, q̃(s) = q(1 − s): (−rb, −ra).
  static Slopes reversed_slopes(const Slopes& slopes);
  // The parameters of the same path run backwards, for either family: (−rb, −ra, d_k, ..., d_1)
  // (the uniform knots are symmetric). Exact: reversing twice gives the same bits.
  static Slopes reversed_parameters(const Slopes& u, int dof);
  // The parameters of the cubic `slopes` = (ra, rb) as the B-spline with k interior knots, offsets
  // zero: the same path. k = 0 returns `slopes` itself.
  static Slopes with_interior_knots(const Slopes& slopes, int k);
  // The interior knots k of a parameter vector of `parameters` values for `dof` joints (−1: not a
  // valid length).
  static int interior_knots_of(int parameters, int dof);
  // The most interior knots a parameter vector for `dof` joints holds: Slopes' capacity
  // (kMaxSlopes) less the two end slopes, so at least kMaxInteriorKnots (six and seven joints,
  // the job key's bound for any arm) and 9 for three joints, whose gap to the free-path reference
  // needs about 7 (bench/RESULTS.md, "Free-path reference and sharp grid").
  static int max_interior_knots(int dof);
  // The parameters of `path` as the B-spline with k interior knots, k ≥ path.interior_knots(): the
  // least-squares fit of the positions, which is the same path to rounding when path's knots are
  // among the new ones (uniform knots nest when k + 1 is a multiple of path's k + 1; the cubic
  // nests in any). The richer path's continuation starts each finer family from it.
  static Slopes with_knots(const HermitePath& path, int k);

  const JointVec& start() const { return qa_; }
  const JointVec& end() const { return qb_; }
  const Slopes& slopes() const { return slopes_; }
  int dof() const { return static_cast<int>(qa_.size()); }

  // Interior knots of the path's pieces (0: the cubic, also for all-zero offsets) and their
  // parameters i/(k+1), ascending.
  int interior_knots() const { return static_cast<int>(knots_.size()); }
  const std::vector<double>& knots() const { return knots_; }
  // The polynomial piece that holds s: the last one starting at or before s (0 for the cubic).
  int span_of(double s) const {
    int i = 0;
    while (i < interior_knots() && s >= knots_[static_cast<std::size_t>(i)]) ++i;
    return i;
  }

  // Power-basis evaluation q = c0 + c1 d + c2 d² + c3 d³ with d = s − (start of the piece), cheaper
  // than the Hermite basis; the cubic is one piece starting at 0, so d = s.
  JointVec position(double s) const { return position_in(span_of(s), s); }
  JointVec first_derivative(double s) const { return first_derivative_in(span_of(s), s); }
  JointVec second_derivative(double s) const { return second_derivative_in(span_of(s), s); }
  void evaluate(double s, JointVec& q, JointVec& dq, JointVec& ddq) const { evaluate_in(span_of(s), s, q, dq, ddq); }
  // The same with piece `span`'s polynomial, also at a knot where the next piece starts: an
  // interval that ends at a knot is evaluated on its own piece (the values agree to rounding).
  JointVec position_in(int span, double s) const {
    const Piece& p = piece(span);
    const double d = s - p.start;
    return p.c0 + d * (p.c1 + d * (p.c2 + d * p.c3));
  }
  JointVec first_derivative_in(int span, double s) const {
    const Piece& p = piece(span);
    const double d = s - p.start;
    return p.c1 + d * (2.0 * p.c2 + d * (3.0 * p.c3));
  }
  JointVec second_derivative_in(int span, double s) const {
    const Piece& p = piece(span);
    return 2.0 * p.c2 + (s - p.start) * (6.0 * p.c3);
  }
  void evaluate_in(int span, double s, JointVec& q, JointVec& dq, JointVec& ddq) const {
    q = position_in(span, s);
    dq = first_derivative_in(span, s);
    ddq = second_derivative_in(span, s);
  }
  // The same for joint j alone, in the same arithmetic (bit-identical to evaluate()'s entry j):
  // the grids fill their struct-of-arrays rows with it, without a joint vector per point.
  void evaluate_joint(int j, double s, double& q, double& dq, double& ddq) const {
    const Piece& p = piece(span_of(s));
    const double d = s - p.start;
    q = p.c0[j] + d * (p.c1[j] + d * (p.c2[j] + d * p.c3[j]));
    dq = p.c1[j] + d * (2.0 * p.c2[j] + d * (3.0 * p.c3[j]));
    ddq = 2.0 * p.c2[j] + d * (6.0 * p.c3[j]);
  }

  // Σ_j ∫₀¹ |q'_j(s)| ds, exact (q'_j is a quadratic on each piece: integrate between its roots).
  double angular_travel() const;
  // Exact extremes of every joint over s ∈ [0, 1] (ends, knots and interior stationary points).
  void joint_range(JointVec& lowest, JointVec& highest) const;

 private:
  // One polynomial piece on [start, next knot): q = c0 + c1 d + c2 d² + c3 d³, d = s − start.
  struct Piece {
    double start = 0.0;
    double width = 1.0;  // to the next knot (or to 1)
    JointVec c0, c1, c2, c3;
  };
  // The cubic's one piece lives in the object itself: the matrix search builds a path per
  // evaluation, and a heap allocation each time would cost it a few per cent.
  const Piece& piece(int span) const { return span == 0 ? first_ : later_[static_cast<std::size_t>(span - 1)]; }
  Piece& piece(int span) { return span == 0 ? first_ : later_[static_cast<std::size_t>(span - 1)]; }
  // The pieces of the B-spline with k interior knots from qa_, qb_ and slopes_.
  void build_spline(int k);

  JointVec qa_, qb_;
  Slopes slopes_;
  std::vector<double> knots_;
  Piece first_;               // the piece from s = 0 (the whole cubic)
  std::vector<Piece> later_;  // the B-spline's pieces after its knots
};

// Hermite basis functions at s: q = h00 qa + h10 ra + h01 qb + h11 rb.
struct HermiteBasis {
  double h00, h10, h01, h11;
};
HermiteBasis hermite_basis(double s);

// The weights of a path with k interior knots at s: q(s) = a·qa + b·qb + Σ_i w_i·u_i, u_i the i-th
// joint vector of the parameters (ra, rb, d_1, ..., d_k); the same for every joint, since q(s) is
// linear in the end configurations and the parameters.
struct PathWeights {
  double a = 0.0, b = 0.0;
  std::vector<double> w;  // 2 + k
};
PathWeights path_weights(int k, double s);

// Length of the tool-tip curve in task space (composite Simpson on |J(q) q'| with `intervals`
// panels, rounded up to an even number).
double tip_path_length(const RobotModel& model, const HermitePath& path, int intervals = 128);

}  // namespace robotour
