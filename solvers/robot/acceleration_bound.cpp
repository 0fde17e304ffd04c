#include "solvers/robot/acceleration_bound.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <vector>

#include "solvers/robot/dynamics.hpp"

namespace robotour {
namespace interval {

// Outward rounding: a result of round-to-nearest is within half a unit in the last place of the
// exact value; moving it out by this relative amount (two units) and by kUnderflow (below any
// normal number's unit) keeps the exact value inside.
constexpr double kWiden = 4.5e-16;
constexpr double kUnderflow = 1e-300;
inline double down(double x) { return x - (std::abs(x) * kWiden + kUnderflow); }
inline double up(double x) { return x + (std::abs(x) * kWiden + kUnderflow); }

// A closed interval [lo, hi] of reals; every operation returns an interval that contains every
// result of the operation on members of its operands.
struct Interval {
  double lo = 0.0, hi = 0.0;
  Interval() = default;
  Interval(double x) : lo(x), hi(x) {}  // NOLINT(google-explicit-constructor): Eigen casts doubles in
  Interval(double l, double h) : lo(l), hi(h) {}
  double magnitude() const { return std::max(std::abs(lo), std::abs(hi)); }
  double mid() const { return 0.5 * (lo + hi); }
  Interval& operator+=(const Interval& b);
  Interval& operator-=(const Interval& b);
  Interval& operator*=(const Interval& b);
};

inline Interval operator+(const Interval& a, const Interval& b) { return {down(a.lo + b.lo), up(a.hi + b.hi)}; }
inline Interval operator-(const Interval& a, const Interval& b) { return {down(a.lo - b.hi), up(a.hi - b.lo)}; }
inline Interval operator-(const Interval& a) { return {-a.hi, -a.lo}; }
inline Interval operator*(const Interval& a, const Interval& b) {
  const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {down(std::min({p[0], p[1], p[2], p[3]})), up(std::max({p[0], p[1], p[2], p[3]}))};
}
inline Interval& Interval::operator+=(const Interval& b) { return *this = *this + b; }
inline Interval& Interval::operator-=(const Interval& b) { return *this = *this - b; }
inline Interval& Interval::operator*=(const Interval& b) { return *this = *this * b; }

// libm's cos and sin are within one unit in the last place (≤ 2.3e-16 on [−1, 1]); this absolute
// widening covers that and the rounding of the extrema's positions k·π/2 (an extremum missed by
// rounding lies within 1e-15 of an end, where the function is within 1e-30 of ±1).
constexpr double kTrigWiden = 1e-15;

// The range of cos(x − phase) over [a, b]: cos for phase 0, sin for phase π/2.
Interval cos_range(double a, double b, double phase) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (b - a >= kTwoPi) return {-1.0, 1.0};
  const double ca = std::cos(a - phase), cb = std::cos(b - phase);
  double lo = std::min(ca, cb), hi = std::max(ca, cb);
  // Maxima at phase + 2kπ, minima at phase + π + 2kπ.
  if (phase + kTwoPi * std::ceil((a - phase) / kTwoPi) <= b) hi = 1.0;
  if (phase + std::numbers::pi + kTwoPi * std::ceil((a - phase - std::numbers::pi) / kTwoPi) <= b) lo = -1.0;
  return {std::max(-1.0, lo - kTrigWiden), std::min(1.0, hi + kTrigWiden)};
}

}  // namespace interval
}  // namespace robotour

namespace Eigen {
template <>
struct NumTraits<robotour::interval::Interval> : NumTraits<double> {
  using Real = robotour::interval::Interval;
  using NonInteger = robotour::interval::Interval;
  using Literal = robotour::interval::Interval;
  using Nested = robotour::interval::Interval;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 2, AddCost = 4, MulCost = 8 };
};
}  // namespace Eigen

