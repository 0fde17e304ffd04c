#include "solvers/robot/dynamics.hpp"

namespace robotour {

Vec3 gravity_torques(const RobotModel& model, const Vec3& q) {
  const auto e = detail::joint_rotations<double>(model, q);
  return detail::rnea_terms<double, detail::RneaTerms::kGravityOnly>(model, e, Vec3::Zero(), Vec3::Zero(),
                                                                      -model.gravity);
}

Mat3 mass_matrix(const RobotModel& model, const Vec3& q) {
  const auto e = detail::joint_rotations<double>(model, q);
  Mat3 m;
  for (int k = 0; k < kDof; ++k)
    m.col(k) = detail::rnea_terms<double, detail::RneaTerms::kNoVelocity>(model, e, Vec3::Zero(), Vec3::Unit(k),
                                                                          Vec3::Zero());
  return m;
}

Vec3 coriolis_torques(const RobotModel& model, const Vec3& q, const Vec3& qd) {
  const auto e = detail::joint_rotations<double>(model, q);
  return detail::rnea_with_rotations<double>(model, e, qd, Vec3::Zero(), Vec3::Zero());
}

PathDynamicsPoint path_dynamics(const RobotModel& model, const Vec3& q, const Vec3& dq, const Vec3& ddq) {
  const auto e = detail::joint_rotations<double>(model, q);
  PathDynamicsPoint p;
  using detail::RneaTerms;
  p.m = detail::rnea_terms<double, RneaTerms::kNoVelocity>(model, e, Vec3::Zero(), dq, Vec3::Zero());
  p.c = detail::rnea_terms<double, RneaTerms::kFull>(model, e, dq, ddq, Vec3::Zero());
  p.g = detail::rnea_terms<double, RneaTerms::kGravityOnly>(model, e, Vec3::Zero(), Vec3::Zero(), -model.gravity);
  for (int i = 0; i < kDof; ++i) {
    p.v[i] = model.viscous[i] * dq[i];
    p.g[i] += model.coulomb[i] * (dq[i] > 0.0 ? 1.0 : (dq[i] < 0.0 ? -1.0 : 0.0));
  }
  return p;
}

}  // namespace robotour
