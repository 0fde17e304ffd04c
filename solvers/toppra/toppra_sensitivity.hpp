#pragma once
// Exact derivative of the greedy TOPP-RA time T*(u) with respect to the path parameters u (reverse
// mode): the 2·dof Hermite end slopes of the cubic, or the (2 + k)·dof parameters of the cubic
// B-spline with k interior knots (hermite_path.hpp). The greedy profile is a composition of piecewise-smooth maps: every end of a
// controllable set K_k and every forward step x_k+1 is, on an open set of paths, given by one
// active branch (a velocity bound, a row on x alone, the crossing of two rows, a stage row from
// x_k, or an end of K_k+1). Toppra records those branches in its value pass (Toppra::hi_sources
// and friends); this pass replays exactly those branches and sends the adjoint of T back through
// them to the path dynamics m, c, g and q' at every node, then multiplies by the parameter
// derivatives of those node terms. They are smooth (analytic) functions of u: q(s) is linear in u
// through the Hermite basis (or the B-spline's weights, which are C2 across the knots), and the
// dynamics are RNEA. Their derivatives are forward differences along the parameter directions, evaluated in one call of the fused path-dynamics kernel (~1e-9
// relative; central differences were 1.4× slower for no measurable gain in the optimiser, and
// the templated RNEA on AutoDiff scalars, tried first, made the gradient 29× the value); q' is
// exact. The kinks of T* all live in the TOPP-RA passes, and those are differentiated exactly.
// Forward AutoDiff tangents 2·dof wide through the passes give the same derivative; the reverse
// sweep gets it with scalar adjoints, for less (bench/log/transfer_solver.md, "the reverse sweep").
// The value kernels are not touched: the cost is paid only where a gradient is asked for.
//
// At a point where two branches tie (a kink of T*) the result is the derivative of the branch the
// value pass took: a one-sided derivative, which is what a gradient-based optimiser can use.
#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "solvers/path/hermite_path.hpp"
#include "solvers/path/path_grid.hpp"
#include "solvers/robot/path_terms_buffer.hpp"
#include "solvers/robot/robot_model.hpp"
#include "solvers/toppra/toppra.hpp"
#include "solvers/toppra/torque_rows.hpp"

namespace robotour {

namespace detail {

// The value of one path weight and its first two derivatives at a node: q_j(s) moves by
// h·δ, q'_j by dh·δ and q''_j by ddh·δ when parameter block i of joint j moves by δ.
struct Basis {
  double h, dh, ddh;
};

class SensitivityPassBase {
 public:
  virtual ~SensitivityPassBase() = default;
  virtual bool gradient(const RobotModel& model, const FusedPathDynamics& smooth, const PathGrid& grid,
                        const Toppra& toppra, double& time, Slopes& grad) = 0;
};

// The pass for a chain of kDof joints and a path of kBlocks parameter vectors (2: the cubic's end
// slopes; 2 + k: the B-spline with k interior knots): the lane vectors have a fixed width, so
// nothing allocates in the lanes and the cubic's pass is the one of before.
template <int kDof, int kBlocks>
class SensitivityPass final : public SensitivityPassBase {
 public:
  static constexpr int kSlopes = kBlocks * kDof;  // the lanes: block-major, joint-minor, as in u
  static constexpr int kRows = Toppra::kRowsPerJoint * kDof;  // torque rows per stage
  using Lanes = Eigen::Matrix<double, kSlopes, 1>;

  bool gradient(const RobotModel& model, const FusedPathDynamics& smooth, const PathGrid& grid, const Toppra& toppra,
                double& time, Slopes& grad) override;