namespace robotour {

namespace {

using interval::Interval;
using IMat3 = Mat3T<Interval>;
using IVec3 = Vec3T<Interval>;
using IJointVec = JointVecT<Interval>;

// R = c·I + s·[a]× + (1 − c)·a aᵀ, written entry by entry as a_i a_j + (δ_ij − a_i a_j)·c + [a]×_ij·s
// so that c and s each occur once per entry (an interval expression in which a variable occurs
// once is exact up to rounding).
IMat3 interval_axis_rotation(const Vec3& axis, const Interval& c, const Interval& s) {
  const Interval x(axis.x()), y(axis.y()), z(axis.z());
  const Interval a[3] = {x, y, z};
  const Interval cross[3][3] = {{Interval(0.0), -z, y}, {z, Interval(0.0), -x}, {-y, x, Interval(0.0)}};
  IMat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Interval aa = a[i] * a[j];
      r(i, j) = aa + (Interval(i == j ? 1.0 : 0.0) - aa) * c + cross[i][j] * s;
    }
  return r;
}

// A box of joint angles: [lo_j, hi_j] for joints 1..n−1 (joint 0 is handled apart, see below).
struct Box {
  JointVec lo, hi;
};

struct BoxValue {
  bool resolved = false;
  JointVec y;             // |q̈_j| ≤ y_j over the box (valid when resolved)
  AccelerationRange range;  // lower_j ≤ q̈_j ≤ upper_j over the box, within ±y
};

class Evaluator {
 public:
  Evaluator(const RobotModel& model, const AccelerationBoundSettings& settings) : model_(model), n_(model.dof()) {
    torque_.resize(n_);
    speed_.resize(n_);
    friction_.resize(n_);
    for (int j = 0; j < n_; ++j) {
      torque_[j] = interval::up(model.torque_limits[j] * (1.0 + settings.torque_margin));
      speed_[j] = interval::up(model.velocity_limits[j] * (1.0 + settings.velocity_margin));
      friction_[j] = interval::up(interval::up(std::abs(model.viscous[j]) * speed_[j]) + std::abs(model.coulomb[j]));
    }
    // M and the Coriolis terms do not depend on joint 0's angle (turning the whole chain about
    // the first axis changes no kinetic energy); gravity does unless the first axis is exactly
    // vertical (parallel to gravity), so joint 0 is taken at 0 for M and over the whole circle
    // for h unless the axis is parallel.
    const Vec3 first_axis = model.joints[0].rotation * model.joints[0].axis;
    gravity_free_of_q0_ = first_axis.cross(model.gravity).isZero(0.0);
  }

  BoxValue evaluate(const Box& box) const {
    BoxValue out;
    std::array<IMat3, kMaxDof> e_mass, e_h;
    for (int i = 0; i < n_; ++i) {
      Interval c(1.0), s(0.0), c_h(1.0), s_h(0.0);
      if (i > 0) {
        c = c_h = interval::cos_range(box.lo[i], box.hi[i], 0.0);
        s = s_h = interval::cos_range(box.lo[i], box.hi[i], std::numbers::pi / 2);
      } else if (!gravity_free_of_q0_) {
        c_h = s_h = Interval(-1.0, 1.0);
      }
      const IMat3 fixed = model_.joints[i].rotation.cast<Interval>();
      e_mass[i] = fixed * interval_axis_rotation(model_.joints[i].axis, c, s);
      e_h[i] = fixed * interval_axis_rotation(model_.joints[i].axis, c_h, s_h);
    }
    const IJointVec zero = IJointVec::Constant(n_, Interval(0.0));
    Eigen::Matrix<Interval, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDof, kMaxDof> mass(n_, n_);
    for (int k = 0; k < n_; ++k) {
      IJointVec unit = zero;
      unit[k] = Interval(1.0);
      mass.col(k) = detail::rnea_terms<Interval, detail::RneaTerms::kNoVelocity>(model_, e_mass, zero, unit,
                                                                                   IVec3::Constant(Interval(0.0)));
    }
    IJointVec qd(n_);
    for (int j = 0; j < n_; ++j) qd[j] = Interval(-speed_[j], speed_[j]);
    const IVec3 base = (-model_.gravity).cast<Interval>();
    const IJointVec h = detail::rnea_terms<Interval, detail::RneaTerms::kFull>(model_, e_h, qd, zero, base);

    JointMat mid(n_, n_);
    for (int r = 0; r < n_; ++r)
      for (int c = 0; c < n_; ++c) mid(r, c) = mass(r, c).mid();
    const Eigen::PartialPivLU<JointMat> lu(mid);
    const JointMat inv = lu.inverse();
    if (!inv.allFinite()) return out;
    // E = I − R·M over the box; |M⁻¹| ≤ |R| + |E|·|M⁻¹| entrywise.
    JointMat e_abs(n_, n_);
    double contraction = 0.0;  // ‖|E|‖∞, the largest row sum
    for (int r = 0; r < n_; ++r) {
      double row = 0.0;
      for (int c = 0; c < n_; ++c) {
        Interval acc(r == c ? 1.0 : 0.0);
        for (int k = 0; k < n_; ++k) acc -= Interval(inv(r, k)) * mass(k, c);
        e_abs(r, c) = acc.magnitude();
        row += e_abs(r, c);
      }
      contraction = std::max(contraction, row * kSumRounding);
    }
    if (!(contraction < kMaxContraction)) return out;
    // s_j bounds |τ_j − h_j − friction_j|; b = |R| s.
    JointVec s(n_), b(n_);
    for (int j = 0; j < n_; ++j) s[j] = interval::up(interval::up(torque_[j] + h[j].magnitude()) + friction_[j]);
    for (int r = 0; r < n_; ++r) b[r] = (inv.row(r).cwiseAbs() * s).value() * kSumRounding;
    // z = |M⁻¹| s satisfies z ≤ b + |E| z, so z ≤ y* = (I − |E|)⁻¹ b (|E| ≥ 0, ‖|E|‖∞ < 1); the
    // iteration y ← b + |E| y from any y ≥ y* stays ≥ y* and falls towards it. The start
    // ‖b‖∞ / (1 − ‖|E|‖∞) is ≥ y* (‖y*‖∞ ≤ ‖b‖∞ + ‖|E|‖∞ ‖y*‖∞).
    JointVec y = JointVec::Constant(n_, b.maxCoeff() / (1.0 - contraction) * kSumRounding);
    for (int it = 0; it < kRefinements; ++it) {
      const JointVec next = (b + e_abs * y) * kSumRounding;
      y = y.cwiseMin(next);
    }
    out.resolved = y.allFinite();
    out.y = y;
    // Signs: q̈ = R u + E q̈ for the true M (M⁻¹ = R + E M⁻¹), u = τ − h − f over the box and
    // |q̈| ≤ y, so q̈_i ∈ (R [u])_i ± (|E| y)_i. Gravity then takes the margin it leaves on one
    // side and adds it on the other, where y counts it on both.
    const JointVec spread = (e_abs * y) * kSumRounding;
    out.range.lower.resize(n_);
    out.range.upper.resize(n_);
    for (int r = 0; r < n_; ++r) {
      Interval ru(0.0);
      for (int j = 0; j < n_; ++j) {
        const Interval uj = Interval(-torque_[j], torque_[j]) - h[j] - Interval(-friction_[j], friction_[j]);
        ru += Interval(inv(r, j)) * uj;
      }
      out.range.lower[r] = std::max(-y[r], interval::down(ru.lo - spread[r]));
      out.range.upper[r] = std::min(y[r], interval::up(ru.hi + spread[r]));
    }
    return out;
  }

