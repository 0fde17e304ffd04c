#include "solvers/robot/ik.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "solvers/robot/kinematics.hpp"

namespace robotour {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kAxisTol = 1e-9;       // how exactly axes must line up to count as the elbow family
constexpr double kSameConfig = 1e-9;    // rad: closed-form solutions closer than this are one
constexpr double kSameRoot = 1e-6;      // rad: numerical roots converge to ~1e-12, distinct ones are far apart
constexpr double kTipTol = 1e-12;       // m: numerical IK convergence on the tip position
using Vec2 = Eigen::Vector2d;

double wrap(double a) { return wrap_angle(a); }
double angle_of(const Vec2& v) { return std::atan2(v.y(), v.x()); }
double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
Vec2 rotate(const Vec2& v, double t) {
  const double c = std::cos(t), s = std::sin(t);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}
double deg(double rad) { return rad * 180.0 / kPi; }

int branch_rank(const std::string& name) {
  const auto& names = elbow_branch_names();
  return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}
std::string branch_name(bool front, bool up) {
  return std::string(front ? "front" : "back") + (up ? "_up" : "_down");
}

// Waist = world z axis through the origin. Returns the sign of the waist axis along +z, or 0.
double vertical_waist_sign(const RobotModel& model) {
  const JointModel& waist = model.joints[0];
  const Vec3 a0 = waist.rotation * waist.axis;
  if (a0.cross(Vec3::UnitZ()).norm() > kAxisTol || waist.origin.head<2>().norm() > kAxisTol) return 0.0;
  return a0.z() > 0.0 ? 1.0 : -1.0;
}

// The elbow-family arm reduced to a planar two-link arm. At q1 = 0 the shoulder axis u is
// horizontal, w = z × u completes a right-handed (w, z, u) frame, and every point of the arm has
// a constant u-component (both other axes are parallel to u). Points in the arm's plane are given
// as (w, z) coordinates, in which a rotation by q about u is the ordinary 2-D rotation.
struct ElbowGeometry {
  double waist_sign = 1.0;  // the waist turns about waist_sign · z
  double elbow_sign = 1.0;  // the elbow axis is elbow_sign · u
  Vec3 u, w;
  double lateral = 0.0;     // the tip's u-component: its distance from the plane through the waist axis
  Vec2 shoulder, upper, fore;  // shoulder point; shoulder → elbow and elbow → tip at q = 0
};

std::optional<ElbowGeometry> elbow_geometry(const RobotModel& model) {
  ElbowGeometry g;
  g.waist_sign = vertical_waist_sign(model);
  if (g.waist_sign == 0.0) return std::nullopt;
  RobotData d;
  forward_kinematics(model, d, Vec3::Zero());
  const Vec3 a1 = d.world_rotation[1] * model.joints[1].axis;
  const Vec3 a2 = d.world_rotation[2] * model.joints[2].axis;
  if (std::abs(a1.z()) > kAxisTol || a2.cross(a1).norm() > kAxisTol) return std::nullopt;
  g.u = Vec3(a1.x(), a1.y(), 0.0).normalized();
  g.w = Vec3::UnitZ().cross(g.u);
  g.elbow_sign = a2.dot(g.u) > 0.0 ? 1.0 : -1.0;
  auto planar = [&g](const Vec3& p) { return Vec2(g.w.dot(p), p.z()); };
  g.shoulder = planar(d.world_origin[1]);
  g.upper = planar(d.world_origin[2]) - g.shoulder;
  g.fore = planar(d.tip) - planar(d.world_origin[2]);
  if (g.upper.norm() < kAxisTol || g.fore.norm() < kAxisTol) return std::nullopt;
  g.lateral = g.u.dot(d.tip);
  return g;
}

// Both waist solutions σ = ±1 put the arm's plane through the target; the tip then sits at
// horizontal coordinate σ·h in that plane. This returns, per σ, the waist angle and the planar
// target relative to the shoulder. Empty when the target is inside the lateral-offset cylinder.
struct WaistSolution {
  double q1;
  Vec2 target;     // relative to the shoulder, (w, z) coordinates
  double facing;   // |waist angle − target azimuth|, wrapped: the smaller one is "front"
};
std::vector<WaistSolution> waist_solutions(const ElbowGeometry& g, const Vec3& target) {
  const double rho2 = target.x() * target.x() + target.y() * target.y();
  const double lat2 = g.lateral * g.lateral;
  if (rho2 < lat2 * (1.0 - 1e-15)) return {};
  const double h = std::sqrt(std::max(0.0, rho2 - lat2));
  const double azimuth = std::atan2(target.y(), target.x());
  std::vector<WaistSolution> out;
  for (const double sigma : {1.0, -1.0}) {
    const Vec3 v0 = sigma * h * g.w + g.lateral * g.u;  // horizontal reach at q1 = 0
    const double turn = wrap(azimuth - std::atan2(v0.y(), v0.x()));
    out.push_back({wrap(g.waist_sign * turn), Vec2(sigma * h, target.z()) - g.shoulder, std::abs(wrap(turn - azimuth))});
  }
  return out;
}

// Every closed-form solution, unfiltered by limits, named.
std::vector<IkSolution> elbow_solutions(const ElbowGeometry& g, const Vec3& target) {
  std::vector<IkSolution> out;
  const std::vector<WaistSolution> waists = waist_solutions(g, target);
  if (waists.empty()) return out;
  const double l2 = g.upper.norm(), l3 = g.fore.norm();
  const double gamma = angle_of(g.fore) - angle_of(g.upper);
  for (std::size_t k = 0; k < waists.size(); ++k) {
    const WaistSolution& ws = waists[k];
    const bool front = k == 0 ? waists[0].facing <= waists[1].facing : waists[1].facing < waists[0].facing;
    const Vec2& d = ws.target;
    double c = (d.squaredNorm() - l2 * l2 - l3 * l3) / (2.0 * l2 * l3);
    if (std::abs(c) > 1.0 + 1e-12) continue;
    c = std::clamp(c, -1.0, 1.0);
    for (const double tau : {1.0, -1.0}) {
      const double phi3 = -gamma + tau * std::acos(c);
      const double theta2 = angle_of(d) - angle_of(g.upper + rotate(g.fore, phi3));
      const double side = cross2(d, rotate(g.upper, theta2));  // > 0: elbow counter-clockwise of the line
      const bool up = d.x() >= 0.0 ? side > 0.0 : side < 0.0;
      out.push_back({branch_name(front, up), Vec3(ws.q1, wrap(theta2), wrap(g.elbow_sign * phi3))});
    }
  }
  return out;
}

// Damped least squares (Levenberg–Marquardt on the tip error) from a grid of starts over the
// joint torus; returns the distinct converged roots, ignoring joint limits.
std::vector<Vec3> numerical_roots(const RobotModel& model, const Vec3& target) {
  std::vector<Vec3> roots;
  RobotData data;
  const double grid[4] = {-0.75 * kPi, -0.25 * kPi, 0.25 * kPi, 0.75 * kPi};
  for (const double a : grid)
    for (const double b : grid)
      for (const double c : grid) {
        Vec3 q(a, b, c);
        double err = (target - tip_position(model, q)).norm();
        double lambda = 1e-2;
        for (int it = 0; it < 200 && err > kTipTol && lambda < 1e3; ++it) {
          const Mat3 jac = tip_jacobian(model, data, q);
          const Vec3 e = target - data.tip;
          Vec3 step = jac.transpose() * (jac * jac.transpose() + lambda * lambda * Mat3::Identity()).ldlt().solve(e);
          if (step.norm() > 0.5) step *= 0.5 / step.norm();  // stay in the region the linearisation describes
          const Vec3 trial = q + step;
          const double trial_err = (target - tip_position(model, trial)).norm();
          if (trial_err < err) {
            q = trial;
            err = trial_err;
            lambda = std::max(lambda * 0.1, 1e-12);
          } else {
            lambda *= 10.0;
          }
        }
        if (err > kTipTol) continue;
        for (int i = 0; i < 3; ++i) q[i] = wrap(q[i]);
        if (std::none_of(roots.begin(), roots.end(), [&](const Vec3& r) { return same_configuration(r, q, kSameRoot); }))
          roots.push_back(q);
      }
  std::sort(roots.begin(), roots.end(), [](const Vec3& x, const Vec3& y) {
    return std::lexicographical_compare(x.data(), x.data() + 3, y.data(), y.data() + 3);
  });
  return roots;
}

// Names numerical roots by the elbow-family rules when the waist is about vertical (within 5°:
// "front" compares the waist angle with the target's azimuth) and the names come out distinct,
// else ik0, ik1, ... in the (lexicographic) order of the roots.
std::vector<IkSolution> name_roots(const RobotModel& model, const Vec3& target, const std::vector<Vec3>& roots) {
  std::vector<IkSolution> out;
  const Vec3 a0 = model.joints[0].rotation * model.joints[0].axis;
  if (a0.cross(Vec3::UnitZ()).norm() < std::sin(5.0 * kPi / 180.0)) {
    const double waist_sign = a0.z() > 0.0 ? 1.0 : -1.0;
    const double azimuth = std::atan2(target.y(), target.x());
    RobotData d;
    for (const Vec3& q : roots) {
      forward_kinematics(model, d, q);
      const bool front = std::abs(wrap(waist_sign * q[0] - azimuth)) < kPi / 2;
      const Vec3 a = target - d.world_origin[1], b = d.world_origin[2] - d.world_origin[1];
      Vec3 across(a.x(), a.y(), 0.0);  // horizontal direction of the shoulder → target line
      if (across.norm() < 1e-9) across = Vec3(std::cos(waist_sign * q[0]), std::sin(waist_sign * q[0]), 0.0);
      across.normalize();
      const bool up = a.dot(across) * b.z() - a.z() * b.dot(across) > 0.0;
      out.push_back({branch_name(front, up), q});
    }
    std::vector<int> ranks;
    for (const IkSolution& s : out) ranks.push_back(branch_rank(s.branch));
    std::sort(ranks.begin(), ranks.end());
    if (std::adjacent_find(ranks.begin(), ranks.end()) == ranks.end()) return out;
    out.clear();
  }
  for (std::size_t k = 0; k < roots.size(); ++k) out.push_back({"ik" + std::to_string(k), roots[k]});
  return out;
}

// All solutions, named, before the joint-limit filter.
std::vector<IkSolution> all_solutions(const RobotModel& model, const Vec3& target) {
  if (const auto g = elbow_geometry(model)) return elbow_solutions(*g, target);
  return name_roots(model, target, numerical_roots(model, target));
}

bool listed_before(const IkSolution& a, const IkSolution& b) {
  const int ra = branch_rank(a.branch), rb = branch_rank(b.branch);
  if (ra != rb) return ra < rb;
  if (a.branch.size() != b.branch.size()) return a.branch.size() < b.branch.size();  // ik2 before ik10
  return a.branch < b.branch;
}

std::string format(const char* fmt, double a, double b) {
  char buf[200];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}
}  // namespace

