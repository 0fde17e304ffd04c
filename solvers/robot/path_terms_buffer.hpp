#pragma once
// The fused path-dynamics kernel's inputs (q, q', q'') and outputs (m, c, g) at many points, in
// the struct-of-arrays form it reads and writes: term t of joint j at point k is
// data[(t·dof + j)·stride + k]. Sized by the model's real joint count, so a 3-joint grid is as
// compact as the fixed 3-joint one was (PathGrid stores its nodes here; the sensitivity pass its
// perturbed samples). The point count is padded to whole kernel batches, and the stride only
// grows: refilling the buffer for fewer points or another joint count does not allocate.
#include <vector>

#include "solvers/robot/fused_path_dynamics.hpp"

namespace robotour {

class PathTermsBuffer {
 public:
  enum Term : int { kQ, kDq, kDdq, kM, kC, kG, kTerms };

  // Room for `points` points of `dof` joints; the contents are unspecified until filled.
  void resize(int dof, int points);

  int dof() const { return dof_; }
  int points() const { return points_; }
  // points() rounded up to whole kernel batches: what evaluate() computes.
  int count() const { return count_; }
  // Distance between two joints' rows (and between joint j of two terms, times dof()).
  int stride() const { return stride_; }

  double* row(Term t, int joint) { return data_.data() + (static_cast<std::size_t>(t) * dof_ + joint) * stride_; }
  const double* row(Term t, int joint) const {
    return data_.data() + (static_cast<std::size_t>(t) * dof_ + joint) * stride_;
  }

  // m, c and g at every point from the q, q', q'' rows of points 0..points()−1; the padding
  // points repeat the last one (their results are never read).
  void evaluate(const FusedPathDynamics& kernel);

 private:
  std::vector<double> data_;
  int dof_ = 0, points_ = 0, count_ = 0, stride_ = 0;
};

}  // namespace robotour