  // The same bound at one configuration with q̇ = 0: a lower estimate of what any box around it
  // could prove, the reference of the refinement.
  JointVec at_point(const JointVec& q) const {
    JointVec q0 = q;
    q0[0] = 0.0;
    const JointMat inv = mass_matrix(model_, q0).inverse();
    const JointVec g = gravity_torques(model_, q);
    JointVec s(n_);
    for (int j = 0; j < n_; ++j) s[j] = torque_[j] + std::abs(g[j]) + friction_[j];
    return inv.cwiseAbs() * s;
  }

  int dof() const { return n_; }

 private:
  // Sums of at most 2·kMaxDof + 1 non-negative rounded terms are within 16 units in the last
  // place of their exact value; this factor covers that, and the division by 1 − ‖|E|‖∞.
  static constexpr double kSumRounding = 1.0 + 1e-12;
  // Boxes where ‖|E|‖∞ is not below this are split rather than bounded: the Neumann bound
  // degrades as 1/(1 − ‖|E|‖∞).
  static constexpr double kMaxContraction = 0.9;
  // Fixed-point steps from the start bound: each shrinks the excess over y* by ‖|E|‖∞ at least.
  static constexpr int kRefinements = 40;

  const RobotModel& model_;
  int n_;
  JointVec torque_, speed_, friction_;
  bool gravity_free_of_q0_ = false;
};

struct Leaf {
  Box box;
  BoxValue value;
  double score;  // the largest y_j / reference_j at evaluation (+inf unresolved)
  int id;        // creation order: ties of score go to the older box, so the order is deterministic
};

struct LooserFirst {
  bool operator()(const Leaf& a, const Leaf& b) const {
    if (a.score != b.score) return a.score < b.score;
    return a.id > b.id;
  }
};

}  // namespace

