#include "solvers/robot/kinematics.hpp"

namespace robotour {

Vec3 forward_kinematics(const RobotModel& model, RobotData& data, const Vec3& q) {
  Mat3 r = Mat3::Identity();
  Vec3 o = Vec3::Zero();
  for (int i = 0; i < kDof; ++i) {
    const JointModel& j = model.joints[i];
    o = o + r * j.origin;
    r = r * j.rotation * axis_rotation<double>(j.axis, q[i]);
    data.world_rotation[i] = r;
    data.world_origin[i] = o;
  }
  data.tip = o + r * model.tip;
  return data.tip;
}

Vec3 tip_position(const RobotModel& model, const Vec3& q) {
  RobotData data;
  return forward_kinematics(model, data, q);
}

Mat3 tip_jacobian(const RobotModel& model, RobotData& data, const Vec3& q) {
  forward_kinematics(model, data, q);
  Mat3 jac;
  for (int i = 0; i < kDof; ++i) {
    const Vec3 z = data.world_rotation[i] * model.joints[i].axis;
    jac.col(i) = z.cross(data.tip - data.world_origin[i]);
  }
  return jac;
}

}  // namespace robotour
