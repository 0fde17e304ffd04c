#include "solvers/robot/path_terms_buffer.hpp"

#include <algorithm>
#include <stdexcept>

namespace robotour {

void PathTermsBuffer::resize(int dof, int points) {
  if (dof < kMinDof || dof > kMaxDof || points < 1)
    throw std::invalid_argument("PathTermsBuffer: needs kMinDof..kMaxDof joints and at least one point");
  constexpr int kBatch = FusedPathDynamics::kBatch;
  dof_ = dof;
  points_ = points;
  count_ = (points + kBatch - 1) / kBatch * kBatch;
  stride_ = std::max(stride_, count_);
  const std::size_t size = static_cast<std::size_t>(kTerms) * dof_ * stride_;
  if (data_.size() < size) data_.resize(size);
}

void PathTermsBuffer::evaluate(const FusedPathDynamics& kernel) {
  PathSamplesSoa in;
  PathTermsSoa out;
  for (int j = 0; j < dof_; ++j) {
    for (Term t : {kQ, kDq, kDdq}) {
      double* r = row(t, j);
      std::fill(r + points_, r + count_, r[points_ - 1]);
    }
    in.q[j] = row(kQ, j);
    in.dq[j] = row(kDq, j);
    in.ddq[j] = row(kDdq, j);
    out.m[j] = row(kM, j);
    out.c[j] = row(kC, j);
    out.g[j] = row(kG, j);
  }
  kernel.evaluate(in, count_, out);
}

}  // namespace robotour