AccelerationBound certified_acceleration_bound(const RobotModel& model, const AccelerationBoundSettings& settings) {
  const int n = model.dof();
  const Evaluator eval(model, settings);
  AccelerationBound out;
  out.limit = JointVec::Constant(n, std::numeric_limits<double>::infinity());

  JointVec reference = JointVec::Zero(n);
  int next_id = 0;
  auto make_leaf = [&](const Box& box) {
    const JointVec centre = 0.5 * (box.lo + box.hi);
    reference = reference.cwiseMax(eval.at_point(centre));
    Leaf leaf{box, eval.evaluate(box), std::numeric_limits<double>::infinity(), next_id++};
    ++out.boxes;
    if (leaf.value.resolved) leaf.score = leaf.value.y.cwiseQuotient(reference).maxCoeff();
    return leaf;
  };
  // Every angle of joints 1..n−1 (M and h are 2π-periodic in each), so the bound holds wherever
  // a path goes, inside the joint limits or not; joint 0 is handled by the evaluator.
  Box whole{JointVec::Constant(n, -std::numbers::pi), JointVec::Constant(n, std::numbers::pi)};
  whole.lo[0] = whole.hi[0] = 0.0;
  std::priority_queue<Leaf, std::vector<Leaf>, LooserFirst> leaves;
  leaves.push(make_leaf(whole));
  while (out.boxes + 2 <= settings.max_boxes && leaves.top().score > 1.0 + settings.tolerance) {
    const Leaf worst = leaves.top();
    leaves.pop();
    int axis = 1;
    for (int j = 2; j < n; ++j)
      if (worst.box.hi[j] - worst.box.lo[j] > worst.box.hi[axis] - worst.box.lo[axis]) axis = j;
    const double cut = 0.5 * (worst.box.lo[axis] + worst.box.hi[axis]);
    Box left = worst.box, right = worst.box;
    left.hi[axis] = cut;
    right.lo[axis] = cut;
    leaves.push(make_leaf(left));
    leaves.push(make_leaf(right));
  }
  JointVec limit = JointVec::Zero(n);
  while (!leaves.empty()) {
    const Leaf& leaf = leaves.top();
    if (leaf.value.resolved)
      limit = limit.cwiseMax(leaf.value.y);
    else
      ++out.unresolved;
    leaves.pop();
  }
  out.certified = out.unresolved == 0;
  if (out.certified) out.limit = limit;
  return out;
}

namespace {

AccelerationRange unbounded(int n) {
  const double inf = std::numeric_limits<double>::infinity();
  return {JointVec::Constant(n, -inf), JointVec::Constant(n, inf)};
}

AccelerationRange merged(const AccelerationRange& a, const AccelerationRange& b) {
  return {a.lower.cwiseMin(b.lower), a.upper.cwiseMax(b.upper)};
}

// An unresolved box is bisected along its widest angle, `depth` times at most.
AccelerationRange bound_box(const Evaluator& eval, const Box& box, int depth) {
  const BoxValue v = eval.evaluate(box);
  if (v.resolved) return v.range;
  if (depth == 0) return unbounded(eval.dof());
  int axis = 1;
  for (int j = 2; j < eval.dof(); ++j)
    if (box.hi[j] - box.lo[j] > box.hi[axis] - box.lo[axis]) axis = j;
  const double cut = 0.5 * (box.lo[axis] + box.hi[axis]);
  Box left = box, right = box;
  left.hi[axis] = cut;
  right.lo[axis] = cut;
  return merged(bound_box(eval, left, depth - 1), bound_box(eval, right, depth - 1));
}

int positive_mod(long i, int m) { return static_cast<int>(((i % m) + m) % m); }

// Angles are placed in cells after widening by this much, so that rounding in the division by
// the cell width cannot leave out the cell an angle on a cell edge belongs to.
constexpr double kCellEdgeSlack = 1e-9;
// A box is read on the finest level where it spans at most this many cells + 1 per joint: finer
// levels fit the box more closely, and each query reads up to (this + 1)^(n−1) cells.
constexpr double kCellsPerJointQueried = 3.0;

}  // namespace

