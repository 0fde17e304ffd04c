#include "solvers/path/path_grid.hpp"

#include <algorithm>
#include <stdexcept>

#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/fused_path_dynamics.hpp"

namespace robotour {

namespace {
enum SoaRow { kQ, kDq, kDdq, kM, kC, kG, kSoaRows };
}  // namespace

void PathGrid::resize(int intervals, int dof) {
  if (intervals < 1) throw std::invalid_argument("path grid needs at least one interval");
  if (points_.size() < static_cast<std::size_t>(intervals) + 1) points_.resize(intervals + 1);
  if (dof != dof_ || intervals > intervals_)  // fixed-capacity vectors: resizing does not allocate
    for (int k = 0; k <= intervals; ++k)
      for (JointVec* v : {&points_[k].dq, &points_[k].m, &points_[k].c, &points_[k].v, &points_[k].g}) v->resize(dof);
  intervals_ = intervals;
  dof_ = dof;
}

void PathGrid::compute(const RobotModel& model, const HermitePath& path, int intervals) {
  const int dof = model.dof();
  resize(intervals, dof);
  constexpr int kBatch = FusedPathDynamics::kBatch;
  const int count = (intervals + 1 + kBatch - 1) / kBatch * kBatch;
  if (count > stride_) {
    stride_ = count;
    soa_.assign(static_cast<std::size_t>(kSoaRows) * kMaxDof * stride_, 0.0);
  }
  auto row = [&](int j, SoaRow what) { return soa_.data() + static_cast<std::size_t>(kSoaRows * j + what) * stride_; };
  const double ds = 1.0 / intervals;
  JointVec q, dq, ddq;
  for (int k = 0; k < count; ++k) {
    path.evaluate(std::min(k, intervals) * ds, q, dq, ddq);  // padding repeats the last point
    for (int j = 0; j < dof; ++j) {
      row(j, kQ)[k] = q[j];
      row(j, kDq)[k] = dq[j];
      row(j, kDdq)[k] = ddq[j];
    }
  }
  PathSamplesSoa in;
  PathTermsSoa out;
  for (int j = 0; j < dof; ++j) {
    in.q[j] = row(j, kQ);
    in.dq[j] = row(j, kDq);
    in.ddq[j] = row(j, kDdq);
    out.m[j] = row(j, kM);
    out.c[j] = row(j, kC);
    out.g[j] = row(j, kG);
  }
  FusedPathDynamics(model).evaluate(in, count, out);
  for (int k = 0; k <= intervals; ++k) {
    PathPoint& p = points_[k];
    for (int j = 0; j < dof; ++j) {
      p.dq[j] = in.dq[j][k];
      p.m[j] = out.m[j][k];
      p.c[j] = out.c[j][k];
      p.g[j] = out.g[j][k];
      p.v[j] = model.viscous[j] * p.dq[j];
    }
  }
}

void PathGrid::compute_reference(const RobotModel& model, const HermitePath& path, int intervals) {
  resize(intervals, model.dof());
  const double ds = 1.0 / intervals;
  for (int k = 0; k <= intervals; ++k) {
    JointVec q, dq, ddq;
    path.evaluate(k * ds, q, dq, ddq);
    const PathDynamicsPoint p = path_dynamics(model, q, dq, ddq);
    PathPoint& out = points_[k];
    out.dq = dq;
    out.m = p.m;
    out.c = p.c;
    out.v = p.v;
    out.g = p.g;
  }
}

}  // namespace robotour
