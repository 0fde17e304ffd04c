#pragma once
// Path dynamics m = M q', c = M q'' + C(q, q') q', g = g(q) + coulomb ∘ sign(q') at many path
// points at once: ONE forward/backward sweep over the chain carries the three RNEA channels of
// path_dynamics() (mass, full, gravity) side by side, on kBatch points per register (lane_math).
//
// Each joint frame is re-expressed in a constant basis whose z is the joint axis, so a joint
// rotation is Rz(q) after a fixed matrix, ω += q̇·e_z and τ_i is a z component: fewer operations
// than the general axis of the reference RNEA. The results agree with path_dynamics() to rounding
// (tests/unit/test_dynamics.cpp checks 1e-12 relative on both presets with payload and friction).
// The kernel is instantiated for every joint count kMinDof..kMaxDof (the chain loops unroll at
// compile time, as they did for the fixed 3-joint chain) and picked by the model's dof().
#include <array>

#include "solvers/robot/robot_model.hpp"

namespace robotour {

// Inputs and outputs in struct-of-arrays form: q[j][k] is joint j at point k.
struct PathSamplesSoa {
  const double* q[kMaxDof];
  const double* dq[kMaxDof];
  const double* ddq[kMaxDof];
};
struct PathTermsSoa {
  double* m[kMaxDof];
  double* c[kMaxDof];
  double* g[kMaxDof];  // including coulomb ∘ sign(q')
};

class FusedPathDynamics {
 public:
  static constexpr int kBatch = 8;  // points per register; evaluate() takes a multiple of it

  // `coulomb` false: the model's kernel without its Coulomb friction (the smooth model the slope
  // derivatives are taken on).
  explicit FusedPathDynamics(const RobotModel& model, bool coulomb = true);

  // Points 0..count−1; count must be a multiple of kBatch (pad the inputs).
  void evaluate(const PathSamplesSoa& in, int count, const PathTermsSoa& out) const;

  // Model constants in the axis-aligned joint frames (x_parent = rotation · Rz(q) · x_joint).
  struct Joint {
    double rotation[3][3];
    double origin[3];  // in the parent's frame
    double com[3];
    double inertia[3][3];
    double mass;
  };

 private:
  int dof_ = 0;
  std::array<Joint, kMaxDof> joints_{};
  double minus_gravity_[3];  // base acceleration of the gravity channel, in joint 0's parent frame
  double coulomb_[kMaxDof] = {};
};

}  // namespace robotour
