#include "solvers/transfer/start_slopes.hpp"

#include <algorithm>
#include <cstdint>

#include "solvers/robot/kinematics.hpp"

namespace robotour {

namespace {
// Box half-width = kBoxPerMove × the largest joint move, at least kBoxPerMove × kMinimumMove rad:
// three times the move lets a joint overshoot and come back (an elbow fold); the floor keeps
// room for a curve around a plane when the joints hardly move.
constexpr double kBoxPerMove = 3.0;
constexpr double kMinimumMove = 0.05;
// Starts stay inside this fraction of the box, so that the optimiser can poll on both sides.
constexpr double kStartInsideBox = 0.9;
// Task-space starts retreat from the planes by these multiples of the chord length.
constexpr double kRetreats[] = {0.5, 1.0};
constexpr int kTaskSpaceStarts = 2;
// Perturbed starts: each scaled slope y is multiplied by 1 + kRelativeSpread·ξ and shifted by
// kAbsoluteSpread·ξ' (ξ, ξ' uniform in [−1, 1]): wide enough to land in other basins (elbow up
// or down, around either side of a plane), narrow enough to stay near plausible paths.
constexpr double kRelativeSpread = 0.6;
constexpr double kAbsoluteSpread = 0.3;
// Damping of the least-squares tip-velocity inversion (near singular configurations).
constexpr double kDamping = 1e-6;
constexpr std::uint64_t kStartSeed = 0x5eed7a5f3e5c0ffeULL;

// Deterministic uniform numbers in [−1, 1] (splitmix64): identical on every platform.
struct StartRng {
  std::uint64_t state;
  double symmetric() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-52 - 1.0;
  }
};
}  // namespace

StartSlopes::StartSlopes(const RobotModel& model, const PathGeometry& geometry) : model_(model), geometry_(geometry) {}

Slopes StartSlopes::box_half_widths(const JointVec& qa, const JointVec& qb) {
  return Slopes::Constant(2 * qa.size(), kBoxPerMove * std::max((qb - qa).cwiseAbs().maxCoeff(), kMinimumMove));
}

// The minimum-norm joint rate for a tip velocity (damped least squares; a longer chain moves
// only as much as the tip needs).
JointVec StartSlopes::joint_slope_for(const JointVec& q, const Vec3& tip_velocity) {
  const TipJacobian j = tip_jacobian(model_, data_, q);
  const Mat3 jjt = j * j.transpose() + kDamping * Mat3::Identity();
  return j.transpose() * jjt.ldlt().solve(tip_velocity);
}

Slopes StartSlopes::task_space_start(double retreat, const JointVec& qa, const JointVec& qb, const Slopes& w) {
  const Vec3 pa = tip_position(model_, qa), pb = tip_position(model_, qb);
  const Vec3 chord = pb - pa;
  Vec3 va = chord, vb = chord;
  for (const PlaneObstacle& o : geometry_.obstacles()) {
    const double push = retreat * chord.norm() + 4.0 * o.clearance;
    if (geometry_.touches(o, qa)) va -= push * o.normal;
    if (geometry_.touches(o, qb)) vb += push * o.normal;
  }
  const int n = model_.dof();
  Slopes u(2 * n);
  u.head(n) = joint_slope_for(qa, va);
  u.tail(n) = joint_slope_for(qb, vb);
  for (int i = 0; i < 2 * n; ++i) u[i] = std::clamp(u[i], -kStartInsideBox * w[i], kStartInsideBox * w[i]);
  return u;
}

Slopes StartSlopes::perturbed(int index, const Slopes& centre, const Slopes& w) const {
  StartRng rng{kStartSeed + static_cast<std::uint64_t>(index) * 0x632be59bd9b4e019ULL};  // one stream per start
  Slopes u(centre.size());
  for (int i = 0; i < u.size(); ++i) {
    const double y = centre[i] / w[i] * (1.0 + kRelativeSpread * rng.symmetric()) + kAbsoluteSpread * rng.symmetric();
    u[i] = std::clamp(y, -kStartInsideBox, kStartInsideBox) * w[i];
  }
  return u;
}

Slopes StartSlopes::start(int index, const JointVec& qa, const JointVec& qb, const Slopes& best_so_far, const Slopes& w) {
  const Slopes straight = HermitePath::straight_slopes(qa, qb);
  if (index == 0) return straight;
  int perturbation = index;
  if (geometry_.has_obstacles()) {
    if (index <= kTaskSpaceStarts) return task_space_start(kRetreats[index - 1], qa, qb, w);
    perturbation = index - kTaskSpaceStarts;
  }
  return perturbed(index, perturbation % 2 ? straight : best_so_far, w);
}

}  // namespace robotour
