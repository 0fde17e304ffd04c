#include "solvers/robot/dynamics.hpp"

namespace robotour {

JointVec gravity_torques(const RobotModel& model, const JointVec& q) {
  const auto e = detail::joint_rotations<double>(model, q);
  const JointVec zero = JointVec::Zero(model.dof());
  return detail::rnea_terms<double, detail::RneaTerms::kGravityOnly>(model, e, zero, zero, -model.gravity);
}

JointMat mass_matrix(const RobotModel& model, const JointVec& q) {
  const int n = model.dof();
  const auto e = detail::joint_rotations<double>(model, q);
  const JointVec zero = JointVec::Zero(n);
  JointMat m(n, n);
  for (int k = 0; k < n; ++k)
    m.col(k) = detail::rnea_terms<double, detail::RneaTerms::kNoVelocity>(model, e, zero, JointVec::Unit(n, k),
                                                                          Vec3::Zero());
  return m;
}

JointVec coriolis_torques(const RobotModel& model, const JointVec& q, const JointVec& qd) {
  const auto e = detail::joint_rotations<double>(model, q);
  return detail::rnea_with_rotations<double>(model, e, qd, JointVec::Zero(model.dof()), Vec3::Zero());
}

PathDynamicsPoint path_dynamics(const RobotModel& model, const JointVec& q, const JointVec& dq, const JointVec& ddq) {
  const int n = model.dof();
  const auto e = detail::joint_rotations<double>(model, q);
  const JointVec zero = JointVec::Zero(n);
  PathDynamicsPoint p;
  using detail::RneaTerms;
  p.m = detail::rnea_terms<double, RneaTerms::kNoVelocity>(model, e, zero, dq, Vec3::Zero());
  p.c = detail::rnea_terms<double, RneaTerms::kFull>(model, e, dq, ddq, Vec3::Zero());
  p.g = detail::rnea_terms<double, RneaTerms::kGravityOnly>(model, e, zero, zero, -model.gravity);
  p.v.resize(n);
  for (int i = 0; i < n; ++i) {
    p.v[i] = model.viscous[i] * dq[i];
    p.g[i] += model.coulomb[i] * (dq[i] > 0.0 ? 1.0 : (dq[i] < 0.0 ? -1.0 : 0.0));
  }
  return p;
}

}  // namespace robotour