 private:
  using Row = TorqueRow<double>;
  using NodeBasis = std::array<Basis, kBlocks>;
  // The weights of every block at every node of an n-interval grid (kept while n stays):
  // `step_` at s = k·(1/n) and `ratio_` at s = k/n (the cubic's two roundings of the node, kept
  // apart so that its gradient stays the one of before, bit for bit).
  void basis_for(int n);
  // Marks the stages whose rows the recorded branches carry into T (stage_), the ends of K_k
  // whose values they need (need_hi_, need_lo_), and the nodes whose velocity bound they use.
  void mark_needed(const Toppra& toppra);
  // Runs the fused kernel on the perturbed samples of the needed nodes (into buffer_).
  void sample_dynamics(const RobotModel& model, const FusedPathDynamics& smooth, const PathGrid& grid);
  // The parameter derivatives of m, c, g of joint j at needed node k, from those samples.
  void node_derivatives(const PathGrid& grid, int k, int j, Lanes& dm, Lanes& dc, Lanes& dg) const;
  // Adds the adjoint (of p, q, r) of row `index` of stage k to its node terms.
  void row_adjoint(int k, int index, double ap, double aq, double ar);
  // Adds the adjoint of a line (R, Q) = (r/p, q/p) of stage k to its row, or, for index kRows
  // (an end of K_k+1 as the line (bound, 0)), to `bound_adjoint`.
  void line_adjoint(int k, int index, double a_r, double a_q, double& bound_adjoint);
  Row* stage_rows(int k) { return rows_.data() + static_cast<std::size_t>(k) * kRows; }

  int basis_intervals_ = -1;
  std::vector<NodeBasis> step_, ratio_;
  std::vector<char> stage_, need_hi_, need_lo_, node_;  // node_: a needed stage starts or ends there
  std::vector<char> velocity_;                          // a needed end of K_k is the velocity bound
  std::vector<int> slot_;                               // needed node → its place in buffer_
  PathTermsBuffer buffer_;  // the fused kernel's perturbed samples and results (see .cpp)
  bool base_from_grid_ = true, yaw_free_ = false;
  int per_node_ = 0;                 // kernel samples per needed node
  double half_step_inverse_ = 0.0;   // h = 1/(2Δs) of torque_rows
  std::vector<double> x_vel_;        // the velocity bound where a needed end uses it
  std::vector<int> x_vel_joint_;     // its binding joint (−1: none, x_vel = +inf)
  std::vector<Row> rows_;            // the rows of every needed stage
  std::vector<double> lo_, hi_, x_, root_;                    // the replayed values
  std::vector<double> adj_lo_, adj_hi_, adj_x_, adj_x_vel_;   // dT/d of them
  std::vector<double> adj_m_, adj_c_, adj_g_;                 // dT/d of the node terms, k·dof + j
};

}  // namespace detail

class ToppraSensitivity {
 public:
  // The greedy time and its gradient with respect to the parameters of the path that `grid`
  // samples (PathGrid::compute of it: the grid holds its q, q', q'' at the nodes), after `toppra`
  // solved it greedily (solve(model, grid, false) returned ok). `interior_knots` k is the path's
  // family (hermite_path.hpp): 0, the cubic, gives the 2·dof end-slope derivatives; k > 0 the
  // (2 + k)·dof derivatives of the B-spline's parameters (TOPP-RA reads the path at the nodes
  // only, where q, q' and q'' are C2 in s and linear in u, so any grid will do).
  // Returns false, leaving the outputs unspecified, when the branch structure does not apply: a
  // model with viscous friction (its passes linearise √x around an earlier profile) or a
  // non-finite intermediate. `smooth`: FusedPathDynamics(model, false) when the caller keeps one
  // (built here otherwise).
  bool gradient(const RobotModel& model, const PathGrid& grid, const Toppra& toppra, double& time, Slopes& grad,
                const FusedPathDynamics* smooth = nullptr, int interior_knots = 0);

 private:
  // The workspace of the joint count and family last asked for.
  std::unique_ptr<detail::SensitivityPassBase> pass_;
  int pass_dof_ = 0, pass_blocks_ = 0;
};

}  // namespace robotour