double wrap_angle(double a) { return std::remainder(a, 2.0 * kPi); }

int fit_to_limits(const RobotModel& model, JointVec& q) {
  JointVec fitted = q;
  for (int i = 0; i < q.size(); ++i) {
    const double base = wrap_angle(q[i]);
    bool found = false;
    for (int k = -3; k <= 3; ++k) {
      const double v = base + 2.0 * kPi * k;
      if (v >= model.lower[i] && v <= model.upper[i] && (!found || std::abs(v) < std::abs(fitted[i]))) {
        fitted[i] = v;
        found = true;
      }
    }
    if (!found) return i;
  }
  q = fitted;
  return -1;
}

bool same_configuration(const JointVec& a, const JointVec& b, double tol) {
  for (int i = 0; i < a.size(); ++i)
    if (std::abs(wrap_angle(a[i] - b[i])) > tol) return false;
  return true;
}

const std::vector<std::string>& elbow_branch_names() {
  static const std::vector<std::string> names = {"front_up", "front_down", "back_up", "back_down"};
  return names;
}

bool has_closed_form_ik(const RobotModel& model) { return elbow_geometry(model).has_value(); }

static void require_positioning_arm(const RobotModel& model) {
  if (model.dof() != kPositioningDof)
    throw ModelError("robot '" + model.name + "' has " + std::to_string(model.dof()) +
                     " joints: inverse kinematics of the tool point alone is solved for 3-joint arms only (a "
                     "longer chain needs the tool orientation, which is not yet supported)");
}

