#pragma once
// The immutable description of an arm: a serial chain of 3 to kMaxDof revolute joints, the rigid
// bodies they carry, bounds, friction and gravity. Joint-space quantities are JointVec: Eigen
// vectors of run-time size dof() and compile-time capacity kMaxDof, so nothing allocates. Per-evaluation scratch lives in
// RobotData (Pinocchio-style Model/Data split), so one model is shared read-only by all threads.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstring>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace robotour {

// Joint counts a model may have: positioning arms (3) up to redundant arms (7).
inline constexpr int kMinDof = 3;
inline constexpr int kMaxDof = 7;
// Cartesian quantities.
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
template <class S> using Vec3T = Eigen::Matrix<S, 3, 1>;
template <class S> using Mat3T = Eigen::Matrix<S, 3, 3>;
// Joint-space quantities (configurations, rates, torques, bounds): dof() entries.
template <class S> using JointVecT = Eigen::Matrix<S, Eigen::Dynamic, 1, 0, kMaxDof, 1>;
using JointVec = JointVecT<double>;
using JointMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDof, kMaxDof>;
// The path parameters u of a transfer: the 2·dof Hermite end slopes (ra_1..n, rb_1..n), followed,
// for the richer path family of the refinement (hermite_path.hpp), by the offsets of the cubic
// B-spline's free control points: joint vectors, as many as the kMaxSlopes entries hold
// (HermitePath::max_interior_knots: kMaxInteriorKnots for six or seven joints, more for fewer).
inline constexpr int kMaxInteriorKnots = 3;
inline constexpr int kMaxSlopes = (2 + kMaxInteriorKnots) * kMaxDof;
using Slopes = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxSlopes, 1>;
// Bitwise equality (−0 and +0 apart, NaN equal to itself): the same slopes give the same path,
// solve and kinematics to the bit, so a result computed for `a` may be reused for `b`.
inline bool same_bits(const Slopes& a, const Slopes& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}
// A joint vector or slopes from listed values, e.g. joint_values({0.1, -0.4, 1.2}); more values than
// the capacity is std::invalid_argument.
template <class V = JointVec>
V listed_values(std::initializer_list<double> values) {
  if (values.size() > static_cast<std::size_t>(V::MaxSizeAtCompileTime))
    throw std::invalid_argument("more values than a joint vector or slopes hold");
  V out(static_cast<Eigen::Index>(values.size()));
  std::copy(values.begin(), values.end(), out.begin());
  return out;
}
inline JointVec joint_values(std::initializer_list<double> values) { return listed_values<JointVec>(values); }
inline Slopes slope_values(std::initializer_list<double> values) { return listed_values<Slopes>(values); }

// d tip / d q: 3 × dof().
using TipJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDof>;

// Raised for a model that cannot be used (bad mass, inertia, limits ...). The message says why.
struct ModelError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Mass properties of everything rigidly attached between one moving joint and the next.
struct LinkInertia {
  double mass = 0.0;
  Vec3 com = Vec3::Zero();          // centre of mass, in the joint's frame
  Mat3 inertia = Mat3::Zero();      // rotational inertia about the CoM, in the joint's frame

  // Lumps another body (given in the same frame) into this one (parallel-axis theorem).
  void add(const LinkInertia& other);
  // A point mass at position p (in this frame).
  static LinkInertia point_mass(double mass, const Vec3& p);
  // The same body seen from a parent frame: x_parent = rotation * x_child + origin.
  LinkInertia transformed(const Mat3& rotation, const Vec3& origin) const;
};

struct JointModel {
  std::string name;
  Mat3 rotation = Mat3::Identity();  // fixed rotation, parent frame -> this joint's frame at q = 0
  Vec3 origin = Vec3::Zero();        // this joint's origin, in the parent frame
  Vec3 axis = Vec3::UnitZ();         // unit rotation axis, in this joint's frame
  LinkInertia link;                  // the body this joint moves (up to the next moving joint)
};

// The "no bound" default of limits (large but finite, so that products stay finite).
inline constexpr double kUnboundedLimit = 1e9;

// A default-constructed model has kMinDof joints; with_dof(n) makes one of n. Either has massless
// links at the world origin and unbounded limits: presets and the URDF loader fill them in.
struct RobotModel {
  std::string name;
  std::vector<JointModel> joints = std::vector<JointModel>(kMinDof);  // joint 0's parent: the world
  Vec3 tip = Vec3::Zero();        // tool point, in the last joint's frame
  // Further points of the last link, in its frame, that obstacle planes keep on their free side as
  // they do the tip (solvers/transfer/path_geometry.hpp): the flange, when a tool moved the tip
  // beyond it (robot.tool). Empty: the tip alone.
  std::vector<Vec3> guarded_points;
  Vec3 gravity{0.0, 0.0, -9.81};  // world frame, m/s²
  JointVec torque_limits = JointVec::Constant(kMinDof, kUnboundedLimit);    // |τ| ≤ torque_limits, N·m
  JointVec velocity_limits = JointVec::Constant(kMinDof, kUnboundedLimit);  // |q̇| ≤ velocity_limits, rad/s
  JointVec lower = JointVec::Constant(kMinDof, -kUnboundedLimit);           // joint position limits, rad
  JointVec upper = JointVec::Constant(kMinDof, kUnboundedLimit);
  JointVec viscous = JointVec::Zero(kMinDof);  // τ_friction = viscous ∘ q̇ + coulomb ∘ sign(q̇)
  JointVec coulomb = JointVec::Zero(kMinDof);
  double payload = 0.0;  // point mass at the tip already lumped into the last link, kg

  // A chain of `dof` joints (kMinDof..kMaxDof; ModelError otherwise).
  static RobotModel with_dof(int dof);

  int dof() const { return static_cast<int>(joints.size()); }
  bool has_friction() const { return viscous.any() || coulomb.any(); }
  // Adds a point mass at the tip to the last link (and records it in `payload`).
  void add_payload(double mass);
  // Throws ModelError naming the offending field when the model is physically meaningless.
  void validate() const;
  // Every parameter that changes a transfer time, printed exactly (hex floats), for cache keys.
  std::string fingerprint() const;
};

// Per-thread scratch and results of the last kinematic evaluation.
struct RobotData {
  std::array<Mat3, kMaxDof> world_rotation;  // orientation of each joint frame in the world (dof() used)
  std::array<Vec3, kMaxDof> world_origin;    // origin of each joint frame in the world
  Vec3 tip = Vec3::Zero();                // world tip position
};

// Rotation by angle q about a unit axis (Rodrigues); templated so AutoDiff flows through it.
template <class S>
Mat3T<S> axis_rotation(const Vec3& axis, const S& q) {
  using std::cos;
  using std::sin;
  const S c = cos(q), s = sin(q), v = S(1) - c;
  const double x = axis.x(), y = axis.y(), z = axis.z();
  Mat3T<S> r;
  r << c + x * x * v, x * y * v - z * s, x * z * v + y * s,
       y * x * v + z * s, c + y * y * v, y * z * v - x * s,
       z * x * v - y * s, z * y * v + x * s, c + z * z * v;
  return r;
}

}  // namespace robotour
