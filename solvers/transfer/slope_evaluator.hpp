#pragma once
// The function every path optimiser minimises: the TOPP-RA time T*(u) of the Hermite path with end
// slopes u between a fixed pair of configurations, on the coarse grid, with the greedy profile
// (feasible, and within ~1e-4 of the exact time where it is not certified; the verification of
// the chosen path is exact). The geometry is the optimiser's constraint rows
// (sampled_constraints.hpp); certified() is the verification's own check of a candidate.
#include "solvers/path/hermite_path.hpp"
#include "solvers/path/path_grid.hpp"
#include "solvers/robot/robot_model.hpp"
#include "solvers/toppra/toppra.hpp"
#include "solvers/toppra/toppra_sensitivity.hpp"
#include "solvers/transfer/path_geometry.hpp"

namespace robotour {

class SlopeEvaluator {
 public:
  SlopeEvaluator(const RobotModel& model, const PathGeometry& geometry, int grid, int check_intervals);

  void set_pair(const JointVec& qa, const JointVec& qb);
  const JointVec& qa() const { return qa_; }
  const JointVec& qb() const { return qb_; }
  const PathGeometry& geometry() const { return geometry_; }
  const RobotModel& model() const { return model_; }

  // T*(u) on the coarse grid, ignoring geometry; +inf when the path has no feasible time law.
  double time(const Slopes& u);
  // T*(u) and dT*/du (ToppraSensitivity: exact along the greedy pass's active branches, one-sided
  // at a kink), for the cubic's end slopes and for the richer path family's parameters
  // (hermite_path.hpp) alike. Where that does not apply (viscous friction) the gradient is taken
  // by central differences of time(), for the richer family by forward differences. grad is left
  // unspecified when the time is +inf.
  double time_and_gradient(const Slopes& u, Slopes& grad);
  // Whether the path passes the verification's geometry check.
  bool certified(const Slopes& u) const;

  int evaluations() const { return evaluations_; }  // TOPP-RA solves since set_pair (not the reused ones)
  int gradients() const { return gradients_; }      // exact gradients since set_pair

 private:
  const RobotModel& model_;
  const PathGeometry& geometry_;
  int grid_, check_intervals_;
  JointVec qa_, qb_;
  // Solves TOPP-RA at u unless path_grid_ and toppra_ already hold u's solve. An SQP asks for
  // the value of a line-search point and then for the gradient at the point it accepts, which
  // is the same point: the gradient pass then reuses that solve's recorded branches.
  const ToppraResult& solve_at(const Slopes& u);
  // The kernel's model constants, with and without Coulomb friction (the sensitivity's).
  FusedPathDynamics kernel_, smooth_kernel_;
  PathGrid path_grid_;
  Toppra toppra_;
  Slopes solved_u_;        // the slopes path_grid_ and toppra_ describe (when solved_ is set)
  bool solved_ = false;
  ToppraResult solved_result_;
  ToppraSensitivity sensitivity_;
  int evaluations_ = 0;
  int gradients_ = 0;
};

}  // namespace robotour
