#pragma once
// Recursive Newton–Euler inverse dynamics of the joint chain, templated on the scalar type so
// that Eigen's AutoDiffScalar can differentiate it. Everything is expressed in local joint frames;
// nothing allocates.
#include "solvers/robot/robot_model.hpp"

namespace robotour {

namespace detail {

// Joint-frame rotations E_i (parent -> joint i, joint angle included). Computed once per q and
// shared by every RNEA "channel" evaluated at that configuration.
template <class S>
std::array<Mat3T<S>, kMaxDof> joint_rotations(const RobotModel& model, const JointVecT<S>& q) {
  std::array<Mat3T<S>, kMaxDof> e;
  for (int i = 0; i < model.dof(); ++i)
    e[i] = model.joints[i].rotation.template cast<S>() * axis_rotation<S>(model.joints[i].axis, q[i]);
  return e;
}

// Which RNEA inputs are identically zero. The mass channel (q̇ = 0) and the gravity channel
// (q̇ = q̈ = 0) of path_dynamics, gravity_torques and mass_matrix skip the terms that vanish; the
// skipped terms are exact zeros, so the results are bit-identical to the full pass.
enum class RneaTerms { kFull, kNoVelocity, kGravityOnly };

// RNEA for given joint rotations: τ = M(q) qdd + C(q, qd) qd − (mass terms) · base_accel, where
// base_accel is the linear acceleration imposed on the world frame (−gravity to include gravity).
// With kNoVelocity qd is ignored (taken as zero), with kGravityOnly qd and qdd are.
template <class S, RneaTerms kTerms = RneaTerms::kFull>
JointVecT<S> rnea_terms(const RobotModel& model, const std::array<Mat3T<S>, kMaxDof>& e, const JointVecT<S>& qd,
                        const JointVecT<S>& qdd, const Vec3T<S>& base_accel) {
  constexpr bool kVelocity = kTerms == RneaTerms::kFull;
  constexpr bool kAcceleration = kTerms != RneaTerms::kGravityOnly;
  const int n = model.dof();
  std::array<Vec3T<S>, kMaxDof> force, moment;
  Vec3T<S> w = Vec3T<S>::Zero(), dw = Vec3T<S>::Zero(), a = base_accel;  // parent frame quantities
  for (int i = 0; i < n; ++i) {
    const JointModel& j = model.joints[i];
    const Vec3T<S> p = j.origin.template cast<S>();
    const Vec3T<S> z = j.axis.template cast<S>();
    const Mat3T<S> et = e[i].transpose();
    const Vec3T<S> c = j.link.com.template cast<S>();
    const Mat3T<S> inertia = j.link.inertia.template cast<S>();
    // Acceleration of joint i's origin, still in the parent frame, then rotated in.
    Vec3T<S> a_origin = a;
    if constexpr (kAcceleration) a_origin += dw.cross(p);
    if constexpr (kVelocity) a_origin += w.cross(w.cross(p));
    a = et * a_origin;
    Vec3T<S> a_com = a;
    if constexpr (kVelocity) {
      const Vec3T<S> w_in = et * w;
      w = w_in + z * qd[i];
      dw = et * dw + z * qdd[i] + w_in.cross(z * qd[i]);
      a_com += dw.cross(c);
      a_com += w.cross(w.cross(c));
    } else if constexpr (kAcceleration) {
      dw = et * dw + z * qdd[i];
      a_com += dw.cross(c);
    }
    force[i] = S(j.link.mass) * a_com;
    if constexpr (kVelocity) {
      moment[i] = inertia * dw + w.cross(inertia * w) + c.cross(force[i]);
    } else if constexpr (kAcceleration) {
      moment[i] = inertia * dw + c.cross(force[i]);
    } else {
      moment[i] = c.cross(force[i]);
    }
  }
  JointVecT<S> tau(n);
  Vec3T<S> f_child = Vec3T<S>::Zero(), n_child = Vec3T<S>::Zero();
  for (int i = n - 1; i >= 0; --i) {
    Vec3T<S> f = force[i], moment_i = moment[i];
    if (i + 1 < n) {
      const Vec3T<S> f_in = e[i + 1] * f_child;  // child's wrench in this frame
      f += f_in;
      moment_i += e[i + 1] * n_child + model.joints[i + 1].origin.template cast<S>().cross(f_in);
    }
    tau[i] = moment_i.dot(model.joints[i].axis.template cast<S>());
    f_child = f;
    n_child = moment_i;
  }
  return tau;
}

template <class S>
JointVecT<S> rnea_with_rotations(const RobotModel& model, const std::array<Mat3T<S>, kMaxDof>& e,
                                 const JointVecT<S>& qd, const JointVecT<S>& qdd, const Vec3T<S>& base_accel) {
  return rnea_terms<S, RneaTerms::kFull>(model, e, qd, qdd, base_accel);
}

}  // namespace detail

// Rigid-body torques M(q) qdd + C(q, qd) qd + g(q), without friction.
template <class S>
JointVecT<S> rnea(const RobotModel& model, const JointVecT<S>& q, const JointVecT<S>& qd, const JointVecT<S>& qdd) {
  const auto e = detail::joint_rotations<S>(model, q);
  return detail::rnea_with_rotations<S>(model, e, qd, qdd, (-model.gravity).template cast<S>());
}

// Joint friction torques viscous ∘ qd + coulomb ∘ sign(qd).
template <class S>
JointVecT<S> friction_torques(const RobotModel& model, const JointVecT<S>& qd) {
  JointVecT<S> tau(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const S sign = qd[i] > S(0) ? S(1) : (qd[i] < S(0) ? S(-1) : S(0));
    tau[i] = S(model.viscous[i]) * qd[i] + S(model.coulomb[i]) * sign;
  }
  return tau;
}

// Full inverse dynamics τ = M q̈ + C q̇ + g + friction: what the motors must deliver.
template <class S>
JointVecT<S> inverse_dynamics(const RobotModel& model, const JointVecT<S>& q, const JointVecT<S>& qd,
                              const JointVecT<S>& qdd) {
  return rnea<S>(model, q, qd, qdd) + friction_torques<S>(model, qd);
}

JointVec gravity_torques(const RobotModel& model, const JointVec& q);
JointMat mass_matrix(const RobotModel& model, const JointVec& q);
// Coriolis and centrifugal torques C(q, qd) qd.
JointVec coriolis_torques(const RobotModel& model, const JointVec& q, const JointVec& qd);

// Dynamics projected on a path q(s) at one point (docs/transfer.md), for ṡ > 0:
//   τ = m s̈ + c ṡ² + v ṡ + g,  m = M q',  c = M q'' + C(q, q') q',  g = g(q) + coulomb ∘ sign(q'),
//   v = viscous ∘ q'. One set of joint rotations serves the three RNEA channels.
struct PathDynamicsPoint {
  JointVec m, c, v, g;
};
PathDynamicsPoint path_dynamics(const RobotModel& model, const JointVec& q, const JointVec& dq, const JointVec& ddq);

}  // namespace robotour