std::vector<IkSolution> solve_ik(const RobotModel& model, const Vec3& target) {
  require_positioning_arm(model);
  std::vector<IkSolution> candidates = all_solutions(model, target);
  std::stable_sort(candidates.begin(), candidates.end(), listed_before);
  std::vector<IkSolution> out;
  for (IkSolution& s : candidates) {
    if (fit_to_limits(model, s.q) >= 0) continue;
    if (std::any_of(out.begin(), out.end(), [&](const IkSolution& o) { return same_configuration(o.q, s.q, kSameConfig); }))
      continue;
    out.push_back(std::move(s));
  }
  return out;
}

std::string ik_failure_reason(const RobotModel& model, const Vec3& target) {
  require_positioning_arm(model);
  std::vector<IkSolution> candidates = all_solutions(model, target);
  std::stable_sort(candidates.begin(), candidates.end(), listed_before);
  if (candidates.empty()) {
    if (const auto g = elbow_geometry(model)) {
      const double rho = std::hypot(target.x(), target.y());
      if (rho < std::abs(g->lateral))
        return format("inside the inner hole: %.4g m from the waist axis, closer than the arm's lateral offset of %.4g m",
                      rho, std::abs(g->lateral));
      const double reach = g->upper.norm() + g->fore.norm(), fold = std::abs(g->upper.norm() - g->fore.norm());
      const std::vector<WaistSolution> waists = waist_solutions(*g, target);
      const WaistSolution& facing = waists[0].facing <= waists[1].facing ? waists[0] : waists[1];
      const double dist = facing.target.norm();
      if (dist < fold)
        return format("inside the inner hole: %.4g m from the shoulder, but the arm folds no closer than %.4g m", dist, fold);
      return format("out of reach: %.4g m from the shoulder, but the arm reaches only %.4g m", dist, reach);
    }
    RobotData d;
    forward_kinematics(model, d, Vec3::Zero());
    const double reach = (d.world_origin[2] - d.world_origin[1]).norm() + (d.tip - d.world_origin[2]).norm();
    return format("out of reach: numerical IK found no configuration putting the tip there (%.4g m from the "
                  "shoulder at q = 0; the arm is %.4g m long)",
                  (target - d.world_origin[1]).norm(), reach);
  }
  if (!solve_ik(model, target).empty()) return "";
  std::string why = "outside the joint limits:";
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    JointVec q = candidates[k].q;
    const int j = fit_to_limits(model, q);
    char buf[240];
    std::snprintf(buf, sizeof buf, "%s %s needs %s = %.1f deg (limits %.1f..%.1f deg)", k ? ";" : "",
                  candidates[k].branch.c_str(), model.joints[j].name.c_str(), deg(wrap(candidates[k].q[j])),
                  deg(model.lower[j]), deg(model.upper[j]));
    why += buf;
  }
  return why;
}

}  // namespace robotour
