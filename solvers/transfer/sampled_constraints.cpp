#include "solvers/transfer/sampled_constraints.hpp"

#include <algorithm>
#include <cmath>

namespace robotour {

SampledConstraints::SampledConstraints(const RobotModel& model, const PathGeometry& geometry, int samples,
                                       bool collision_rows, int interior_knots)
    : model_(model),
      geometry_(geometry),
      samples_(std::max(1, samples)),
      collision_rows_(collision_rows && geometry.has_collision()),
      inputs_(2 + interior_knots),
      batched_(model) {
  // The weights of the parameters at every sample; the cubic's from the Hermite basis itself.
  auto weights_at = [interior_knots](double s) {
    if (interior_knots != 0) return path_weights(interior_knots, s);
    const HermiteBasis b = hermite_basis(s);
    return PathWeights{b.h00, b.h01, {b.h10, b.h11}};
  };
  weights_.resize(static_cast<std::size_t>(samples_));
  for (int i = 0; i < samples_; ++i) weights_[static_cast<std::size_t>(i)] = weights_at(sample(i));
  const int collision_samples = collision_rows_ ? kCollisionRowSamples : 0;
  for (int i = 0; i < collision_samples; ++i) {
    collision_s_.push_back(static_cast<double>(i + 1) / (collision_samples + 1));
    collision_weights_.push_back(weights_at(collision_s_.back()));
  }
  batched_.resize(kinematics_, samples_);
  sample_q_.assign(model_.dof(), std::vector<double>(kinematics_.padded, 0.0));
  // One block of plane rows per obstacle and guarded point (the tip, then e.g. the flange).
  const int n_obs = static_cast<int>(geometry_.obstacles().size()) * geometry_.guarded_count();
  const int dof = model_.dof();
  const int collision_row_count = static_cast<int>(collision_s_.size());
  const int rows = samples_ * dof + n_obs * (samples_ + 2) + collision_row_count;
  lower_.assign(rows, -kNoBound);
  upper_.assign(rows, kNoBound);
  int row = 0;
  for (int i = 0; i < samples_; ++i)
    for (int j = 0; j < dof; ++j, ++row) {
      lower_[row] = model_.lower[j];
      upper_[row] = model_.upper[j];
      for (int input = 0; input < inputs_; ++input) {
        jac_row_.push_back(row);
        jac_col_.push_back(input * dof + j);
      }
    }
  for (int o = 0; o < n_obs; ++o) {
    for (int i = 0; i < samples_; ++i, ++row) {
      upper_[row] = 0.0;
      for (int c = 0; c < inputs_ * dof; ++c) {
        jac_row_.push_back(row);
        jac_col_.push_back(c);
      }
    }
    for (int end = 0; end < 2; ++end, ++row)  // bounds set per pair in set_endpoints
      for (int j = 0; j < dof; ++j) {
        jac_row_.push_back(row);
        jac_col_.push_back(end * dof + j);
      }
  }
  for (int i = 0; i < collision_row_count; ++i, ++row) {  // the closest pair at each sample, after the planes
    upper_[row] = 0.0;
    for (int c = 0; c < inputs_ * dof; ++c) {
      jac_row_.push_back(row);
      jac_col_.push_back(c);
    }
  }
}

void SampledConstraints::set_endpoints(const JointVec& qa, const JointVec& qb) {
  qa_ = qa;
  qb_ = qb;
  kinematics_valid_ = false;
  end_gradient_a_.clear();
  end_gradient_b_.clear();
  int row = samples_ * model_.dof();
  for (const PlaneObstacle& o : geometry_.obstacles())
    for (int p = 0; p < geometry_.guarded_count(); ++p) {
      row += samples_;
      // An end point strictly inside the free side needs no slope condition.
      upper_[row] = geometry_.touches(o, qa, p) ? 0.0 : kNoBound;
      upper_[row + 1] = geometry_.touches(o, qb, p) ? 0.0 : kNoBound;
      row += 2;
      end_gradient_a_.push_back(geometry_.point_plane_gradient(o, qa, p));
      end_gradient_b_.push_back(geometry_.point_plane_gradient(o, qb, p));
    }
}

void SampledConstraints::drop_unreachable_limits(const Slopes& half_width) {
  const int dof = model_.dof();
  int row = 0;
  for (int i = 0; i < samples_; ++i) {
    const PathWeights& b = weights_[static_cast<std::size_t>(i)];
    for (int j = 0; j < dof; ++j, ++row) {
      const double centre = b.a * qa_[j] + b.b * qb_[j];
      double reach = 0.0;
      for (int input = 0; input < inputs_; ++input)
        reach += std::abs(b.w[static_cast<std::size_t>(input)]) * half_width[input * dof + j];
      const bool reachable = !(centre - reach > model_.lower[j] && centre + reach < model_.upper[j]);
      lower_[row] = reachable ? model_.lower[j] : -kNoBound;
      upper_[row] = reachable ? model_.upper[j] : kNoBound;
    }
  }
}

void SampledConstraints::evaluate(const Slopes& u, double* g, double* values) const {
  const HermitePath path(qa_, qb_, u);
  const int dof = model_.dof();
  int row = 0, v = 0;
  for (int i = 0; i < samples_; ++i) {
    const JointVec q = path.position(sample(i));
    const PathWeights& b = weights_[static_cast<std::size_t>(i)];
    for (int j = 0; j < dof; ++j) {
      sample_q_[j][i] = q[j];  // the kinematics' input below
      if (g) g[row++] = q[j];
      if (values)
        for (const double w : b.w) values[v++] = w;
    }
  }
  if (!geometry_.has_obstacles()) return;
  if (!geometry_.obstacles().empty()) evaluate_planes(u, g, values, row, v);
  if (!collision_rows_) return;
  JointVec w;
  for (std::size_t i = 0; i < collision_s_.size(); ++i) {
    const double value = geometry_.collision_row(path.position(collision_s_[i]), values ? &w : nullptr);
    if (g) g[row++] = value;
    if (!values) continue;
    for (const double weight : collision_weights_[i].w)
      for (int j = 0; j < dof; ++j) values[v++] = w[j] * weight;
  }
}

void SampledConstraints::evaluate_planes(const Slopes& u, double* g, double* values, int& row, int& v) const {
  const int dof = model_.dof();
  // One batched forward kinematics of all samples for all planes and guarded points.
  const BatchedFrames& at = kinematics_;
  if (!(kinematics_valid_ && same_bits(kinematics_u_, u))) {
    batched_.evaluate(sample_q_, kinematics_);
    kinematics_u_ = u;
    kinematics_valid_ = true;
  }
  Vec3 origins[kMaxDof], axes[kMaxDof];
  int block = 0;
  for (const PlaneObstacle& o : geometry_.obstacles())
    for (int p = 0; p < geometry_.guarded_count(); ++p, ++block) {
      for (int i = 0; i < samples_; ++i) {
        const Vec3 x = at.point_at(p, i);
        if (g) g[row++] = geometry_.point_plane_value(o, x, sample(i));
        if (!values) continue;
        for (int j = 0; j < dof; ++j) {
          origins[j] = at.origin_at(j, i);
          axes[j] = at.axis_at(j, i);
        }
        const JointVec w = geometry_.point_plane_gradient(o, x, origins, axes);
        for (const double weight : weights_[static_cast<std::size_t>(i)].w)
          for (int j = 0; j < dof; ++j) values[v++] = w[j] * weight;
      }
      const JointVec& wa = end_gradient_a_[block];
      const JointVec& wb = end_gradient_b_[block];
      if (g) {
        g[row++] = wa.dot(u.head(dof)) + 4.0 * o.clearance;
        g[row++] = -wb.dot(u.segment(dof, dof)) + 4.0 * o.clearance;
      }
      if (values) {
        for (int j = 0; j < dof; ++j) values[v++] = wa[j];
        for (int j = 0; j < dof; ++j) values[v++] = -wb[j];
      }
    }
}

}  // namespace robotour
