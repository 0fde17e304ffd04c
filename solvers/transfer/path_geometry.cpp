#include "solvers/transfer/path_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "solvers/robot/kinematics.hpp"

namespace robotour {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

PathGeometry::PathGeometry(const RobotModel& model, std::vector<PlaneObstacle> obstacles,
                           std::shared_ptr<const CollisionModel> collision)
    : model_(model),
      obstacles_(std::move(obstacles)),
      collision_model_(std::move(collision)),
      collision_(collision_model_ ? std::make_unique<ContinuousCheck>(*collision_model_) : nullptr) {
  point_models_.push_back(model_);
  for (const Vec3& g : model_.guarded_points) {
    RobotModel m = model_;
    m.tip = g;  // a guarded point is in the last joint's frame, as the tip
    m.guarded_points.clear();
    point_models_.push_back(std::move(m));
  }
  for (const RobotModel& m : point_models_) certificates_.emplace_back(m);
}

double PathGeometry::point_plane_value(const PlaneObstacle& o, const JointVec& q, double s, int point) const {
  RobotData data;
  forward_kinematics(model_, data, q);
  return point_plane_value(o, guarded_position(data, point), s);
}

JointVec PathGeometry::point_plane_gradient(const PlaneObstacle& o, const JointVec& q, int point) const {
  RobotData data;
  forward_kinematics(model_, data, q);
  Vec3 axes[kMaxDof];
  for (int i = 0; i < model_.dof(); ++i) axes[i] = data.world_rotation[i] * model_.joints[i].axis;
  return point_plane_gradient(o, guarded_position(data, point), data.world_origin.data(), axes);
}

double PathGeometry::point_plane_value(const PlaneObstacle& o, const Vec3& x, double s) const {
  return o.normal.dot(x - o.point) + 4.0 * o.clearance * s * (1.0 - s);
}

JointVec PathGeometry::point_plane_gradient(const PlaneObstacle& o, const Vec3& x, const Vec3* origins,
                                            const Vec3* axes) const {
  JointVec w(model_.dof());
  for (int i = 0; i < model_.dof(); ++i)  // column i of d x / d q: z_i × (x − o_i)
    w[i] = o.normal.dot(axes[i].cross(x - origins[i]));
  return w;
}

Vec3 PathGeometry::guarded_position(const RobotData& data, int point) const {
  if (point == 0) return data.tip;
  const int last = model_.dof() - 1;
  return data.world_origin[last] + data.world_rotation[last] * model_.guarded_points[point - 1];
}

double PathGeometry::plane_value(const PlaneObstacle& o, const JointVec& q, double s) const {
  if (guarded_count() == 1) return point_plane_value(o, q, s, 0);
  RobotData data;  // one forward kinematics for every guarded point
  double worst = o.normal.dot(forward_kinematics(model_, data, q) - o.point);
  const int last = model_.dof() - 1;
  for (const Vec3& g : model_.guarded_points)
    worst = std::max(worst, o.normal.dot(data.world_origin[last] + data.world_rotation[last] * g - o.point));
  return worst + 4.0 * o.clearance * s * (1.0 - s);
}

bool PathGeometry::touches(const PlaneObstacle& o, const JointVec& q, int point) const {
  return std::abs(point_plane_value(o, q, 0.0, point)) <= kTolerance;
}

double PathGeometry::endpoint_violation(const JointVec& qa, const JointVec& qb, std::string* why) const {
  double worst = -kInf;
  char buf[160];
  for (int e = 0; e < 2; ++e) {
    const JointVec& q = e == 0 ? qa : qb;
    const char* name = e == 0 ? "qa" : "qb";
    for (int j = 0; j < model_.dof(); ++j) {
      const double v = std::max(model_.lower[j] - q[j], q[j] - model_.upper[j]);
      if (v > worst) {
        worst = v;
        if (why && v > kTolerance) {
          std::snprintf(buf, sizeof buf, "%s is outside the position limits of joint %d", name, j + 1);
          *why = buf;
        }
      }
    }
    for (std::size_t o = 0; o < obstacles_.size(); ++o) {
      const double v = plane_value(obstacles_[o], q, 0.0);
      if (v > worst) {
        worst = v;
        if (why && v > kTolerance) {
          std::snprintf(buf, sizeof buf, "%s puts the %s %.3g m beyond obstacle plane %zu", name, what_is_guarded(), v, o + 1);
          *why = buf;
        }
      }
    }
    if (!collision_) continue;
    int pair = -1;
    const double v = -collision_->margin_at(q, &pair);
    if (v > worst) {
      worst = v;
      if (why && v > kTolerance) {
        const CollisionPair& p = collision_model_->pairs()[static_cast<std::size_t>(pair)];
        std::snprintf(buf, sizeof buf, "%s brings %s %.3g m closer than the %.3g m allowed", name,
                      collision_model_->describe(p).c_str(), v, p.required);
        *why = buf;
      }
    }
  }
  return worst;
}

double PathGeometry::stop_violation(const JointVec& q) const {
  double worst = std::max((model_.lower - q).maxCoeff(), (q - model_.upper).maxCoeff());
  // s = 1/2: where the plane clearance band 4c·s(1−s) is at its full width c.
  for (const PlaneObstacle& o : obstacles_) worst = std::max(worst, plane_value(o, q, 0.5));
  if (collision_) worst = std::max(worst, -collision_->margin_at(q, nullptr, -std::max(worst, kTolerance)));
  return worst;
}

double PathGeometry::collision_row(const JointVec& q, JointVec* gradient) const {
  CollisionData& data = collision_->data();
  data.set_configuration(q);
  JointVec margin_gradient;
  const double margin = data.approximate_margin(gradient ? &margin_gradient : nullptr);
  if (gradient) *gradient = -margin_gradient;
  if (!std::isfinite(margin)) return -1.0;  // nothing to keep apart
  return kCollisionRowMargin - margin;
}

JointVec PathGeometry::clearance_gradient(const JointVec& q) const {
  CollisionData& data = collision_->data();
  data.set_configuration(q);
  PairDistance d;
  const int closest = data.closest_pair(true, d);
  if (closest < 0) return JointVec::Zero(model_.dof());
  return data.distance_gradient(collision_model_->pairs()[static_cast<std::size_t>(closest)], d);
}

double PathGeometry::certified_violation(const HermitePath& path, int intervals, std::string* why) const {
  JointVec lowest, highest;
  path.joint_range(lowest, highest);
  double worst = -kInf;
  char buf[160];
  for (int j = 0; j < model_.dof(); ++j) {
    const double v = std::max(model_.lower[j] - lowest[j], highest[j] - model_.upper[j]);
    if (v > worst) {
      worst = v;
      if (why && v > kTolerance) {
        std::snprintf(buf, sizeof buf, "joint %d leaves its position limits by %.3g rad", j + 1, v);
        *why = buf;
      }
    }
  }
  for (std::size_t o = 0; o < obstacles_.size(); ++o) {
    // Each guarded point (0: the tip) has its own certificate, on the model with it as the tip.
    for (std::size_t p = 0; p < certificates_.size(); ++p) {
      const PlaneCertificate::Maximum m =
          certificates_[p].maximum(point_models_[p], obstacles_[o], path, kTolerance, 1.0 / intervals);
      if (m.value <= worst) continue;
      worst = m.value;
      if (why && m.value > kTolerance) {
        std::snprintf(buf, sizeof buf, "%s crosses obstacle plane %zu by %.3g m at s = %.4f", what_is_guarded(), o + 1,
                      m.value, m.s);
        *why = buf;
      }
    }
  }
  if (collision_ && worst <= kTolerance) {  // a path already rejected needs no collision check
    const ClearanceCheck c = collision_->check(path);
    if (!c.clear) {
      // Not certified: within kMinimumGap of the clearance counts as a violation of that size.
      worst = std::max(ContinuousCheck::kMinimumGap - c.margin, 2.0 * kTolerance);
      if (why) {
        const CollisionPair& p = collision_model_->pairs()[static_cast<std::size_t>(c.pair)];
        std::snprintf(buf, sizeof buf, "%s come within %.3g m of each other at s = %.4f (%.3g m required)",
                      collision_model_->describe(p).c_str(), c.margin + p.required, c.s, p.required);
        *why = buf;
      }
    }
  }
  return worst;
}

}  // namespace robotour
