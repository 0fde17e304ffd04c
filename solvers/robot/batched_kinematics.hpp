#pragma once
// Forward kinematics of many configurations at once, kLanes per register (lane_math), for the
// optimisers' sampled plane rows: per configuration the world origin and axis of every joint and
// the world position of every guarded point (the tip, then RobotModel::guarded_points).
//
// As in FusedPathDynamics, each joint frame is re-expressed in a constant basis B_i whose z is the
// joint axis: with V_i = R_i·B_i (R_i the joint's world orientation), V_i = V_i−1·J_i·Rz(q_i) with
// the constant J_i = B_i−1ᵀ·rotation_i·B_i, the joint's world axis is V_i's third column and a
// point g of the last link is at o_last + V_last·(B_lastᵀ g). One constant 3×3 product and a
// rotation about z per joint, and the sines and cosines lane-parallel, instead of two general
// 3×3 products and a libm sincos per joint and configuration. The results agree with
// forward_kinematics() to rounding (tests/unit/test_batched_kinematics.cpp: 1e-13 m and rad).
#include <array>
#include <vector>

#include "solvers/robot/robot_model.hpp"

namespace robotour {

// Outputs in struct-of-arrays form, each [component][configuration]; `count` configurations,
// padded to a multiple of kBatch.
struct BatchedFrames {
  int count = 0, padded = 0;
  std::vector<double> data;  // origin[j][xyz], axis[j][xyz], point[p][xyz], each `padded` long
  int dof = 0, points = 0;
  const double* origin(int joint, int xyz) const { return data.data() + ((joint * 3 + xyz) * padded); }
  const double* axis(int joint, int xyz) const { return data.data() + (((dof + joint) * 3 + xyz) * padded); }
  const double* point(int p, int xyz) const { return data.data() + (((2 * dof + p) * 3 + xyz) * padded); }
  Vec3 origin_at(int joint, int k) const { return {origin(joint, 0)[k], origin(joint, 1)[k], origin(joint, 2)[k]}; }
  Vec3 axis_at(int joint, int k) const { return {axis(joint, 0)[k], axis(joint, 1)[k], axis(joint, 2)[k]}; }
  Vec3 point_at(int p, int k) const { return {point(p, 0)[k], point(p, 1)[k], point(p, 2)[k]}; }
};

namespace detail {
// One joint's constants in the axis-aligned frames.
struct BatchedJoint {
  double j[3][3];  // B_i−1ᵀ · rotation_i · B_i
  double p[3];     // B_i−1ᵀ · origin_i: the joint's origin in the parent's axis-aligned frame
};
}  // namespace detail

class BatchedKinematics {
 public:
  static constexpr int kBatch = 8;  // configurations per register

  explicit BatchedKinematics(const RobotModel& model);

  // q[j][k]: joint j of configuration k, k < frames.padded (pad the inputs; see resize).
  void resize(BatchedFrames& frames, int count) const;
  void evaluate(const std::vector<std::vector<double>>& q, BatchedFrames& frames) const;

  int guarded_count() const { return points_; }

 private:
  int dof_ = 0, points_ = 0;
  std::array<detail::BatchedJoint, kMaxDof> joints_{};
  std::vector<std::array<double, 3>> local_points_;  // B_lastᵀ · (tip, guarded points)
};

}  // namespace robotour
