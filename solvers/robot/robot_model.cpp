#include "solvers/robot/robot_model.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <string>

namespace robotour {


void LinkInertia::add(const LinkInertia& other) {
  const double total = mass + other.mass;
  if (total <= 0.0) {  // massless bodies: only rotational inertia adds
    inertia += other.inertia;
    return;
  }
  const Vec3 c = (mass * com + other.mass * other.com) / total;
  auto shifted = [&c](const LinkInertia& b) {  // parallel-axis theorem to the common CoM
    const Vec3 d = b.com - c;
    return Mat3(b.inertia + b.mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
  };
  inertia = shifted(*this) + shifted(other);
  com = c;
  mass = total;
}

LinkInertia LinkInertia::point_mass(double m, const Vec3& p) {
  LinkInertia b;
  b.mass = m;
  b.com = p;
  return b;
}

LinkInertia LinkInertia::transformed(const Mat3& rotation, const Vec3& origin) const {
  LinkInertia b;
  b.mass = mass;
  b.com = rotation * com + origin;
  b.inertia = rotation * inertia * rotation.transpose();
  return b;
}

RobotModel RobotModel::with_dof(int dof) {
  if (dof < kMinDof || dof > kMaxDof)
    throw ModelError("a robot needs " + std::to_string(kMinDof) + " to " + std::to_string(kMaxDof) +
                     " moving joints, not " + std::to_string(dof));
  RobotModel m;
  m.joints.resize(dof);
  m.torque_limits = JointVec::Constant(dof, kUnboundedLimit);
  m.velocity_limits = JointVec::Constant(dof, kUnboundedLimit);
  m.lower = JointVec::Constant(dof, -kUnboundedLimit);
  m.upper = JointVec::Constant(dof, kUnboundedLimit);
  m.viscous = JointVec::Zero(dof);
  m.coulomb = JointVec::Zero(dof);
  return m;
}

void RobotModel::add_payload(double mass) {
  if (!(mass >= 0.0) || !std::isfinite(mass)) throw ModelError("payload must be a finite mass >= 0 kg");
  joints.back().link.add(LinkInertia::point_mass(mass, tip));
  payload += mass;
}

void RobotModel::validate() const {
  auto fail = [this](const std::string& what) { throw ModelError("robot '" + name + "': " + what); };
  const int n = dof();
  if (n < kMinDof || n > kMaxDof)
    fail("has " + std::to_string(n) + " moving joints, expected " + std::to_string(kMinDof) + " to " +
         std::to_string(kMaxDof));
  for (const JointVec* v : {&torque_limits, &velocity_limits, &lower, &upper, &viscous, &coulomb})
    if (v->size() != n) fail("a joint bound or friction vector does not have one entry per joint");
  for (int i = 0; i < n; ++i) {
    const JointModel& j = joints[i];
    const std::string jn = "joint '" + j.name + "'";
    if (!j.rotation.allFinite() || !j.origin.allFinite() || !j.axis.allFinite() || !j.link.com.allFinite())
      fail(jn + " has a non-finite transform or axis");
    if (std::abs(j.axis.norm() - 1.0) > 1e-9) fail(jn + " axis is not a unit vector");
    if (!(j.link.mass >= 0.0) || !std::isfinite(j.link.mass)) fail(jn + " link mass must be >= 0 kg");
    const Mat3& I = j.link.inertia;
    if (!I.allFinite() || (I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + I.cwiseAbs().maxCoeff()))
      fail(jn + " link inertia is not a finite symmetric matrix");
    const Vec3 ev = Eigen::SelfAdjointEigenSolver<Mat3>(I, Eigen::EigenvaluesOnly).eigenvalues();
    if (ev.minCoeff() < -1e-12) fail(jn + " link inertia is not positive semi-definite");
    if (ev[0] + ev[1] < ev[2] - 1e-9 * (1.0 + ev[2]))
      fail(jn + " link inertia violates the triangle inequality (no rigid body has it)");
    if (!(torque_limits[i] > 0.0) || !std::isfinite(torque_limits[i])) fail(jn + " torque limit must be > 0");
    if (!(velocity_limits[i] > 0.0) || !std::isfinite(velocity_limits[i])) fail(jn + " velocity limit must be > 0");
    if (!(lower[i] < upper[i])) fail(jn + " position limits must satisfy lower < upper");
    if (!(viscous[i] >= 0.0) || !(coulomb[i] >= 0.0)) fail(jn + " friction coefficients must be >= 0");
  }
  if (!tip.allFinite() || !gravity.allFinite()) fail("tip or gravity is not finite");
  for (const Vec3& g : guarded_points)
    if (!g.allFinite()) fail("a guarded point of the last link is not finite");
}

std::string RobotModel::fingerprint() const {
  std::string out = "robot/1";
  char buf[40];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, " %a", v);
    out += buf;
  };
  auto put3 = [&](const Vec3& v) { for (int k = 0; k < 3; ++k) put(v[k]); };
  // The count of numbers (40·dof + 6) tells the joint count, so 3-joint keys are those of before.
  auto put_joints = [&](const JointVec& v) { for (int k = 0; k < v.size(); ++k) put(v[k]); };
  for (const JointModel& j : joints) {
    for (int r = 0; r < 3; ++r) put3(j.rotation.row(r).transpose());
    put3(j.origin);
    put3(j.axis);
    put(j.link.mass);
    put3(j.link.com);
    for (int r = 0; r < 3; ++r) put3(j.link.inertia.row(r).transpose());
  }
  put3(tip);
  put3(gravity);
  put_joints(torque_limits);
  put_joints(velocity_limits);
  put_joints(lower);
  put_joints(upper);
  put_joints(viscous);
  put_joints(coulomb);
  // Only when present, so the keys of a model without them are those of before.
  if (!guarded_points.empty()) out += " guarded";
  for (const Vec3& g : guarded_points) put3(g);
  return out;
}

}  // namespace robotour
