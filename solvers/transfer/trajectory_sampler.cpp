#include "solvers/transfer/trajectory_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solvers/robot/dynamics.hpp"
#include "solvers/path/hermite_path.hpp"
#include "solvers/robot/kinematics.hpp"

namespace robotour {

namespace {

// Relative difference between a stored result's time and its path's verified time above which
// the result does not belong to the path (a cache hit re-verifies to the same bits; 1e-9 leaves
// room for a result carried over from another build).
constexpr double kConsistentTime = 1e-9;

// A sample at rest at a transfer's end. Coulomb friction is set-valued at q̇ = 0; its sign is taken
// from the direction of motion just inside the segment (the path tangent), as the verification
// does, so the torque is continuous at both ends of a transfer.
TrajectorySample at_rest(const RobotModel& model, double t, const JointVec& q, const JointVec& qdd,
                         const JointVec& tangent) {
  TrajectorySample s;
  s.t = t;
  s.q = q;
  s.qd = JointVec::Zero(model.dof());
  s.qdd = qdd;
  s.tau = rnea<double>(model, q, s.qd, qdd);
  for (int j = 0; j < model.dof(); ++j)
    s.tau[j] += model.coulomb[j] * (tangent[j] > 0.0 ? 1.0 : (tangent[j] < 0.0 ? -1.0 : 0.0));
  s.tip = tip_position(model, q);
  return s;
}

}  // namespace

std::vector<TrajectorySample> sample_transfer(const RobotModel& model, const JointVec& qa, const JointVec& qb,
                                              const TransferResult& r, const TransferSettings& settings,
                                              double rate_hz) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) throw std::invalid_argument("trajectory rate must be > 0 Hz");
  if (r.status == TransferStatus::degenerate) {
    const JointVec zero = JointVec::Zero(model.dof());
    return {at_rest(model, 0.0, qa, zero, zero)};
  }
  if (!is_feasible(r.status) || !std::isfinite(r.time))
    throw std::invalid_argument("cannot sample an infeasible transfer");
  // The time law does not depend on the obstacles (the solve already certified the geometry).
  const PathGeometry free_space(model, {});
  Verifier verifier(model, free_space, settings.grid, settings.check_factor);
  std::vector<HermitePath> legs;  // one path, or a detour's two legs with a stop between them
  if (r.has_detour()) {
    legs.emplace_back(qa, r.via, r.slopes);
    legs.emplace_back(r.via, qb, r.via_slopes);
  } else {
    legs.emplace_back(qa, qb, r.slopes);
  }
  std::vector<VerifiedProfile> profiles;
  double total = 0.0;
  for (const HermitePath& leg : legs) {
    profiles.push_back(verifier.verify(leg));
    if (!profiles.back().feasible) throw std::logic_error("transfer result does not match its path: no time law found");
    total += profiles.back().time;
  }
  if (std::abs(total - r.time) > kConsistentTime * r.time)
    throw std::logic_error("transfer result does not match its path: inconsistent time");
  std::vector<TrajectorySample> out = sample_profile(model, legs[0], profiles[0], rate_hz);
  if (legs.size() == 2) {
    // The second leg starts at rest where the first ends: its first sample repeats that instant.
    const double offset = profiles[0].time;
    const std::vector<TrajectorySample> second = sample_profile(model, legs[1], profiles[1], rate_hz);
    for (std::size_t i = 1; i < second.size(); ++i) {
      out.push_back(second[i]);
      out.back().t += offset;
    }
  }
  return out;
}

std::vector<TrajectorySample> sample_profile(const RobotModel& model, const HermitePath& path,
                                             const VerifiedProfile& profile, double rate_hz) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) throw std::invalid_argument("trajectory rate must be > 0 Hz");
  if (!profile.feasible) throw std::invalid_argument("cannot sample an infeasible profile");
  const double alpha = profile.alpha, total = profile.time;
  const JointVec& qa = path.start();
  const JointVec& qb = path.end();
  const std::vector<double>& x = profile.x;
  const std::vector<double>& a = profile.a;
  const int n = static_cast<int>(a.size());
  const double ds = 1.0 / n;
  std::vector<TrajectorySample> out;
  out.reserve(static_cast<std::size_t>(total * rate_hz) + 2);
  const JointVec start_tangent = path.first_derivative(0.0), end_tangent = path.first_derivative(1.0);
  out.push_back(at_rest(model, 0.0, qa, start_tangent * (a[0] / (alpha * alpha)), start_tangent));

  // Walk the intervals in unscaled time u = t/α: s(u) = s_k + √x_k (u − u_k) + a_k (u − u_k)²/2.
  int k = 0;
  double u_k = 0.0;  // unscaled time at node k
  auto interval_time = [&](int i) { return 2.0 * ds / (std::sqrt(x[i]) + std::sqrt(x[i + 1])); };
  double u_next = interval_time(0);
  for (long i = 1;; ++i) {
    const double t = static_cast<double>(i) / rate_hz;
    if (t >= total - 1e-9 / rate_hz) break;
    const double u = t / alpha;
    while (u > u_next && k + 1 < n) {
      ++k;
      u_k = u_next;
      u_next += interval_time(k);
    }
    const double tau = u - u_k;
    const double root = std::sqrt(x[k]);
    const double s = std::clamp(k * ds + root * tau + 0.5 * a[k] * tau * tau, k * ds, (k + 1) * ds);
    const double sd = std::max(0.0, root + a[k] * tau) / alpha;
    const double sdd = a[k] / (alpha * alpha);
    TrajectorySample sample;
    sample.t = t;
    JointVec dq, ddq;
    path.evaluate(s, sample.q, dq, ddq);
    sample.qd = dq * sd;
    sample.qdd = dq * sdd + ddq * (sd * sd);
    sample.tau = inverse_dynamics<double>(model, sample.q, sample.qd, sample.qdd);
    sample.tip = tip_position(model, sample.q);
    out.push_back(sample);
  }
  out.push_back(at_rest(model, total, qb, end_tangent * (a[n - 1] / (alpha * alpha)), end_tangent));
  return out;
}

}  // namespace robotour
