#include "solvers/transfer/detour_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>

#include "solvers/transfer/splitmix.hpp"

namespace robotour {

namespace {

// FNV-1a over the values of both configurations: the generator's seed depends on the pair only
// (−0 taken as +0, as the cache key does, so that one key never stands for two detours).
std::uint64_t pair_seed(const JointVec& qa, const JointVec& qb) {
  std::uint64_t h = 14695981039346656037ull;
  auto mix = [&](const JointVec& q) {
    for (Eigen::Index j = 0; j < q.size(); ++j) {
      const double value = q[j] + 0.0;
      std::uint64_t bits;
      std::memcpy(&bits, &value, sizeof bits);
      for (int b = 0; b < 8; ++b) {
        h ^= (bits >> (8 * b)) & 0xffu;
        h *= 1099511628211ull;
      }
    }
  };
  mix(qa);
  mix(qb);
  return h;
}

// The least time of a rest-to-rest move from a to b under the velocity bounds alone.
double velocity_bound(const RobotModel& model, const JointVec& a, const JointVec& b) {
  double t = 0.0;
  for (Eigen::Index j = 0; j < a.size(); ++j) {
    const double v = model.velocity_limits[j];
    if (std::isfinite(v) && v > 0.0 && v < kUnboundedLimit) t = std::max(t, std::abs(b[j] - a[j]) / v);
  }
  return t;
}

}  // namespace

std::vector<DetourCandidate> detour_candidates(const RobotModel& model, const JointVec& qa, const JointVec& qb,
                                               int count, const JointVec& escape,
                                               const std::function<bool(const JointVec&)>& is_clear) {
  std::vector<DetourCandidate> out;
  if (count <= 0) return out;
  const Eigen::Index dof = qa.size();
  const JointVec mid = 0.5 * (qa + qb);
  JointVec half_range(dof);
  for (Eigen::Index j = 0; j < dof; ++j)
    half_range[j] = 0.5 * std::min(model.upper[j] - model.lower[j], 2.0 * std::numbers::pi);
  const double escape_norm = escape.size() == dof ? escape.norm() : 0.0;
  const bool escapes = std::isfinite(escape_norm) && escape_norm > 0.0;
  SplitMix64 generator{pair_seed(qa, qb)};
  for (int k = 0; k < count; ++k) {
    const double reach = kDetourReach * std::min(1.0, static_cast<double>(k + 1) / kDetourReachSteps);
    for (int draw = 0; draw < kDetourDrawsPerCandidate; ++draw) {
      JointVec offset(dof);
      for (Eigen::Index j = 0; j < dof; ++j) offset[j] = reach * half_range[j] * generator.symmetric();
      if (escapes && k % 2 == 0)
        offset = (kEscapeStep * (k / 2 + 1) / escape_norm) * escape + kEscapeJitter * offset;
      JointVec via(dof);
      for (Eigen::Index j = 0; j < dof; ++j) via[j] = std::clamp(mid[j] + offset[j], model.lower[j], model.upper[j]);
      if (!is_clear(via)) continue;
      const double second = velocity_bound(model, via, qb);
      out.push_back({via, velocity_bound(model, qa, via) + second, second});
      break;
    }
  }
  return out;
}

}  // namespace robotour
