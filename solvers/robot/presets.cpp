#include "solvers/robot/presets.hpp"

#include <cmath>
#include <numbers>

namespace robotour {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

LinkInertia rod_along_x(double mass, double length, double perpendicular, double axial) {
  LinkInertia b;
  b.mass = mass;
  b.com = Vec3(length / 2.0, 0.0, 0.0);
  b.inertia = Vec3(axial, perpendicular, perpendicular).asDiagonal();
  return b;
}

// One standard-DH link: T = Rz(θ) · Tz(d) · Tx(a) · Rx(α). `after_joint` is the fixed part
// Tz(d) Tx(a) Rx(α) that follows the joint rotation, i.e. DH frame i seen from the frame that
// joint i rotates (DH frame i−1 turned by θ_i).
struct DhLink {
  double a, d, alpha;
  double mass;
  Vec3 com;      // in DH frame i (Corke's r)
  Vec3 inertia;  // principal moments (Ixx, Iyy, Izz) about the CoM, DH frame i axes
};

Mat3 rot_x(double angle) { return Eigen::AngleAxisd(angle, Vec3::UnitX()).toRotationMatrix(); }
Mat3 rot_z(double angle) { return Eigen::AngleAxisd(angle, Vec3::UnitZ()).toRotationMatrix(); }

// Rigid transform x_parent = rotation * x_child + origin.
struct Pose {
  Mat3 rotation = Mat3::Identity();
  Vec3 origin = Vec3::Zero();
  Pose then(const Pose& child) const { return {rotation * child.rotation, rotation * child.origin + origin}; }
};

Pose after_joint(const DhLink& l) { return {rot_x(l.alpha), Vec3(l.a, 0.0, l.d)}; }

// Link i's body expressed in the frame joint i rotates.
LinkInertia body_in(const DhLink& l, const Pose& frame_i) {
  LinkInertia b;
  b.mass = l.mass;
  b.com = l.com;
  b.inertia = l.inertia.asDiagonal();
  return b.transformed(frame_i.rotation, frame_i.origin);
}

// Corke's PUMA 560 (Robotics Toolbox mdl_puma560, standard DH, after Armstrong, Khatib and
// Burdick 1986 as reconciled in Corke & Armstrong-Hélouvry, ICRA 1994), exactly as docs/robots.md.
const std::array<DhLink, 6> kPuma560 = {{
    {0.0, 0.0, std::numbers::pi / 2, 0.0, Vec3(0, 0, 0), Vec3(0.0, 0.35, 0.0)},
    {0.4318, 0.0, 0.0, 17.4, Vec3(-0.3638, 0.006, 0.2275), Vec3(0.13, 0.524, 0.539)},
    {0.0203, 0.15005, -std::numbers::pi / 2, 4.8, Vec3(-0.0203, -0.0141, 0.070), Vec3(0.066, 0.086, 0.0125)},
    {0.0, 0.4318, std::numbers::pi / 2, 0.82, Vec3(0, 0.019, 0), Vec3(1.8e-3, 1.3e-3, 1.8e-3)},
    {0.0, 0.0, -std::numbers::pi / 2, 0.34, Vec3(0, 0, 0), Vec3(0.3e-3, 0.4e-3, 0.3e-3)},
    {0.0, 0.0, 0.0, 0.09, Vec3(0, 0, 0.032), Vec3(0.15e-3, 0.15e-3, 0.04e-3)},
}};

// Corke's table is not a set of rigid bodies: link 1 has a moment about a single axis and no mass,
// and link 3 breaks the triangle inequality (0.066 + 0.0125 < 0.086), so RobotModel::validate (and
// any URDF tool) rejects it. A pure moment δ (1 − a aᵀ), a = a joint axis, can move between
// neighbouring links without changing any joint torque when the axes are parallel or, for the
// first link, perpendicular to the waist (Khalil's regrouping of base inertial parameters):
//  - link 1's 0.35 about the waist ≡ +0.35 on link 2's two moments perpendicular to the shoulder
//    axis (link 2's x, y; the shoulder axis is its z);
//  - δ on link 3's two moments perpendicular to the elbow axis (link 3's x, z; the elbow axis is
//    its −y) ≡ δ on link 2's x, y, so it is taken from there. δ = 0.004 makes link 3 physical.
// The torques stay exactly Corke's: tests/unit/test_kdl.cpp checks them against KDL fed the raw table.
std::array<DhLink, 6> puma560_rigid_bodies() {
  std::array<DhLink, 6> links = kPuma560;
  const double waist = links[0].inertia.y(), delta = 0.004;
  links[0].inertia = Vec3::Zero();
  links[1].inertia += Vec3(waist - delta, waist - delta, 0.0);
  links[2].inertia += Vec3(delta, 0.0, delta);
  return links;
}

// The first `count` joints of m from standard-DH links: joint i rotates about z of DH frame i−1, so
// JointModel i's fixed transform is the previous link's after_joint part, and link i's body is
// seen through after_joint(link i).
void set_dh_joints(RobotModel& m, const std::array<DhLink, 6>& links, const char* const* names, int count) {
  for (int i = 0; i < count; ++i) {
    JointModel& j = m.joints[i];
    j.name = names[i];
    j.axis = Vec3::UnitZ();
    if (i > 0) {
      const Pose prev = after_joint(links[i - 1]);
      j.rotation = prev.rotation;
      j.origin = prev.origin;
    }
    j.link = body_in(links[i], after_joint(links[i]));
  }
}
}  // namespace

