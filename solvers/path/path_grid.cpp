#include "solvers/path/path_grid.hpp"

#include <stdexcept>

#include "solvers/robot/dynamics.hpp"

namespace robotour {

void PathGrid::resize(int intervals, int dof) {
  if (intervals < 1) throw std::invalid_argument("path grid needs at least one interval");
  terms_.resize(dof, intervals + 1);
  const std::size_t size = static_cast<std::size_t>(dof) * terms_.stride();
  if (viscous_.size() < size) viscous_.resize(size);
  intervals_ = intervals;
}

void PathGrid::sample(const HermitePath& path) {
  const double ds = 1.0 / intervals_;
  for (int j = 0; j < dof(); ++j) {
    double* q = terms_.row(PathTermsBuffer::kQ, j);
    double* dq = terms_.row(PathTermsBuffer::kDq, j);
    double* ddq = terms_.row(PathTermsBuffer::kDdq, j);
    for (int k = 0; k <= intervals_; ++k) path.evaluate_joint(j, k * ds, q[k], dq[k], ddq[k]);
  }
}

void PathGrid::fill_viscous(const RobotModel& model) {
  for (int j = 0; j < dof(); ++j) {
    const double* dq = this->dq(j);
    double* v = viscous_.data() + static_cast<std::size_t>(j) * terms_.stride();
    for (int k = 0; k <= intervals_; ++k) v[k] = model.viscous[j] * dq[k];
  }
}

void PathGrid::compute(const RobotModel& model, const HermitePath& path, int intervals,
                       const FusedPathDynamics* kernel) {
  resize(intervals, model.dof());
  sample(path);
  terms_.evaluate(kernel ? *kernel : FusedPathDynamics(model));
  fill_viscous(model);
  fused_ = true;
}

void PathGrid::compute_reference(const RobotModel& model, const HermitePath& path, int intervals) {
  resize(intervals, model.dof());
  sample(path);
  JointVec q(dof()), dq(dof()), ddq(dof());
  for (int k = 0; k <= intervals; ++k) {
    for (int j = 0; j < dof(); ++j) {
      q[j] = terms_.row(PathTermsBuffer::kQ, j)[k];
      dq[j] = terms_.row(PathTermsBuffer::kDq, j)[k];
      ddq[j] = terms_.row(PathTermsBuffer::kDdq, j)[k];
    }
    const PathDynamicsPoint p = path_dynamics(model, q, dq, ddq);
    for (int j = 0; j < dof(); ++j) {
      terms_.row(PathTermsBuffer::kM, j)[k] = p.m[j];
      terms_.row(PathTermsBuffer::kC, j)[k] = p.c[j];
      terms_.row(PathTermsBuffer::kG, j)[k] = p.g[j];
    }
  }
  fill_viscous(model);
  fused_ = false;
}

PathPoint PathGrid::operator[](int k) const {
  const int n = dof();
  const Eigen::InnerStride<> stride(terms_.stride());
  return {JointTerms(dq(0) + k, n, stride), JointTerms(m(0) + k, n, stride), JointTerms(c(0) + k, n, stride),
          JointTerms(v(0) + k, n, stride), JointTerms(g(0) + k, n, stride)};
}

}  // namespace robotour
