#include "solvers/robot/kinematics.hpp"

#include <cmath>

namespace robotour {

Vec3 forward_kinematics(const RobotModel& model, RobotData& data, const JointVec& q) {
  Mat3 r = Mat3::Identity();
  Vec3 o = Vec3::Zero();
  for (int i = 0; i < model.dof(); ++i) {
    const JointModel& j = model.joints[i];
    o = o + r * j.origin;
    r = r * j.rotation * axis_rotation<double>(j.axis, q[i]);
    data.world_rotation[i] = r;
    data.world_origin[i] = o;
  }
  data.tip = o + r * model.tip;
  return data.tip;
}

namespace {
// An orthonormal right-handed basis (columns u, v, a) whose third axis is the unit joint axis a.
Mat3 joint_axis_basis(const Vec3& a) {
  int least = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(a[k]) < std::abs(a[least])) least = k;
  const Vec3 u = a.cross(Vec3::Unit(least)).normalized();
  Mat3 q;
  q.col(0) = u;
  q.col(1) = a.cross(u);
  q.col(2) = a;
  return q;
}
}  // namespace

std::array<AxisAlignedJoint, kMaxDof> axis_aligned_joints(const RobotModel& model) {
  std::array<AxisAlignedJoint, kMaxDof> out{};
  Mat3 parent_basis = Mat3::Identity();  // the world frame is kept as it is
  for (int i = 0; i < model.dof(); ++i) {
    const JointModel& jm = model.joints[i];
    AxisAlignedJoint& a = out[i];
    a.basis = joint_axis_basis(jm.axis.normalized());
    a.rotation = parent_basis.transpose() * jm.rotation * a.basis;
    a.origin = parent_basis.transpose() * jm.origin;
    parent_basis = a.basis;
  }
  return out;
}

Vec3 tip_position(const RobotModel& model, const JointVec& q) {
  RobotData data;
  return forward_kinematics(model, data, q);
}

TipJacobian tip_jacobian(const RobotModel& model, RobotData& data, const JointVec& q) {
  forward_kinematics(model, data, q);
  TipJacobian jac(3, model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const Vec3 z = data.world_rotation[i] * model.joints[i].axis;
    jac.col(i) = z.cross(data.tip - data.world_origin[i]);
  }
  return jac;
}

PoseJacobian pose_jacobian(const RobotModel& model, RobotData& data, const JointVec& q) {
  forward_kinematics(model, data, q);
  PoseJacobian jac(6, model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const Vec3 z = data.world_rotation[i] * model.joints[i].axis;
    jac.col(i) << z.cross(data.tip - data.world_origin[i]), z;
  }
  return jac;
}

}  // namespace robotour