RobotModel make_elbow3() {
  RobotModel m;
  m.name = "elbow3";
  // Waist about world z. The column's mass sits on the waist axis, so only its Izz matters; the
  // 1 kg and the transverse moments only make it a physically valid rigid body.
  JointModel& waist = m.joints[0];
  waist.name = "waist";
  waist.axis = Vec3::UnitZ();
  waist.link.mass = 1.0;
  waist.link.com = Vec3(0.0, 0.0, 0.25);
  waist.link.inertia = Vec3(0.0192, 0.0192, 0.0384).asDiagonal();
  // Shoulder at height d1; rotating about −y lifts the arm (x) towards +z: q2 is the elevation.
  JointModel& shoulder = m.joints[1];
  shoulder.name = "shoulder";
  shoulder.origin = Vec3(0.0, 0.0, 0.5);
  shoulder.axis = -Vec3::UnitY();
  shoulder.link = rod_along_x(8.0, 0.8, 0.4267, 0.01);
  // Elbow at the end of link 2, parallel to the shoulder; q3 is link 3's angle relative to link 2.
  JointModel& elbow = m.joints[2];
  elbow.name = "elbow";
  elbow.origin = Vec3(0.8, 0.0, 0.0);
  elbow.axis = -Vec3::UnitY();
  elbow.link = rod_along_x(4.0, 0.8, 0.2133, 0.005);
  m.tip = Vec3(0.8, 0.0, 0.0);
  elbow.link.add(LinkInertia::point_mass(2.0, m.tip));  // the tool, part of the arm (not payload)

  m.torque_limits = Vec3(140.0, 140.0, 50.0);
  m.velocity_limits = Vec3(3.0, 3.0, 3.5);
  m.lower = Vec3(-170.0, -90.0, -165.0) * kDeg;
  m.upper = Vec3(170.0, 150.0, 165.0) * kDeg;
  return m;
}

RobotModel make_puma560(const Vec3& locked_wrist) {
  RobotModel m;
  m.name = "puma560";
  const std::array<DhLink, 6> links = puma560_rigid_bodies();
  const char* names[3] = {"waist", "shoulder", "elbow"};
  set_dh_joints(m, links, names, 3);
  // Fold the locked wrist into link 3: DH frame 3, then frames 4..6 turned by q4..q6.
  Pose frame = after_joint(links[2]);
  for (int w = 0; w < 3; ++w) {
    const DhLink& l = links[3 + w];
    frame = frame.then(Pose{rot_z(locked_wrist[w]), Vec3::Zero()}).then(after_joint(l));
    m.joints[2].link.add(body_in(l, frame));
  }
  m.tip = frame.origin;  // origin of DH frame 6 = wrist centre (a4 = a5 = a6 = d5 = d6 = 0)

  // Joint ranges: Corke's mdl_puma560 qlim in its own sign convention (α1 = +π/2, so q2 > 0
  // lifts the upper arm and q3 = −90° stretches the forearm): q1 ∈ [−160°, 160°],
  // q2 ∈ [−45°, 225°], q3 ∈ [−225°, 45°]. (Listings with α1 = −π/2 flip q2/q3 and print the
  // ranges as [−225°, 45°] and [−45°, 225°].)
  m.lower = Vec3(-160.0, -45.0, -225.0) * kDeg;
  m.upper = Vec3(160.0, 225.0, 45.0) * kDeg;
  // Peak joint torques of Armstrong, Khatib & Burdick (ICRA 1986), the figures used throughout the
  // PUMA time-optimal-control literature.
  m.torque_limits = Vec3(97.6, 186.4, 89.4);
  // Joint speed limits: no manufacturer figure is available to us, so these are chosen, plausible
  // values for this arm (about 110, 86 and 138 deg/s), not measurements.
  m.velocity_limits = Vec3(1.9, 1.5, 2.4);
  return m;
}

RobotModel make_puma560_6dof() {
  constexpr int kJoints = 6;
  RobotModel m = RobotModel::with_dof(kJoints);
  m.name = "puma560_6dof";
  const std::array<DhLink, 6> links = puma560_rigid_bodies();
  const char* names[kJoints] = {"waist", "shoulder", "elbow", "wrist_roll", "wrist_bend", "wrist_swivel"};
  set_dh_joints(m, links, names, kJoints);  // as make_puma560, for all six links
  m.tip = after_joint(links[5]).origin;  // origin of DH frame 6, the flange (= wrist centre: d6 = 0)
  // Corke's mdl_puma560 qlim, as make_puma560 for joints 1–3; the wrist q4 ∈ [−110°, 170°],
  // q5 ∈ [−100°, 100°], q6 ∈ [−266°, 266°].
  m.lower = (JointVec(kJoints) << -160.0, -45.0, -225.0, -110.0, -100.0, -266.0).finished() * kDeg;
  m.upper = (JointVec(kJoints) << 160.0, 225.0, 45.0, 170.0, 100.0, 266.0).finished() * kDeg;
  // Peak joint torques of Armstrong, Khatib & Burdick (ICRA 1986), wrist included.
  m.torque_limits = (JointVec(kJoints) << 97.6, 186.4, 89.4, 24.2, 20.1, 21.3).finished();
  // Joint speed limits: chosen, plausible values as for make_puma560 (the wrist 5 rad/s, as
  // jobs/robots/puma560.urdf), not manufacturer figures.
  m.velocity_limits = (JointVec(kJoints) << 1.9, 1.5, 2.4, 5.0, 5.0, 5.0).finished();
  return m;
}

std::vector<std::string> preset_names() { return {"elbow3", "puma560", "puma560_6dof"}; }

RobotModel make_preset(const std::string& name) {
  if (name == "elbow3") return make_elbow3();
  if (name == "puma560") return make_puma560();
  if (name == "puma560_6dof") return make_puma560_6dof();
  std::string known;
  for (const auto& n : preset_names()) known += (known.empty() ? "" : ", ") + n;
  throw ModelError("unknown robot preset '" + name + "' (known: " + known + ")");
}

}  // namespace robotour
