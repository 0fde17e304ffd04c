#pragma once
// Exact derivative of the greedy TOPP-RA time T*(u) with respect to the 2·dof Hermite end slopes u
// (forward mode, 2·dof tangent lanes, a compile-time width per joint count). The greedy profile is a composition of piecewise-smooth maps:
// every end of a controllable set K_k and every forward step x_k+1 is, on an open set of paths,
// given by one active branch (a velocity bound, a row on x alone, the crossing of two rows, a
// stage row from x_k, or an end of K_k+1). Toppra records those branches in its value pass
// (Toppra::hi_sources and friends); this pass re-evaluates exactly those branches on AutoDiff
// scalars (Eigen), seeded with the slope derivatives of the path dynamics m, c, g and q' at every
// node. Those inputs are smooth (analytic) functions of u: q(s) is linear in u through the
// Hermite basis, and the dynamics are RNEA. Their derivatives are forward differences along the
// 2·dof basis directions, evaluated in one call of the fused path-dynamics kernel (~1e-9
// relative; central differences were 1.4× slower for no measurable gain in the optimiser, and
// the templated RNEA on AutoDiff scalars, tried first, made the gradient 29× the value); q' is
// exact. The kinks of T* all live in the TOPP-RA passes, and those are
// differentiated exactly. The value kernels are not touched: the cost is paid only where a
// gradient is asked for.
//
// At a point where two branches tie (a kink of T*) the result is the derivative of the branch the
// value pass took: a one-sided derivative, which is what a gradient-based optimiser can use.
#include <variant>
#include <vector>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "solvers/path/hermite_path.hpp"
#include "solvers/path/path_grid.hpp"
#include "solvers/robot/path_terms_buffer.hpp"
#include "solvers/robot/robot_model.hpp"
#include "solvers/toppra/toppra.hpp"

namespace robotour {

namespace detail {

// The pass for a chain of kDof joints: the tangents have a fixed width, so nothing allocates and
// the 3-joint pass is the one of before.
template <int kDof>
class SensitivityPass {
 public:
  static constexpr int kSlopes = 2 * kDof;
  using Tangent = Eigen::AutoDiffScalar<Eigen::Matrix<double, kSlopes, 1>>;

  bool gradient(const RobotModel& model, const FusedPathDynamics& smooth, const PathGrid& grid, const Toppra& toppra,
                double& time, Slopes& grad);

 private:
  struct NodeTerms {
    Eigen::Matrix<Tangent, kDof, 1> dq, m, c, g;
    Tangent x_vel;
  };
  // Marks the stages whose rows the recorded branches carry into T (stage_), the ends of K_k
  // whose tangents they need (need_hi_, need_lo_), and the nodes whose velocity bound they use.
  void mark_needed(const Toppra& toppra);
  void differentiate_dynamics(const RobotModel& model, const FusedPathDynamics& smooth, const PathGrid& grid);

  std::vector<NodeTerms> nodes_;
  std::vector<char> stage_, need_hi_, need_lo_, node_;  // node_: a needed stage starts or ends there
  std::vector<char> velocity_;                          // a needed end of K_k is the velocity bound
  std::vector<int> slot_;                               // needed node → its place in buffer_
  std::vector<Tangent> lo_, hi_, x_;
  PathTermsBuffer buffer_;  // the fused kernel's perturbed samples and results (see .cpp)
};

}  // namespace detail

class ToppraSensitivity {
 public:
  // The greedy time and its gradient with respect to the Hermite end slopes of the path that
  // `grid` samples (PathGrid::compute of it: the grid holds its q, q', q'' at the nodes), after
  // `toppra` solved it greedily (solve(model, grid, false) returned ok).
  // Returns false, leaving the outputs unspecified, when the branch structure does not apply: a
  // model with viscous friction (its passes linearise √x around an earlier profile) or a
  // non-finite intermediate. `smooth`: FusedPathDynamics(model, false) when the caller keeps one
  // (built here otherwise).
  bool gradient(const RobotModel& model, const PathGrid& grid, const Toppra& toppra, double& time, Slopes& grad,
                const FusedPathDynamics* smooth = nullptr);

 private:
  // The workspace of the joint count last asked for.
  std::variant<std::monostate, detail::SensitivityPass<3>, detail::SensitivityPass<4>, detail::SensitivityPass<5>,
               detail::SensitivityPass<6>, detail::SensitivityPass<7>>
      pass_;
};

}  // namespace robotour
