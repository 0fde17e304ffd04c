#include "solvers/robot/batched_kinematics.hpp"

#include <stdexcept>

#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/lane_math.hpp"

namespace robotour {

// See lane_math.hpp: GCC reports the by-value Pack ABI at the end of the file.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace {

using lanes::Pack;
using KernelJoint = detail::BatchedJoint;

// Every batch of kLanes configurations: the chain of axis-aligned frames (batched_kinematics.hpp).
ROBOTOUR_LANE_KERNEL void evaluate_batches(const KernelJoint* joints, int dof, const double (*points)[3], int n_points,
                                           const double* const* q, int padded, double* out) {
  const auto slot = [&](int row, int k) { return out + static_cast<std::size_t>(row) * padded + k; };
  for (int k = 0; k < padded; k += lanes::kLanes) {
    Pack v[3][3] = {}, o[3] = {};  // set by joint 0
    for (int i = 0; i < dof; ++i) {
      const KernelJoint& jt = joints[i];
      Pack m[3][3];
      for (int r = 0; r < 3; ++r) {
        if (i == 0) {
          o[r] = lanes::broadcast(jt.p[r]);
          for (int c = 0; c < 3; ++c) m[r][c] = lanes::broadcast(jt.j[r][c]);
        } else {
          o[r] = o[r] + v[r][0] * jt.p[0] + v[r][1] * jt.p[1] + v[r][2] * jt.p[2];
          for (int c = 0; c < 3; ++c) m[r][c] = v[r][0] * jt.j[0][c] + v[r][1] * jt.j[1][c] + v[r][2] * jt.j[2][c];
        }
        lanes::store(slot(i * 3 + r, k), o[r]);
      }
      Pack s, c;
      lanes::sincos(lanes::load(q[i] + k), s, c);
      for (int r = 0; r < 3; ++r) {
        const Pack m0 = m[r][0], m1 = m[r][1];
        v[r][0] = c * m0 + s * m1;
        v[r][1] = c * m1 - s * m0;
        v[r][2] = m[r][2];
        lanes::store(slot((dof + i) * 3 + r, k), v[r][2]);
      }
    }
    for (int p = 0; p < n_points; ++p)
      for (int r = 0; r < 3; ++r)
        lanes::store(slot((2 * dof + p) * 3 + r, k),
                     o[r] + v[r][0] * points[p][0] + v[r][1] * points[p][1] + v[r][2] * points[p][2]);
  }
}

}  // namespace

static_assert(BatchedKinematics::kBatch == lanes::kLanes);

BatchedKinematics::BatchedKinematics(const RobotModel& model)
    : dof_(model.dof()), points_(1 + static_cast<int>(model.guarded_points.size())) {
  const std::array<AxisAlignedJoint, kMaxDof> frames = axis_aligned_joints(model);
  for (int i = 0; i < dof_; ++i)
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) joints_[i].j[r][c] = frames[i].rotation(r, c);
      joints_[i].p[r] = frames[i].origin[r];
    }
  const Mat3& last_basis = frames[dof_ - 1].basis;
  local_points_.push_back({});
  const Vec3 tip = last_basis.transpose() * model.tip;
  local_points_.back() = {tip[0], tip[1], tip[2]};
  for (const Vec3& g : model.guarded_points) {
    const Vec3 l = last_basis.transpose() * g;
    local_points_.push_back({l[0], l[1], l[2]});
  }
}

void BatchedKinematics::resize(BatchedFrames& frames, int count) const {
  frames.count = count;
  frames.padded = (count + kBatch - 1) / kBatch * kBatch;
  frames.dof = dof_;
  frames.points = points_;
  frames.data.assign(static_cast<std::size_t>(3 * (2 * dof_ + points_)) * frames.padded, 0.0);
}

void BatchedKinematics::evaluate(const std::vector<std::vector<double>>& q, BatchedFrames& frames) const {
  if (static_cast<int>(q.size()) != dof_ || frames.dof != dof_)
    throw std::invalid_argument("BatchedKinematics: joint count does not match the model");
  const double* rows[kMaxDof];
  for (int j = 0; j < dof_; ++j) {
    if (static_cast<int>(q[j].size()) < frames.padded)
      throw std::invalid_argument("BatchedKinematics: inputs shorter than the padded count");
    rows[j] = q[j].data();
  }
  evaluate_batches(joints_.data(), dof_, reinterpret_cast<const double(*)[3]>(local_points_.data()), points_, rows, frames.padded,
                   frames.data.data());
}

}  // namespace robotour
