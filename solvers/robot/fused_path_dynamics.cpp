#include "solvers/robot/fused_path_dynamics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/lane_math.hpp"

namespace robotour {

// As in lane_math.hpp: the kernel's helpers are always_inline, no Pack crosses a real call (GCC
// reports it at the end of the file, so the pragma stays in force for this whole file).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace {

using lanes::Pack;

// A 3-vector of lanes (or of model constants, S = double); all helpers inline into the kernel.
template <class S>
struct V3 {
  S x, y, z;
};

#define ROBOTOUR_INLINE [[gnu::always_inline]] inline

template <class A, class B>
ROBOTOUR_INLINE auto operator+(const V3<A>& a, const V3<B>& b) {
  return V3<decltype(a.x + b.x)>{a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class A, class B>
ROBOTOUR_INLINE auto cross(const V3<A>& a, const V3<B>& b) {
  return V3<decltype(a.x * b.x)>{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class S>
ROBOTOUR_INLINE V3<S> scaled(double k, const V3<S>& v) {
  return {k * v.x, k * v.y, k * v.z};
}
template <class S>
ROBOTOUR_INLINE V3<S> times(const double (&m)[3][3], const V3<S>& v) {
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}
template <class S>
ROBOTOUR_INLINE V3<S> times_transposed(const double (&m)[3][3], const V3<S>& v) {
  return {m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z, m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z,
          m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z};
}
ROBOTOUR_INLINE V3<double> vec(const double (&v)[3]) { return {v[0], v[1], v[2]}; }

// Rotation about the joint's z: child → parent is rotation · Rz(q), parent → child its transpose.
struct JointAngle {
  Pack c, s;
};
ROBOTOUR_INLINE V3<Pack> to_child(const FusedPathDynamics::Joint& j, const JointAngle& r, const V3<Pack>& v) {
  const V3<Pack> u = times_transposed(j.rotation, v);
  return {r.c * u.x + r.s * u.y, r.c * u.y - r.s * u.x, u.z};
}
ROBOTOUR_INLINE V3<Pack> to_parent(const FusedPathDynamics::Joint& j, const JointAngle& r, const V3<Pack>& v) {
  return times(j.rotation, V3<Pack>{r.c * v.x - r.s * v.y, r.s * v.x + r.c * v.y, v.z});
}

// The three channels' link wrenches of one joint (force, moment about the joint origin).
struct Wrenches {
  V3<Pack> f_mass, n_mass, f_full, n_full, f_gravity, n_gravity;
};

using Joints = std::array<FusedPathDynamics::Joint, kMaxDof>;

// One batch of kBatch points starting at k, for a chain of kDof joints.
template <int kDof>
ROBOTOUR_INLINE void batch(const Joints& joints, const double (&minus_gravity)[3], const double (&coulomb)[kMaxDof],
                           const PathSamplesSoa& in, int k, const PathTermsSoa& out) {
  JointAngle angle[kDof];
  Pack dq[kDof], ddq[kDof];
  for (int i = 0; i < kDof; ++i) {
    lanes::sincos(lanes::load(in.q[i] + k), angle[i].s, angle[i].c);
    dq[i] = lanes::load(in.dq[i] + k);
    ddq[i] = lanes::load(in.ddq[i] + k);
  }
  // Forward sweep. Channels: mass (q̇ = 0, q̈ = q'), full (q̇ = q', q̈ = q'', no gravity) and
  // gravity (q̇ = q̈ = 0, base acceleration −g). Parent quantities of joint 0 are zero except the
  // gravity channel's base acceleration, so joint 0 skips those terms.
  Wrenches wrench[kDof];
  V3<Pack> w{}, dw{}, a{};           // full channel
  V3<Pack> dw_mass{}, a_mass{};      // mass channel
  V3<Pack> a_gravity{};              // gravity channel
  for (int i = 0; i < kDof; ++i) {
    const FusedPathDynamics::Joint& j = joints[i];
    const V3<double> p = vec(j.origin), c = vec(j.com);
    if (i == 0) {
      const V3<Pack> base{Pack{} + minus_gravity[0], Pack{} + minus_gravity[1], Pack{} + minus_gravity[2]};
      a_gravity = to_child(j, angle[i], base);
      w = {Pack{}, Pack{}, dq[i]};
      dw = {Pack{}, Pack{}, ddq[i]};
      dw_mass = {Pack{}, Pack{}, dq[i]};
      a = {Pack{}, Pack{}, Pack{}};
      a_mass = a;
    } else {
      a = to_child(j, angle[i], a + cross(dw, p) + cross(w, cross(w, p)));
      a_mass = to_child(j, angle[i], a_mass + cross(dw_mass, p));
      a_gravity = to_child(j, angle[i], a_gravity);
      const V3<Pack> w_in = to_child(j, angle[i], w);
      const V3<Pack> dw_in = to_child(j, angle[i], dw);
      const V3<Pack> dw_mass_in = to_child(j, angle[i], dw_mass);
      w = {w_in.x, w_in.y, w_in.z + dq[i]};
      dw = {dw_in.x + w_in.y * dq[i], dw_in.y - w_in.x * dq[i], dw_in.z + ddq[i]};  // + ω_in × (q̇ e_z)
      dw_mass = {dw_mass_in.x, dw_mass_in.y, dw_mass_in.z + dq[i]};
    }
    Wrenches& out_w = wrench[i];
    const V3<Pack> a_com = (i == 0 ? cross(dw, c) : a + cross(dw, c)) + cross(w, cross(w, c));
    out_w.f_full = scaled(j.mass, a_com);
    out_w.n_full = times(j.inertia, dw) + cross(w, times(j.inertia, w)) + cross(c, out_w.f_full);
    const V3<Pack> a_com_mass = i == 0 ? cross(dw_mass, c) : a_mass + cross(dw_mass, c);
    out_w.f_mass = scaled(j.mass, a_com_mass);
    out_w.n_mass = times(j.inertia, dw_mass) + cross(c, out_w.f_mass);
    out_w.f_gravity = scaled(j.mass, a_gravity);
    out_w.n_gravity = cross(c, out_w.f_gravity);
  }
  // Backward sweep: accumulate the child's wrench, τ_i = n_i · e_z.
  for (int i = kDof - 1; i >= 0; --i) {
    Wrenches& cur = wrench[i];
    if (i + 1 < kDof) {
      const FusedPathDynamics::Joint& child = joints[i + 1];
      const V3<double> p = vec(child.origin);
      const Wrenches& ch = wrench[i + 1];
      auto accumulate = [&](V3<Pack>& f, V3<Pack>& n, const V3<Pack>& f_child, const V3<Pack>& n_child) {
        const V3<Pack> f_in = to_parent(child, angle[i + 1], f_child);
        f = f + f_in;
        n = n + to_parent(child, angle[i + 1], n_child) + cross(p, f_in);
      };
      accumulate(cur.f_mass, cur.n_mass, ch.f_mass, ch.n_mass);
      accumulate(cur.f_full, cur.n_full, ch.f_full, ch.n_full);
      accumulate(cur.f_gravity, cur.n_gravity, ch.f_gravity, ch.n_gravity);
    }
    lanes::store(out.m[i] + k, cur.n_mass.z);
    lanes::store(out.c[i] + k, cur.n_full.z);
    const Pack sign = dq[i] > 0.0 ? Pack{} + 1.0 : (dq[i] < 0.0 ? Pack{} - 1.0 : Pack{});
    lanes::store(out.g[i] + k, cur.n_gravity.z + coulomb[i] * sign);
  }
}

// One multi-versioned kernel per joint count (target_clones does not apply to templates).
#define ROBOTOUR_BATCHES(n)                                                                                      \
  ROBOTOUR_LANE_KERNEL void evaluate_batches_##n(const Joints& joints, const double (&minus_gravity)[3],         \
                                                 const double (&coulomb)[kMaxDof], const PathSamplesSoa& in,     \
                                                 int count, const PathTermsSoa& out) {                           \
    for (int k = 0; k < count; k += FusedPathDynamics::kBatch) batch<n>(joints, minus_gravity, coulomb, in, k, out); \
  }
ROBOTOUR_BATCHES(3)
ROBOTOUR_BATCHES(4)
ROBOTOUR_BATCHES(5)
ROBOTOUR_BATCHES(6)
ROBOTOUR_BATCHES(7)
#undef ROBOTOUR_BATCHES
static_assert(kMinDof == 3 && kMaxDof == 7, "one evaluate_batches_N per joint count");

#undef ROBOTOUR_INLINE

void put(const Mat3& m, double (&out)[3][3]) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[r][c] = m(r, c);
}
void put(const Vec3& v, double (&out)[3]) {
  for (int r = 0; r < 3; ++r) out[r] = v[r];
}

}  // namespace

static_assert(FusedPathDynamics::kBatch == lanes::kLanes);

FusedPathDynamics::FusedPathDynamics(const RobotModel& model, bool coulomb) : dof_(model.dof()) {
  const std::array<AxisAlignedJoint, kMaxDof> frames = axis_aligned_joints(model);
  for (int i = 0; i < dof_; ++i) {
    const JointModel& jm = model.joints[i];
    const Mat3& basis = frames[i].basis;
    Joint& j = joints_[i];
    put(frames[i].rotation, j.rotation);
    put(frames[i].origin, j.origin);
    put(Vec3(basis.transpose() * jm.link.com), j.com);
    put(Mat3(basis.transpose() * jm.link.inertia * basis), j.inertia);
    j.mass = jm.link.mass;
    coulomb_[i] = coulomb ? model.coulomb[i] : 0.0;
  }
  put(Vec3(-model.gravity), minus_gravity_);
}

void FusedPathDynamics::evaluate(const PathSamplesSoa& in, int count, const PathTermsSoa& out) const {
  switch (dof_) {
    case 3: return evaluate_batches_3(joints_, minus_gravity_, coulomb_, in, count, out);
    case 4: return evaluate_batches_4(joints_, minus_gravity_, coulomb_, in, count, out);
    case 5: return evaluate_batches_5(joints_, minus_gravity_, coulomb_, in, count, out);
    case 6: return evaluate_batches_6(joints_, minus_gravity_, coulomb_, in, count, out);
    case 7: return evaluate_batches_7(joints_, minus_gravity_, coulomb_, in, count, out);
    default: throw std::logic_error("FusedPathDynamics: unsupported joint count " + std::to_string(dof_));
  }
}

}  // namespace robotour
