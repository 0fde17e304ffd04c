#include "solvers/robot/pose_ik.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "solvers/robot/kinematics.hpp"

namespace robotour {

namespace {
constexpr double kPi = std::numbers::pi;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

constexpr double kPoseTol = 1e-12;       // converged: |tip error| (m) and |rotation error| (rad) combined
constexpr double kSameRoot = 1e-6;       // rad: roots converge to ~1e-12, distinct ones are far apart
constexpr double kAxisTol = 1e-9;        // m / rad: how exactly the wrist axes must meet to be spherical
constexpr double kRotationTol = 1e-9;    // |RᵀR − I| a target rotation may have
constexpr double kSingularWrist = 1e-12;  // below this the wrist's first and last axes count as aligned
// Levenberg–Marquardt: the damping's start, floor and give-up values, and the longest step (rad)
// the linearisation is trusted for.
constexpr double kLambdaStart = 1e-2, kLambdaMin = 1e-12, kLambdaMax = 1e3, kMaxStep = 0.5;
constexpr int kMaxIterations = 200;
constexpr int kPolishIterations = 20;    // closed-form roots only need rounding removed
constexpr double kClosedFormTol = 1e-10;  // a polished closed-form root is kept when this close
// Multi-start: starts from a fixed low-discrepancy sequence over the joint torus; stop after
// kMinStarts once kStallFactor times as many starts as were needed for the last new root found
// nothing new (the hardest basins of tests/unit/test_pose_ik.cpp's arms are found well within that),
// and never run more than kMaxStarts.
constexpr int kMinStarts = 64, kStallFactor = 4, kMaxStarts = 1024;

double deg(double rad) { return rad * 180.0 / kPi; }

void require_pose_arm(const RobotModel& model) {
  if (model.dof() < kPoseDof)
    throw ModelError("robot '" + model.name + "' has " + std::to_string(model.dof()) +
                     " joints: pose inverse kinematics (tip position and flange rotation) needs 6 or 7 joints");
}

void require_rotation(const PoseTarget& target) {
  const Mat3& r = target.flange_rotation;
  if (!r.allFinite() || !target.tip.allFinite() ||
      (r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff() > kRotationTol || r.determinant() < 0.0)
    throw std::invalid_argument("pose IK target: flange_rotation is not a rotation matrix or the tip is not finite");
}

// (tip error; world rotation vector taking the current flange rotation to the target's).
Vec6 pose_residual(const RobotModel& model, RobotData& data, const JointVec& q, const PoseTarget& target) {
  forward_kinematics(model, data, q);
  const Eigen::AngleAxisd turn(target.flange_rotation * flange_rotation(model, data).transpose());
  Vec6 e;
  e << target.tip - data.tip, turn.angle() * turn.axis();
  return e;
}

// Damped least squares (Levenberg–Marquardt) on the 6-D pose residual from q; returns the final
// residual norm (q is then the best configuration reached, unwrapped).
double descend(const RobotModel& model, const PoseTarget& target, JointVec& q, int max_iterations) {
  RobotData data;
  Vec6 e = pose_residual(model, data, q, target);
  double err = e.norm();
  double lambda = kLambdaStart;
  for (int it = 0; it < max_iterations && err > kPoseTol && lambda < kLambdaMax; ++it) {
    const PoseJacobian jac = pose_jacobian(model, data, q);
    const Mat6 normal = jac * jac.transpose() + lambda * lambda * Mat6::Identity();
    JointVec step = jac.transpose() * normal.ldlt().solve(e);
    if (!step.allFinite()) {
      lambda *= 10.0;
      continue;
    }
    if (step.norm() > kMaxStep) step *= kMaxStep / step.norm();
    const JointVec trial = q + step;
    const Vec6 trial_e = pose_residual(model, data, trial, target);
    if (trial_e.norm() < err) {
      q = trial;
      e = trial_e;
      err = e.norm();
      lambda = std::max(lambda * 0.1, kLambdaMin);
    } else {
      lambda *= 10.0;
    }
  }
  return err;
}

// The multi-start's starts: Roberts' additive recurrence, deterministic and evenly spread over the
// torus [−π, π)^n. Its ratio is the generalised golden ratio of dimension n, the root of
// x^(n+1) = x + 1 (found by fixed-point iteration).
struct StartSequence {
  explicit StartSequence(int n) : n(n) {
    for (int it = 0; it < 50; ++it) ratio = std::pow(1.0 + ratio, 1.0 / (n + 1));
  }
  JointVec operator()(int k) const {
    JointVec q(n);
    double alpha = 1.0;
    for (int i = 0; i < n; ++i) {
      alpha /= ratio;
      const double x = 0.5 + alpha * k;
      q[i] = -kPi + 2.0 * kPi * (x - std::floor(x));
    }
    return q;
  }
  int n;
  double ratio = 2.0;
};

// Every root of a 6-joint chain the multi-start finds, wrapped to [−π, π], limits ignored, sorted
// lexicographically.
std::vector<JointVec> numerical_roots(const RobotModel& model, const PoseTarget& target) {
  std::vector<JointVec> roots;
  const StartSequence start(model.dof());
  int last_new = -1;
  for (int k = 0; k < kMaxStarts; ++k) {
    if (k >= kMinStarts && k >= kStallFactor * (last_new + 1)) break;
    JointVec q = start(k);
    if (descend(model, target, q, kMaxIterations) > kPoseTol) continue;
    for (int i = 0; i < q.size(); ++i) q[i] = wrap_angle(q[i]);
    if (std::none_of(roots.begin(), roots.end(), [&](const JointVec& r) { return same_configuration(r, q, kSameRoot); })) {
      roots.push_back(q);
      last_new = k;
    }
  }
  std::sort(roots.begin(), roots.end(), [](const JointVec& x, const JointVec& y) {
    return std::lexicographical_compare(x.data(), x.data() + x.size(), y.data(), y.data() + y.size());
  });
  return roots;
}

// A 7-joint chain with joint kHeldJoint fixed at `value`: its fixed rotation and origin fold into
// the next joint's. Only kinematics (and the limits of the remaining joints) are kept.
RobotModel without_held_joint(const RobotModel& model, double value) {
  RobotModel reduced = RobotModel::with_dof(model.dof() - 1);
  reduced.name = model.name;
  reduced.tip = model.tip;
  for (int i = 0, r = 0; i < model.dof(); ++i) {
    if (i == kHeldJoint) continue;
    reduced.joints[r] = model.joints[i];
    reduced.lower[r] = model.lower[i];
    reduced.upper[r] = model.upper[i];
    ++r;
  }
  const JointModel& held = model.joints[kHeldJoint];
  JointModel& next = reduced.joints[kHeldJoint];
  const Mat3 turned = held.rotation * axis_rotation<double>(held.axis, value);
  next.origin = held.origin + turned * next.origin;
  next.rotation = turned * next.rotation;
  return reduced;
}

JointVec with_held_value(const JointVec& q, double value) {
  JointVec full(q.size() + 1);
  for (int i = 0, r = 0; i < full.size(); ++i) full[i] = i == kHeldJoint ? value : q[r++];
  return full;
}

// The spherical wrist of a 6-joint chain: the 3-joint arm that places the wrist centre (the
// chain's first three joints, limits removed, its tip the wrist centre in joint 3's frame) and
// the wrist centre in the flange frame.
struct SphericalWrist {
  RobotModel arm;
  Vec3 centre_in_flange;
};

std::optional<SphericalWrist> spherical_wrist(const RobotModel& model) {
  if (model.dof() != kPoseDof) return std::nullopt;
  RobotData d;
  forward_kinematics(model, d, JointVec::Zero(kPoseDof));
  Vec3 axis[3], point[3];
  for (int k = 0; k < 3; ++k) {
    axis[k] = d.world_rotation[3 + k] * model.joints[3 + k].axis;
    point[k] = d.world_origin[3 + k];
  }
  if (axis[0].cross(axis[1]).norm() < kAxisTol || axis[1].cross(axis[2]).norm() < kAxisTol) return std::nullopt;
  // The point closest to the three axis lines (least squares), then whether it lies on each.
  Mat3 normal = Mat3::Zero();
  Vec3 rhs = Vec3::Zero();
  for (int k = 0; k < 3; ++k) {
    const Mat3 across = Mat3::Identity() - axis[k] * axis[k].transpose();
    normal += across;
    rhs += across * point[k];
  }
  const Vec3 centre = normal.ldlt().solve(rhs);
  for (int k = 0; k < 3; ++k)
    if ((centre - point[k]).cross(axis[k]).norm() > kAxisTol) return std::nullopt;
  SphericalWrist w{RobotModel(), d.world_rotation[5].transpose() * (centre - d.world_origin[5])};
  w.arm.name = model.name + " (wrist-centre arm)";
  for (int i = 0; i < 3; ++i) w.arm.joints[i] = model.joints[i];
  w.arm.tip = d.world_rotation[2].transpose() * (centre - d.world_origin[2]);
  return w;
}

// The angle turning `from` into `to` about the unit axis (both projected onto the plane normal to
// it); nullopt when either projection vanishes (the angle is then free).
std::optional<double> turn_about(const Vec3& axis, const Vec3& from, const Vec3& to) {
  const Vec3 a = from - axis.dot(from) * axis, b = to - axis.dot(to) * axis;
  if (a.norm() < kSingularWrist || b.norm() < kSingularWrist) return std::nullopt;
  return std::atan2(axis.dot(a.cross(b)), a.dot(b));
}

// The wrist angles (q4, q5, q6) with Rot(a4, q4) M5 Rot(a5, q5) M6 Rot(a6, q6) = wrist (the
// flange rotation relative to the frame joint 4 turns), noflip first; empty when the wrist cannot
// reach that rotation (only possible for a non-orthogonal wrist).
std::vector<Vec3> wrist_solutions(const RobotModel& model, const Mat3& wrist) {
  const JointModel &j4 = model.joints[3], &j5 = model.joints[4], &j6 = model.joints[5];
  // Rot(a4, q4) M5 Rot(a5, q5) M6 Rot(a6, q6) = Rot(a4, q4) Rot(b5, q5) Rot(b6, q6) M5 M6.
  const Mat3 fixed = j5.rotation * j6.rotation;
  const Vec3 a4 = j4.axis, b5 = j5.rotation * j5.axis, b6 = fixed * j6.axis;
  const Mat3 w = wrist * fixed.transpose();
  // Paden–Kahan subproblem 2: c = Rot(b5, q5) b6 with Rot(a4, q4) c = v = w b6, so a4·c = a4·v and
  // b5·c = b5·b6; c = α a4 + β b5 + γ (a4 × b5).
  const Vec3 v = w * b6;
  const double k = a4.dot(b5), s = a4.dot(v), t = b5.dot(b6);
  const double det = 1.0 - k * k;
  const double alpha = (s - k * t) / det, beta = (t - k * s) / det;
  const Vec3 n = a4.cross(b5);
  // γ²|n|² = 1 − |α a4 + β b5|² = (1 − s² − k² − t² + 2kst) / (1 − k²), with 1 − s² taken as
  // |a4 × v|²: exact near the singularity (v ≈ ±a4), where 1 − s² would cancel to rounding and
  // cost q4 and q5 half their digits.
  const double gamma2 = (a4.cross(v).squaredNorm() - k * k - t * t + 2.0 * k * s * t) / (det * n.squaredNorm());
  if (gamma2 < -kAxisTol) return {};
  const double gamma = std::sqrt(std::max(0.0, gamma2));
  std::vector<Vec3> out;
  for (const double sign : {1.0, -1.0}) {
    const Vec3 c = alpha * a4 + beta * b5 + sign * gamma * n;
    const double q5 = turn_about(b5, b6, c).value_or(0.0);
    const double q4 = turn_about(a4, c, v).value_or(0.0);  // the wrist singularity: q4 = 0 (documented)
    // Rot(b6, q6) = (Rot(a4, q4) Rot(b5, q5))ᵀ w: q6 from any vector normal to b6.
    const Mat3 rest = (axis_rotation<double>(a4, q4) * axis_rotation<double>(b5, q5)).transpose() * w;
    const Vec3 probe = b6.unitOrthogonal();
    out.emplace_back(wrap_angle(q4), wrap_angle(q5), wrap_angle(turn_about(b6, probe, rest * probe).value_or(0.0)));
  }
  if (out[1].y() > out[0].y()) std::swap(out[0], out[1]);  // noflip: the larger q5
  return out;
}

// Every closed-form configuration, named, before the joint-limit filter (empty `reason` set when
// there is none).
std::vector<IkSolution> closed_form_candidates(const RobotModel& model, const SphericalWrist& w,
                                               const PoseTarget& target, std::string* reason) {
  const Vec3 centre = target.tip - target.flange_rotation * (model.tip - w.centre_in_flange);
  const std::vector<IkSolution> arms = solve_ik(w.arm, centre);
  std::vector<IkSolution> out;
  if (arms.empty()) {
    if (reason) {
      char buf[120];
      std::snprintf(buf, sizeof buf, "wrist centre (%.4g, %.4g, %.4g) m: ", centre.x(), centre.y(), centre.z());
      *reason = buf + ik_failure_reason(w.arm, centre);
    }
    return out;
  }
  RobotData d;
  for (const IkSolution& arm : arms) {
    JointVec q = JointVec::Zero(kPoseDof);
    q.head<3>() = arm.q;
    forward_kinematics(model, d, q);
    const Mat3 before_wrist = d.world_rotation[2] * model.joints[3].rotation;
    const std::vector<Vec3> wrists = wrist_solutions(model, before_wrist.transpose() * target.flange_rotation);
    for (std::size_t k = 0; k < wrists.size(); ++k) {
      q.tail<3>() = wrists[k];
      JointVec polished = q;
      // Polishing removes the rounding near singularities, where LM may also stall short of
      // kPoseTol: a root within kClosedFormTol is kept.
      if (descend(model, target, polished, kPolishIterations) <= kClosedFormTol) {
        for (int i = 0; i < polished.size(); ++i) polished[i] = wrap_angle(polished[i]);
        out.push_back({arm.branch + (k == 0 ? "_noflip" : "_flip"), polished});
      }
    }
  }
  if (out.empty() && reason) *reason = "the flange rotation is outside the reach of the wrist";
  return out;
}

// Fits every candidate into the joint limits (dropping those that do not fit) and drops repeats,
// keeping the first.
std::vector<IkSolution> within_limits(const RobotModel& model, std::vector<IkSolution> candidates) {
  std::vector<IkSolution> out;
  for (IkSolution& s : candidates) {
    if (fit_to_limits(model, s.q) >= 0) continue;
    if (std::any_of(out.begin(), out.end(), [&](const IkSolution& o) { return same_configuration(o.q, s.q, kSameRoot); }))
      continue;
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<IkSolution> numerical_candidates(const RobotModel& model, const PoseTarget& target) {
  std::vector<IkSolution> out;
  for (JointVec& q : numerical_roots(model, target)) out.push_back({"", q});
  return out;
}

std::vector<IkSolution> named_numerical(const RobotModel& model, std::vector<IkSolution> candidates) {
  std::vector<IkSolution> out = within_limits(model, std::move(candidates));
  std::sort(out.begin(), out.end(), [](const IkSolution& x, const IkSolution& y) {
    return std::lexicographical_compare(x.q.data(), x.q.data() + x.q.size(), y.q.data(), y.q.data() + y.q.size());
  });
  for (std::size_t k = 0; k < out.size(); ++k) out[k].branch = "ik" + std::to_string(k);
  return out;
}

// The solver for a 6-joint chain: candidates before the limit filter, whether they are in their
// final order (closed form) or still to be sorted and named (numerical), and why there are none.
struct Candidates {
  std::vector<IkSolution> list;
  bool closed_form = false;
  std::string reason;
};
Candidates candidates_of(const RobotModel& model6, const PoseTarget& target, bool numerical_only) {
  Candidates c;
  if (!numerical_only)
    if (const auto w = spherical_wrist(model6)) {
      c.closed_form = true;
      c.list = closed_form_candidates(model6, *w, target, &c.reason);
      return c;
    }
  c.list = numerical_candidates(model6, target);
  if (c.list.empty())
    c.reason = "out of reach: numerical IK found no configuration with this tip position and flange rotation";
  return c;
}

std::vector<IkSolution> solve(const RobotModel& model, const PoseTarget& target, bool numerical_only,
                              std::optional<double> held_value = std::nullopt) {
  require_pose_arm(model);
  require_rotation(target);
  if (model.dof() > kPoseDof) {
    const double held = held_value.value_or(held_joint_value(model));
    std::vector<IkSolution> out = solve(without_held_joint(model, held), target, numerical_only);
    for (IkSolution& s : out) s.q = with_held_value(s.q, held);
    return out;
  }
  Candidates c = candidates_of(model, target, numerical_only);
  return c.closed_form ? within_limits(model, std::move(c.list)) : named_numerical(model, std::move(c.list));
}
}  // namespace

const std::vector<std::string>& pose_branch_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const std::string& arm : elbow_branch_names())
      for (const char* wrist : {"_noflip", "_flip"}) out.push_back(arm + wrist);
    return out;
  }();
  return names;
}

PoseTarget tool_pose(const RobotModel& model, const JointVec& q) {
  RobotData d;
  forward_kinematics(model, d, q);
  return {d.tip, flange_rotation(model, d)};
}

double held_joint_value(const RobotModel& model) {
  const double lo = model.lower[kHeldJoint], hi = model.upper[kHeldJoint];
  return lo <= 0.0 && 0.0 <= hi ? 0.0 : 0.5 * (lo + hi);
}

bool has_closed_form_pose_ik(const RobotModel& model) {
  if (model.dof() == kPoseDof + 1)
    return spherical_wrist(without_held_joint(model, held_joint_value(model))).has_value();
  return spherical_wrist(model).has_value();
}

std::vector<IkSolution> solve_pose_ik(const RobotModel& model, const PoseTarget& target) {
  return solve(model, target, false);
}

std::vector<IkSolution> solve_pose_ik_holding(const RobotModel& model, const PoseTarget& target, double held) {
  if (model.dof() != kPoseDof + 1)
    throw ModelError("robot '" + model.name + "' has " + std::to_string(model.dof()) +
                     " joints: only a 7-joint chain has a joint to hold during pose IK");
  const double lo = model.lower[kHeldJoint], hi = model.upper[kHeldJoint];
  if (!(held >= lo && held <= hi))
    throw ModelError("pose IK: the held joint '" + model.joints[kHeldJoint].name + "' value is outside its limits");
  return solve(model, target, false, held);
}

std::vector<IkSolution> solve_pose_ik_numerical(const RobotModel& model, const PoseTarget& target) {
  return solve(model, target, true);
}

std::string pose_ik_failure_reason(const RobotModel& model, const PoseTarget& target) {
  require_pose_arm(model);
  require_rotation(target);
  if (!solve_pose_ik(model, target).empty()) return "";
  const bool redundant = model.dof() > kPoseDof;
  const double held = redundant ? held_joint_value(model) : 0.0;
  const RobotModel model6 = redundant ? without_held_joint(model, held) : model;
  std::string prefix;
  if (redundant) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "with joint '%s' held at %.1f deg: ", model.joints[kHeldJoint].name.c_str(), deg(held));
    prefix = buf;
  }
  const Candidates c = candidates_of(model6, target, false);
  if (c.list.empty()) return prefix + c.reason;
  std::string why = prefix + "outside the joint limits:";
  for (std::size_t k = 0; k < c.list.size(); ++k) {
    JointVec q = c.list[k].q;
    const int j = fit_to_limits(model6, q);
    if (j < 0) continue;
    const std::string name = c.list[k].branch.empty() ? "a solution" : c.list[k].branch;
    char buf[240];
    std::snprintf(buf, sizeof buf, "%s %s needs %s = %.1f deg (limits %.1f..%.1f deg)", k ? ";" : "", name.c_str(),
                  model6.joints[j].name.c_str(), deg(wrap_angle(c.list[k].q[j])), deg(model6.lower[j]),
                  deg(model6.upper[j]));
    why += buf;
  }
  return why;
}

}  // namespace robotour
