#pragma once
// Dynamics projected on a Hermite path, sampled on the uniform grid s_k = k/N (docs/transfer.md):
// τ(s_k) = m_k s̈ + c_k ṡ² + v_k ṡ + g_k. The grid object is a reusable workspace: computing
// it again for another path or a smaller N does not allocate.
//
// The terms are stored per joint over the nodes (struct of arrays, PathTermsBuffer), sized by the
// model's real joint count: the fused kernel writes them in place, and the TOPP-RA passes read
// rows m(j), c(j), ... with a compile-time joint count. operator[] gives one node's terms as
// strided views for code that wants joint vectors.
#include <Eigen/Core>
#include <vector>

#include "solvers/path/hermite_path.hpp"
#include "solvers/robot/fused_path_dynamics.hpp"
#include "solvers/robot/path_terms_buffer.hpp"
#include "solvers/robot/robot_model.hpp"

namespace robotour {

// dof() entries of one term at one node, a view into the grid (valid until it is recomputed).
using JointTerms = Eigen::Map<const Eigen::VectorXd, Eigen::Unaligned, Eigen::InnerStride<>>;

// Joint-space terms of one grid point.
struct PathPoint {
  JointTerms dq;  // q'(s_k), for the velocity bound (q'_k)² ṡ² ≤ q̇_b²
  JointTerms m;   // M q'
  JointTerms c;   // M q'' + C(q, q') q'
  JointTerms v;   // viscous ∘ q'
  JointTerms g;   // g(q) + coulomb ∘ sign(q')
};

class PathGrid {
 public:
  // Samples `path` at s_k = k / intervals, k = 0..intervals, with the fused batched kernel
  // (FusedPathDynamics: all points, one sweep over the chain per batch of points).
  // `kernel`: the model's FusedPathDynamics when the caller keeps one (it is built here otherwise;
  // its constants cost about a tenth of a 50-interval grid).
  void compute(const RobotModel& model, const HermitePath& path, int intervals,
               const FusedPathDynamics* kernel = nullptr);
  // The same with the reference RNEA path_dynamics() point by point (tests and benchmarks).
  void compute_reference(const RobotModel& model, const HermitePath& path, int intervals);

  int intervals() const { return intervals_; }
  int dof() const { return terms_.dof(); }
  double ds() const { return 1.0 / intervals_; }
  PathPoint operator[](int k) const;
  // Whether the last compute was the fused kernel's (the sensitivity pass reuses its values).
  bool fused() const { return fused_; }

  // Joint j's term at the nodes 0..intervals().
  const double* q(int j) const { return terms_.row(PathTermsBuffer::kQ, j); }
  const double* dq(int j) const { return terms_.row(PathTermsBuffer::kDq, j); }
  const double* ddq(int j) const { return terms_.row(PathTermsBuffer::kDdq, j); }
  const double* m(int j) const { return terms_.row(PathTermsBuffer::kM, j); }
  const double* c(int j) const { return terms_.row(PathTermsBuffer::kC, j); }
  const double* g(int j) const { return terms_.row(PathTermsBuffer::kG, j); }
  const double* v(int j) const { return viscous_.data() + static_cast<std::size_t>(j) * terms_.stride(); }

 private:
  void resize(int intervals, int dof);
  // The q, q', q'' rows from `path` at the nodes.
  void sample(const HermitePath& path);
  // v = viscous ∘ q' from the q' rows.
  void fill_viscous(const RobotModel& model);

  PathTermsBuffer terms_;
  std::vector<double> viscous_;  // v, per joint with the buffer's stride
  int intervals_ = 0;
  bool fused_ = false;
};

}  // namespace robotour