AccelerationMap::AccelerationMap(const RobotModel& model, const AccelerationMapSettings& settings) : dof_(model.dof()) {
  const int n = dof_;
  if (n - 1 > settings.max_grid_joints) {
    const AccelerationBound b = certified_acceleration_bound(model, settings.bound);
    cells_ = {1};
    levels_ = {{AccelerationRange{-b.limit, b.limit}}};
    unresolved_ = b.certified ? 0 : 1;
    return;
  }
  dims_ = n - 1;
  const Evaluator eval(model, settings.bound);
  const int g = settings.cells_per_joint;
  const double width = 2.0 * std::numbers::pi / g;
  std::size_t total = 1;
  for (int k = 0; k < dims_; ++k) total *= static_cast<std::size_t>(g);
  std::vector<AccelerationRange> finest(total);
  for (std::size_t flat = 0; flat < total; ++flat) {
    Box box{JointVec::Zero(n), JointVec::Zero(n)};
    std::size_t rest = flat;
    for (int k = 0; k < dims_; ++k) {
      const auto i = static_cast<double>(rest % static_cast<std::size_t>(g));
      rest /= static_cast<std::size_t>(g);
      box.lo[k + 1] = -std::numbers::pi + i * width;
      box.hi[k + 1] = -std::numbers::pi + (i + 1.0) * width;
    }
    finest[flat] = bound_box(eval, box, settings.split_depth);
    if (!finest[flat].upper.allFinite()) ++unresolved_;
  }
  cells_.push_back(g);
  levels_.push_back(std::move(finest));
  // Each coarser level halves the cells per joint; a cell's bound is the largest of its children's.
  while (cells_.back() > 1) {
    const int child = cells_.back(), parent = child / 2;
    std::size_t count = 1;
    for (int k = 0; k < dims_; ++k) count *= static_cast<std::size_t>(parent);
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<AccelerationRange> up(count, AccelerationRange{JointVec::Constant(n, inf), JointVec::Constant(n, -inf)});
    const std::vector<AccelerationRange>& below = levels_.back();
    for (std::size_t flat = 0; flat < below.size(); ++flat) {
      std::size_t rest = flat, target = 0, stride = 1;
      for (int k = 0; k < dims_; ++k) {
        target += (rest % static_cast<std::size_t>(child)) / 2 * stride;
        rest /= static_cast<std::size_t>(child);
        stride *= static_cast<std::size_t>(parent);
      }
      up[target] = merged(up[target], below[flat]);
    }
    cells_.push_back(parent);
    levels_.push_back(std::move(up));
  }
}

JointVec AccelerationMap::least() const {
  JointVec out = JointVec::Constant(dof_, std::numeric_limits<double>::infinity());
  for (const AccelerationRange& cell : levels_.front())
    for (int j = 0; j < dof_; ++j) {
      const double lo = cell.lower[j], hi = cell.upper[j];
      out[j] = std::min(out[j], lo < 0.0 && hi > 0.0 ? std::min(-lo, hi) : std::max(std::abs(lo), std::abs(hi)));
    }
  return out;
}

bool AccelerationMap::spans_all(const JointVec& half_width) const {
  if (dims_ == 0) return true;
  for (int k = 0; k < dims_; ++k)
    if (!(2.0 * half_width[k + 1] >= 2.0 * std::numbers::pi)) return false;
  return true;
}

AccelerationRange AccelerationMap::over(const JointVec& lo, const JointVec& hi) const {
  if (dims_ == 0) return levels_.front().front();
  // The finest level whose cells are at least a third as wide as the box: at most four cells per
  // joint.
  double widest = 0.0;
  for (int k = 0; k < dims_; ++k) widest = std::max(widest, hi[k + 1] - lo[k + 1] + 2.0 * kCellEdgeSlack);
  std::size_t level = 0;
  while (level + 1 < cells_.size() && kCellsPerJointQueried * 2.0 * std::numbers::pi / cells_[level] < widest) ++level;
  const int g = cells_[level];
  const double width = 2.0 * std::numbers::pi / g;
  std::array<long, kMaxDof> first{}, count{};
  for (int k = 0; k < dims_; ++k) {
    first[k] = static_cast<long>(std::floor((lo[k + 1] - kCellEdgeSlack + std::numbers::pi) / width));
    const long last = static_cast<long>(std::floor((hi[k + 1] + kCellEdgeSlack + std::numbers::pi) / width));
    count[k] = std::min<long>(last - first[k] + 1, g);
  }
  const double inf = std::numeric_limits<double>::infinity();
  AccelerationRange out{JointVec::Constant(dof_, inf), JointVec::Constant(dof_, -inf)};
  std::array<long, kMaxDof> step{};
  for (;;) {
    std::size_t flat = 0, stride = 1;
    for (int k = 0; k < dims_; ++k) {
      flat += static_cast<std::size_t>(positive_mod(first[k] + step[k], g)) * stride;
      stride *= static_cast<std::size_t>(g);
    }
    out = merged(out, levels_[level][flat]);
    int k = 0;
    while (k < dims_ && ++step[k] == count[k]) step[k++] = 0;
    if (k == dims_) break;
  }
  return out;
}

