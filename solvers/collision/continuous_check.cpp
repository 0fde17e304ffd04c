#include "solvers/collision/continuous_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace robotour {

namespace {
// The path is cut into this many equal pieces, each with its own bound on |dq_k/ds|: the bound
// follows the path's speed profile (slow at the ends, fast in the middle) at 32 maxima per joint.
constexpr int kPieces = 32;
// m: a pair whose bounding spheres are this far beyond its required distance steps on the
// spheres' bound alone; closer pairs ask FCL for the exact distance.
constexpr double kSphereGapEnough = 0.02;
// A pair is renewed at a stop of the sweep when its certificate would end within this fraction
// of its last step: pairs of similar step share a stop instead of each asking for its own.
constexpr double kRenewAhead = 0.5;
// m: a pair whose triangle-plane bound (triangle_bound.hpp) leaves at least this gap steps on it
// without an FCL query. Closer, the distance's longer step is worth a query; 0.3 mm and 1 mm
// made the same number of queries to 2 % on the example cell (bench/log/cell.md).
constexpr double kPlaneGapEnough = 1e-3;
// At a renewal, a pair's last exact distance less its links' displacement since stands in for a
// new query while it keeps at least this share of the gap measured then: the motion bounds that
// set the step are loose, so the links have most often moved far less than the gap.
constexpr double kRememberedShare = 0.2;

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

double ContinuousCheck::margin_at(const JointVec& q, int* pair, double enough, DistanceMemory* memory) {
  data_.set_configuration(q);
  PairDistance d;
  const int closest = data_.closest_pair(false, d, enough, memory);
  if (pair) *pair = closest;
  if (closest < 0) return model_.pairs().empty() ? std::numeric_limits<double>::infinity() : enough;
  return std::min(d.distance - model_.pairs()[static_cast<std::size_t>(closest)].required, enough);
}

double ContinuousCheck::step_for(const CollisionPair& p, double gap, const StepMotion& motion) const {
  // Two bounds on how far any point of the link(s) can move over a step Δ, each of the form
  // b·Δ + c·Δ²/2; the step is the longer of the two roots of bound = gap.
  //
  // Per joint: for a point x of a link on body b, |dx/ds| ≤ Σ_{k≤b} d_k(s)·|q_k'|, with d_k its
  // distance to joint k's axis. At the step's start d_k ≤ ρ_k, the sphere centre's distance to
  // the axis plus the radius; along the step d_k grows by at most the point's own motion relative
  // to the axis, itself ≤ R·Δ with R the configuration-free rate (the chain's reach). So
  // b = Σ ρ_k |q_k'| and c = R·Σ |q_k'|.
  //
  // From the twist: the link's velocity at the start is exact — the sphere centre's ċ = Σ z_k ×
  // (c − o_k)·q_k' and the rotation rate ω = Σ z_k·q_k', so every point moves at most |ċ| + |ω|·r
  // there, which sees joints whose motions cancel — and every point's acceleration along the
  // step is at most Σ r_k·|q_k''| + 2·r_max·W² (r_k the reach from joint k, W = Σ |q_k'|: the
  // axes turn at most W, and a point moves relative to any joint's origin at most r_max·W). So
  // b = |ċ| + |ω|·r and c = Σ r_k|q_k''| + 2·r_max·W². Both terms add for a self pair.
  double b_joints = 0.0, c_joints = 0.0, b_twist = 0.0, c_twist = 0.0;
  for (const int link : {p.link, p.self ? p.other : -1}) {
    if (link < 0) continue;
    const int body = model_.cell().links[static_cast<std::size_t>(link)].body;
    const Vec3& centre = data_.link_centre(link);
    const double radius = model_.link_sphere(link).radius;
    double rate = 0.0, speed_sum = 0.0, reach_max = 0.0, reach_acceleration = 0.0;
    Vec3 centre_velocity = Vec3::Zero(), spin = Vec3::Zero();
    for (int k = 0; k <= body; ++k) {
      const Vec3 arm = centre - data_.joint_origin(k);
      const double to_axis = arm.cross(data_.joint_axis(k)).norm() + radius;
      b_joints += to_axis * motion.speed[k];
      rate += model_.reach(link, k) * motion.speed[k];
      speed_sum += motion.speed[k];
      centre_velocity += data_.joint_axis(k).cross(arm) * motion.velocity[k];
      spin += data_.joint_axis(k) * motion.velocity[k];
      reach_max = std::max(reach_max, model_.reach(link, k));
      reach_acceleration += model_.reach(link, k) * motion.acceleration[k];
    }
    c_joints += rate * speed_sum;
    b_twist += centre_velocity.norm() + spin.norm() * radius;
    c_twist += reach_acceleration + 2.0 * reach_max * speed_sum * speed_sum;
  }
  auto root = [gap](double b, double c) {
    if (!(b > 0.0) && !(c > 0.0)) return 1.0;  // nothing moves
    return 2.0 * gap / (b + std::sqrt(b * b + 2.0 * c * gap));
  };
  return std::max(root(b_joints, c_joints), root(b_twist, c_twist));
}

ClearanceCheck ContinuousCheck::check(const HermitePath& path) {
  // Bit for bit, as a cache would: a verdict never stands for a path that only compares equal
  // (−0 against +0), so it does not matter which pair a thread solved before.
  const auto same = [](const auto& a, const auto& b) {
    return a.size() == b.size() &&
           std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
  };
  for (const Verdict& v : remembered_)
    if (same(v.start, path.start()) && same(v.end, path.end()) && same(v.slopes, path.slopes())) {
      ClearanceCheck again = v.check;
      again.queries = 0;
      return again;
    }
  Verdict& v = remembered_[static_cast<std::size_t>(next_remembered_)];
  next_remembered_ = (next_remembered_ + 1) % kRemembered;
  v.check = certify(path);
  ++counts_.paths;
  (v.check.clear ? counts_.queries_passed : counts_.queries_failed) += v.check.queries;
  if (!v.check.clear) ++counts_.failed;
  v.start = path.start();
  v.end = path.end();
  v.slopes = path.slopes();
  return v.check;
}

void ContinuousCheck::start_pair() {
  remembered_ = {};
  last_failure_.s = -1.0;
  passed_.start.resize(0);
}

ClearanceCheck ContinuousCheck::certify(const HermitePath& path) {
  ClearanceCheck out;
  const long before = data_.queries();
  // Where the last path between the same two configurations failed, first (a failure there is
  // as real as the quick look's).
  if (last_failure_.s >= 0.0 && last_failure_.start == path.start() && last_failure_.end == path.end()) {
    int pair = -1;
    const double margin = margin_at(path.position(last_failure_.s), &pair, kMinimumGap + kDistanceAccuracy,
                                    &last_failure_.memory);
    if (margin - kDistanceAccuracy < kMinimumGap) return {false, last_failure_.s, margin, pair, data_.queries() - before};
  }
  const auto failed = [&](const ClearanceCheck& c) {
    last_failure_.start = path.start();
    last_failure_.end = path.end();
    last_failure_.s = c.s;
    return c;
  };
  // A cheap look first: most paths that collide do so at one of a few evenly spaced samples,
  // and a violation seen there is a real one.
  for (int k = 1; k < kQuickSamples; ++k) {
    const double s = static_cast<double>(k) / kQuickSamples;
    int pair = -1;
    // Only a failing margin is needed exactly: a clear sample costs the queries of the pairs
    // whose bounds come within the gap, most often none.
    const double margin = margin_at(path.position(s), &pair, kMinimumGap + kDistanceAccuracy,
                                    &quick_memory_[static_cast<std::size_t>(k)]);
    if (margin - kDistanceAccuracy < kMinimumGap) {
      return failed({false, s, margin, pair, data_.queries() - before});
    }
  }
  std::array<JointVec, kPieces> speed, acceleration;
  for (int i = 0; i < kPieces; ++i) {
    const double s0 = double(i) / kPieces, s1 = double(i + 1) / kPieces;
    speed[i] = joint_speed_bound(path, s0, s1);
    // q'' is linear in s: its ends bound it over the piece.
    acceleration[i] = path.second_derivative(s0).cwiseAbs().cwiseMax(path.second_derivative(s1).cwiseAbs());
  }
  auto piece = [](double s) { return std::min(kPieces - 1, static_cast<int>(s * kPieces)); };
  // One sweep over s for all pairs: each pair is certified up to safe[p]; the sweep moves to the
  // least of them, places the arm there once, and renews every pair whose certificate ends
  // within kRenewAhead of its last step (renewing early is still a certificate from s on, so
  // the pairs share forward kinematics without a gap in any pair's coverage).
  const std::size_t n = model_.pairs().size();
  std::vector<double> safe(n, 0.0), last_step(n, 1.0);
  // Each pair's last exact distance in this sweep and where its links were then: at a later stop
  // that distance less the links' displacement since is a lower bound without a query.
  std::vector<Measurement> measured(n);
  // The last sweep that passed between the same two configurations: an optimiser's starts
  // converge to nearby paths, whose links pass close to where that sweep measured them. Its
  // distance at the nearest stop, less the links' displacement between the two placements, bounds
  // the distance here whatever the paths in between (the obstacles stand still).
  const bool warm = same_ends(passed_, path);
  SweepRecord& record = recording_;
  record.start = path.start();
  record.end = path.end();
  record.by_pair.resize(n);
  for (auto& list : record.by_pair) list.clear();
  const auto bound_from = [&](const CollisionPair& cp, const Measurement& m) {
    double moved = data_.displacement_since(cp.link, m.centre[0], m.rotation[0]);
    if (cp.self) moved += data_.displacement_since(cp.other, m.centre[1], m.rotation[1]);
    return m.distance - moved - cp.required - kDistanceAccuracy;
  };
  // Whether a remembered distance may stand in for a query: it proves the gap, and keeps at
  // least kRememberedShare of the gap measured then (else a query's longer step is worth it).
  const auto stands_in = [](double remembered, const Measurement& m, const CollisionPair& cp) {
    return remembered >= kMinimumGap && remembered >= kRememberedShare * (m.distance - cp.required - kDistanceAccuracy);
  };
  double s = 0.0;
  while (s < 1.0) {
    data_.set_configuration(path.position(s));
    const int first = piece(s);
    StepMotion motion;
    motion.velocity = path.first_derivative(s);
    for (std::size_t p = 0; p < n; ++p) {
      if (safe[p] > s + kRenewAhead * last_step[p]) continue;
      const CollisionPair& cp = model_.pairs()[p];
      // The bounding spheres' distance bounds the true one from below: where it leaves room
      // enough, it sets the step without an FCL query (shorter steps, far cheaper ones).
      const double sphere_gap = data_.distance_lower_bound(cp) - cp.required - kDistanceAccuracy;
      double gap = sphere_gap;
      if (sphere_gap < kSphereGapEnough) {
        Measurement& m = measured[p];
        const double remembered = m.distance >= 0.0 ? bound_from(cp, m) : -1.0;
        // A failure is only ever declared on a measured distance.
        if (m.distance >= 0.0 && stands_in(remembered, m, cp)) {
          gap = std::max(sphere_gap, remembered);
        } else {
          const Measurement* earlier = warm ? nearest_measurement(passed_.by_pair[p], s) : nullptr;
          const double from_earlier = earlier ? bound_from(cp, *earlier) : -1.0;
          if (earlier && stands_in(from_earlier, *earlier, cp)) {
            m = *earlier;
            gap = std::max(sphere_gap, from_earlier);
          } else {
            // The triangles' planes first, without a query: a link face-on to a mesh part is
            // bounded there to a fraction of a millimetre. FCL measures the pairs they leave
            // within kPlaneGapEnough, and only a measured distance ever fails a path.
            const double planes = data_.mesh_distance_lower_bound(cp);
            m.distance = planes - cp.required - kDistanceAccuracy >= kPlaneGapEnough ? planes
                                                                                     : data_.distance(cp, false).distance;
            m.centre[0] = data_.link_centre(cp.link);
            m.rotation[0] = data_.link_rotation(cp.link);
            if (cp.self) {
              m.centre[1] = data_.link_centre(cp.other);
              m.rotation[1] = data_.link_rotation(cp.other);
            }
            gap = m.distance - cp.required - kDistanceAccuracy;
          }
          m.s = s;
          record.by_pair[p].push_back(m);
        }
      }
      if (gap < kMinimumGap) {
        // The first failure decides; which pair fails first does not matter.
        return failed({false, s, gap + kDistanceAccuracy, static_cast<int>(p), data_.queries() - before});
      }
      // The step over the pieces it covers: grown until its own stretch's speeds set it.
      int last = first;
      double step = 0.0;
      while (true) {
        motion.speed = speed[first];
        motion.acceleration = acceleration[first];
        for (int i = first + 1; i <= last; ++i) {
          motion.speed = motion.speed.cwiseMax(speed[i]);
          motion.acceleration = motion.acceleration.cwiseMax(acceleration[i]);
        }
        step = step_for(cp, gap, motion);
        const int reached = piece(std::min(1.0, s + step));
        if (reached <= last) break;
        last = reached;
      }
      last_step[p] = step;
      safe[p] = std::max(safe[p], s + step);
    }
    s = *std::min_element(safe.begin(), safe.end());
  }
  out.queries = data_.queries() - before;
  std::swap(passed_, recording_);
  return out;
}

bool ContinuousCheck::same_ends(const SweepRecord& record, const HermitePath& path) {
  return record.start.size() > 0 && record.start == path.start() && record.end == path.end();
}

const ContinuousCheck::Measurement* ContinuousCheck::nearest_measurement(const std::vector<Measurement>& list,
                                                                         double s) {
  if (list.empty()) return nullptr;
  const auto after = std::lower_bound(list.begin(), list.end(), s,
                                      [](const Measurement& m, double at) { return m.s < at; });
  if (after == list.begin()) return &*after;
  if (after == list.end()) return &list.back();
  return (after->s - s) < (s - std::prev(after)->s) ? &*after : &*std::prev(after);
}

}  // namespace robotour
