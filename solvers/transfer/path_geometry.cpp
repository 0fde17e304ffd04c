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

PathGeometry::PathGeometry(const RobotModel& model, std::vector<PlaneObstacle> obstacles)
    : model_(model), obstacles_(std::move(obstacles)), certificate_(model_) {}

double PathGeometry::plane_value(const PlaneObstacle& o, const JointVec& q, double s) const {
  return o.normal.dot(tip_position(model_, q) - o.point) + 4.0 * o.clearance * s * (1.0 - s);
}

bool PathGeometry::touches(const PlaneObstacle& o, const JointVec& q) const {
  return std::abs(plane_value(o, q, 0.0)) <= kTolerance;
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
          std::snprintf(buf, sizeof buf, "%s puts the tool %.3g m beyond obstacle plane %zu", name, v, o + 1);
          *why = buf;
        }
      }
    }
  }
  return worst;
}

double PathGeometry::sampled_violation(const HermitePath& path, int intervals) const {
  JointVec lowest, highest;
  path.joint_range(lowest, highest);
  double worst = std::max((model_.lower - lowest).maxCoeff(), (highest - model_.upper).maxCoeff());
  for (const PlaneObstacle& o : obstacles_)
    for (int k = 0; k <= intervals; ++k) {
      const double s = static_cast<double>(k) / intervals;
      worst = std::max(worst, plane_value(o, path.position(s), s));
    }
  return worst;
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
    const PlaneCertificate::Maximum m =
        certificate_.maximum(model_, obstacles_[o], path, kTolerance, 1.0 / intervals);
    if (m.value <= worst) continue;
    worst = m.value;
    if (why && m.value > kTolerance) {
      std::snprintf(buf, sizeof buf, "tool crosses obstacle plane %zu by %.3g m at s = %.4f", o + 1, m.value, m.s);
      *why = buf;
    }
  }
  return worst;
}

}  // namespace robotour
