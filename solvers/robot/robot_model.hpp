#pragma once
// The immutable description of a 3-DOF positioning arm: a serial chain of three revolute joints,
// the rigid bodies they carry, bounds, friction and gravity. Per-evaluation scratch lives in
// RobotData (Pinocchio-style Model/Data split), so one model is shared read-only by all threads.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <stdexcept>
#include <string>

namespace robotour {

inline constexpr int kDof = 3;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
template <class S> using Vec3T = Eigen::Matrix<S, 3, 1>;
template <class S> using Mat3T = Eigen::Matrix<S, 3, 3>;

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

struct RobotModel {
  std::string name;
  std::array<JointModel, kDof> joints;  // joint 0's parent frame is the world frame
  Vec3 tip = Vec3::Zero();              // tool point, in joint 2's frame
  Vec3 gravity{0.0, 0.0, -9.81};        // world frame, m/s²
  Vec3 torque_limits = Vec3::Constant(1e9);    // |τ| ≤ torque_limits, N·m
  Vec3 velocity_limits = Vec3::Constant(1e9);  // |q̇| ≤ velocity_limits, rad/s
  Vec3 lower = Vec3::Constant(-1e9);           // joint position limits, rad
  Vec3 upper = Vec3::Constant(1e9);
  Vec3 viscous = Vec3::Zero();   // τ_friction = viscous ∘ q̇ + coulomb ∘ sign(q̇)
  Vec3 coulomb = Vec3::Zero();
  double payload = 0.0;          // point mass at the tip already lumped into joint 2's link, kg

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
  std::array<Mat3, kDof> world_rotation;  // orientation of each joint frame in the world
  std::array<Vec3, kDof> world_origin;    // origin of each joint frame in the world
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