namespace {

// Where a range does not reach past 0 (the joint could not start or stop that way within the
// box), this stands in for its side: a larger value is still an upper bound of the acceleration,
// and a constant keeps the time falling as the box grows.
constexpr double kAccelerationFloor = 1e-6;  // rad/s²

// Joint j moving by Δ accelerates towards qb_j and brakes against it: for Δ ≥ 0 by at most
// upper_j and −lower_j.
double joints_time(const JointVec& qa, const JointVec& qb, const JointVec& speed, const AccelerationRange& range) {
  double t = 0.0;
  for (int j = 0; j < qa.size(); ++j) {
    const double delta = qb[j] - qa[j];
    const double accelerate = std::max(kAccelerationFloor, delta >= 0.0 ? range.upper[j] : -range.lower[j]);
    const double brake = std::max(kAccelerationFloor, delta >= 0.0 ? -range.lower[j] : range.upper[j]);
    t = std::max(t, rest_to_rest_time(std::abs(delta), speed[j], accelerate, brake));
  }
  return t;
}

// The search between the velocity-limit time (a bound) and the time under the box of that time
// (not one): G falls slowly, so a first try near the top of the bracket mostly holds and ends
// the search in two evaluations of G (the complete graph of a 10⁴-point bound evaluates 5·10⁷
// pairs); otherwise bisection, this many steps at most.
constexpr double kFirstTry = 0.95;
constexpr int kBisections = 5;
// The bracket is left once it is this narrow relative to its lower end.
constexpr double kBracketTolerance = 1e-3;

}  // namespace

double rest_to_rest_transfer_bound(const AccelerationMap& map, const JointVec& qa, const JointVec& qb,
                                   const JointVec& speed) {
  const int n = static_cast<int>(qa.size());
  double velocity_time = 0.0;
  for (int j = 0; j < n; ++j) velocity_time = std::max(velocity_time, std::abs(qb[j] - qa[j]) / speed[j]);
  if (map.empty() || velocity_time == 0.0) return velocity_time;
  const JointVec mid = 0.5 * (qa + qb);
  // G(T): the joints' least time under the accelerations of the box a motion of time T stays in.
  // A motion of time T* satisfies T* ≥ G(T*), and G falls as T grows, so every T ≤ G(T) is
  // ≤ T* (T* < T would give T* ≥ G(T*) ≥ G(T) ≥ T).
  auto g = [&](double t) {
    JointVec lo(n), hi(n);
    for (int j = 0; j < n; ++j) {
      const double half = 0.5 * speed[j] * t * (1.0 + kCellEdgeSlack);
      lo[j] = mid[j] - half;
      hi[j] = mid[j] + half;
    }
    return joints_time(qa, qb, speed, map.over(lo, hi));
  };
  double lo = velocity_time, hi = g(velocity_time);
  if (!(hi > lo)) return lo;
  // A box that already spans every cell reads the same range for any larger T: G is constant
  // from there, and G(T_v) is the fixed point.
  if (map.spans_all(0.5 * speed * velocity_time * (1.0 + kCellEdgeSlack))) return hi;
  if (const double t = lo + kFirstTry * (hi - lo); t <= g(t)) return t;
  hi = lo + kFirstTry * (hi - lo);
  for (int k = 0; k < kBisections && hi - lo > kBracketTolerance * lo; ++k) {
    const double t = 0.5 * (lo + hi);
    if (t <= g(t))
      lo = t;
    else
      hi = t;
  }
  return lo;
}

double rest_to_rest_time(double distance, double speed, double accelerate, double brake) {
  // The velocity of any such motion lies under min(a⁺ t, a⁻ (T − t), v), whose area grows with
  // T; this is the T where it reaches the distance. s = 1/a⁺ + 1/a⁻: without the speed limit the
  // peak V satisfies d = V² s / 2 and T = V s.
  const double s = 1.0 / accelerate + 1.0 / brake;
  if (2.0 * distance <= speed * speed * s) return std::sqrt(2.0 * distance * s);
  return distance / speed + 0.5 * speed * s;
}

double rest_to_rest_time(double distance, double speed, double acceleration) {
  if (!(acceleration < std::numeric_limits<double>::infinity())) return distance / speed;
  if (distance * acceleration <= speed * speed) return 2.0 * std::sqrt(distance / acceleration);
  return distance / speed + speed / acceleration;
}

}  // namespace robotour
