#include "solvers/collision/continuous_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace robotour {

namespace {
// The path is cut into this many equal pieces, each with its own bound on |dq_k/ds|: the bound
// follows the path's speed profile (slow at the ends, fast in the middle) at 32 maxima per joint.
constexpr int kPieces = 32;

// max |q'_k(s)| over [s0, s1] for each joint: q' is quadratic, so the ends and its vertex.
JointVec joint_speed_bound(const HermitePath& path, double s0, double s1) {
  const JointVec d0 = path.first_derivative(s0), d1 = path.first_derivative(s1);
  const JointVec dd0 = path.second_derivative(0.0), dd1 = path.second_derivative(1.0);
  JointVec out = d0.cwiseAbs().cwiseMax(d1.cwiseAbs());
  for (int k = 0; k < path.dof(); ++k) {
    // q'' is linear in s: q''(s) = dd0 + s (dd1 − dd0); its root is the vertex of q'.
    const double slope = dd1[k] - dd0[k];
    if (slope == 0.0) continue;
    const double v = -dd0[k] / slope;
    if (v > s0 && v < s1) {
      double q, dq, ddq;
      path.evaluate_joint(k, v, q, dq, ddq);
      out[k] = std::max(out[k], std::abs(dq));
    }
  }
  return out;
}
}  // namespace

double ContinuousCheck::margin_at(const JointVec& q, int* pair) {
  data_.set_configuration(q);
  double worst = std::numeric_limits<double>::infinity();
  for (int p = 0; p < static_cast<int>(model_.pairs().size()); ++p) {
    const CollisionPair& cp = model_.pairs()[p];
    const double m = data_.distance(cp, false).distance - cp.required;
    if (m < worst) {
      worst = m;
      if (pair) *pair = p;
    }
  }
  return worst;
}

ClearanceCheck ContinuousCheck::check(const HermitePath& path) {
  ClearanceCheck out;
  const long before = data_.queries();
  const int dof = path.dof();
  std::array<JointVec, kPieces> speed;
  for (int i = 0; i < kPieces; ++i) speed[i] = joint_speed_bound(path, double(i) / kPieces, double(i + 1) / kPieces);
  const int n_links = model_.link_count();
  // rate[l][i]: how fast (m per unit s) any point of link l can move on piece i.
  std::vector<std::array<double, kPieces>> rate(static_cast<std::size_t>(n_links));
  for (int l = 0; l < n_links; ++l)
    for (int i = 0; i < kPieces; ++i) {
      double r = 0.0;
      for (int k = 0; k < dof; ++k) r += model_.reach(l, k) * speed[i][k];
      rate[l][i] = r;
    }
  auto piece = [](double s) { return std::min(kPieces - 1, static_cast<int>(s * kPieces)); };
  for (int p = 0; p < static_cast<int>(model_.pairs().size()); ++p) {
    const CollisionPair& cp = model_.pairs()[p];
    auto pair_rate = [&](int i) { return rate[cp.link][i] + (cp.self ? rate[cp.other][i] : 0.0); };
    double s = 0.0;
    while (true) {
      data_.set_configuration(path.position(s));
      const double gap = data_.distance(cp, false).distance - cp.required - kDistanceAccuracy;
      if (gap < kMinimumGap) {
        if (out.clear || s < out.s) {
          out.clear = false;
          out.s = s;
          out.margin = gap + kDistanceAccuracy;
          out.pair = p;
        }
        break;
      }
      // The largest step whose stretch has a rate no higher than the one used for it.
      const int first = piece(s);
      double r = pair_rate(first), step = r > 0.0 ? gap / r : 1.0;
      for (int last = piece(std::min(1.0, s + step)); last > first;) {
        double r_max = r;
        for (int i = first + 1; i <= last; ++i) r_max = std::max(r_max, pair_rate(i));
        if (r_max <= r) break;
        r = r_max;
        step = gap / r;
        last = piece(std::min(1.0, s + step));
      }
      if (s + step >= 1.0) break;
      s += step;
    }
  }
  out.queries = data_.queries() - before;
  return out;
}

}  // namespace robotour
