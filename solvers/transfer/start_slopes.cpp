#include "solvers/transfer/start_slopes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/transfer/splitmix.hpp"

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
// The fold start (StartSlopes::kFoldStart). On the bench's worst elbow3 pairs the fastest moves
// between a high and a low configuration (Ipopt's) leave the high end fast with the distal joints
// folding in (less inertia about the proximal ones) and arrive at the low end slowly, unfolding:
// braking against gravity is the bottleneck there. The high end's slopes are kFoldMoveHigh × Δq plus a fold of kFoldHigh × the
// largest joint move along the inertia descent, the low end's kFoldMoveLow × Δq and half the fold.
// The magnitudes form a small family ranked by the optimiser's own T*: on the pairs that need
// this basin no single magnitude reached it every time, and the fastest member did
// (bench/log/transfer_solver.md, "Transfer solver: the worst pairs").
constexpr double kFoldMoveHigh[] = {1.8, 2.2, 2.6};
constexpr double kFoldHigh[] = {1.2, 1.6, 2.0};
constexpr double kFoldMoveLow = 0.3;
constexpr double kFoldLowShare = 0.5;
// The fold start is made only for moves on which gravity supplies at least this share of the work
// the motors could do over the move, |ΔV| / Σ τ_b,j |Δq_j|: on the bench sets it gained at most
// 0.31 % on the pairs below 0.2, where the reasoning (braking against gravity) does not hold.
// A joint without a torque bound makes the share zero: nothing to brake against.
constexpr double kFoldMinGravityShare = 0.2;
// Step of the central differences of Δqᵀ M(q) Δq (rad): M is smooth, a ranking direction only.
constexpr double kInertiaStep = 1e-6;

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

// −∇_q (Δqᵀ M(q) Δq), normalised: the configuration change that most reduces the inertia the move
// sees (for an elbow arm, folding the elbow); zero when the inertia does not depend on q.
JointVec StartSlopes::inertia_descent(const JointVec& q, const JointVec& dq) const {
  const int n = model_.dof();
  JointVec d(n);
  for (int i = 0; i < n; ++i) {
    JointVec up = q, down = q;
    up[i] += kInertiaStep;
    down[i] -= kInertiaStep;
    d[i] = -(dq.dot(mass_matrix(model_, up) * dq) - dq.dot(mass_matrix(model_, down) * dq)) / (2.0 * kInertiaStep);
  }
  const double norm = d.norm();
  return norm > 0.0 ? JointVec(d / norm) : JointVec(JointVec::Zero(n));
}

double StartSlopes::potential_change(const JointVec& qa, const JointVec& qb) const {
  return 0.5 * (gravity_torques(model_, qa) + gravity_torques(model_, qb)).dot(qb - qa);
}

bool StartSlopes::fold_applies(const JointVec& qa, const JointVec& qb) const {
  const double work = model_.torque_limits.dot((qb - qa).cwiseAbs());
  return std::isfinite(work) && std::abs(potential_change(qa, qb)) >= kFoldMinGravityShare * work;
}

// Every member of the reversed pair is exactly the reversed member (−rb, −ra): Δq and the
// potential change flip sign, Δqᵀ M Δq does not; for a model without friction the reversed paths
// have the same T*, so the ranking picks the same member up to a tie in the last bits.
Slopes StartSlopes::fold_start(const JointVec& qa, const JointVec& qb, const Slopes& w, const TimeOf& time_of) const {
  const JointVec dq = qb - qa;
  const double move = dq.cwiseAbs().maxCoeff();
  const bool a_high = potential_change(qa, qb) < 0.0;
  const JointVec fold_a = inertia_descent(qa, dq), fold_b = inertia_descent(qb, dq);
  const int n = model_.dof();
  Slopes best;
  double best_time = 0.0;
  for (double k_high : kFoldMoveHigh)
    for (double f_high : kFoldHigh) {
      const double k_a = a_high ? k_high : kFoldMoveLow, k_b = a_high ? kFoldMoveLow : k_high;
      const double f_a = a_high ? f_high : kFoldLowShare * f_high, f_b = a_high ? kFoldLowShare * f_high : f_high;
      Slopes u(2 * n);
      u.head(n) = k_a * dq + f_a * move * fold_a;  // folding in on the way out...
      u.tail(n) = k_b * dq - f_b * move * fold_b;  // ...unfolding on the way in
      for (int i = 0; i < 2 * n; ++i) u[i] = std::clamp(u[i], -kStartInsideBox * w[i], kStartInsideBox * w[i]);
      const double t = time_of(u);
      if (best.size() == 0 || t < best_time) {  // the first member when none has a time law
        best = u;
        best_time = t;
      }
    }
  return best;
}

Slopes StartSlopes::perturbed(int index, const Slopes& centre, const Slopes& w) const {
  SplitMix64 rng{kStartSeed + static_cast<std::uint64_t>(index) * 0x632be59bd9b4e019ULL};  // one stream per start
  Slopes u(centre.size());
  for (int i = 0; i < u.size(); ++i) {
    const double y = centre[i] / w[i] * (1.0 + kRelativeSpread * rng.symmetric()) + kAbsoluteSpread * rng.symmetric();
    u[i] = std::clamp(y, -kStartInsideBox, kStartInsideBox) * w[i];
  }
  return u;
}

Slopes StartSlopes::start(int index, const JointVec& qa, const JointVec& qb, const Slopes& best_so_far, const Slopes& w,
                          const TimeOf& time_of) {
  const Slopes straight = HermitePath::straight_slopes(qa, qb);
  if (index == 0) return straight;
  if (index == kFoldStart) return fold_start(qa, qb, w, time_of);
  // The perturbations are numbered without the fold start: their seeds, and so the paths of the
  // jobs' cached pairs, do not depend on where it sits.
  if (index > kFoldStart) --index;
  int perturbation = index;
  if (geometry_.has_obstacles()) {
    if (index <= kTaskSpaceStarts) return task_space_start(kRetreats[index - 1], qa, qb, w);
    perturbation = index - kTaskSpaceStarts;
  }
  return perturbed(index, perturbation % 2 ? straight : best_so_far, w);
}

}  // namespace robotour
