// Inverse dynamics of both presets against Orocos KDL's recursive Newton–Euler solver. The KDL
// chains are written here from docs/robots.md's numbers (DH table, link masses and inertias), not
// from RobotModel, so a mistake in the preset or in our RNEA cannot cancel out.
#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/frames.hpp>
#include <numbers>
#include <random>

#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/presets.hpp"
#include "tests/support/shipped_arms.hpp"

using namespace robotour;

namespace {
constexpr double kPi = std::numbers::pi;

// elbow3: waist about z, shoulder and elbow about −y; KDL expresses each body in its segment's tip frame.
KDL::Chain elbow3_chain() {
  KDL::Chain c;
  c.addSegment(KDL::Segment("column", KDL::Joint("waist", KDL::Joint::RotZ), KDL::Frame(KDL::Vector(0, 0, 0.5)),
                            KDL::RigidBodyInertia(0.0, KDL::Vector::Zero(), KDL::RotationalInertia(0, 0, 0.0384))));
  const KDL::Vector minus_y(0, -1, 0);
  c.addSegment(KDL::Segment("upper_arm", KDL::Joint("shoulder", KDL::Vector::Zero(), minus_y, KDL::Joint::RotAxis),
                            KDL::Frame(KDL::Vector(0.8, 0, 0)),
                            KDL::RigidBodyInertia(8.0, KDL::Vector(-0.4, 0, 0), KDL::RotationalInertia(0.01, 0.4267, 0.4267))));
  c.addSegment(KDL::Segment("forearm", KDL::Joint("elbow", KDL::Vector::Zero(), minus_y, KDL::Joint::RotAxis),
                            KDL::Frame(KDL::Vector(0.8, 0, 0)),
                            KDL::RigidBodyInertia(4.0, KDL::Vector(-0.4, 0, 0), KDL::RotationalInertia(0.005, 0.2133, 0.2133))));
  c.addSegment(KDL::Segment("tool", KDL::Joint("tool_mount", KDL::Joint::Fixed), KDL::Frame::Identity(),
                            KDL::RigidBodyInertia(2.0, KDL::Vector::Zero())));
  return c;
}

// The full six-joint PUMA 560 in standard DH (Frame::DH = Rz(θ) Tz(d) Tx(a) Rx(α)).
KDL::Chain puma560_chain() {
  struct Row { double a, alpha, d, m, rx, ry, rz, ixx, iyy, izz; };
  const Row rows[6] = {
      {0, kPi / 2, 0, 0, 0, 0, 0, 0, 0.35, 0},
      {0.4318, 0, 0, 17.4, -0.3638, 0.006, 0.2275, 0.13, 0.524, 0.539},
      {0.0203, -kPi / 2, 0.15005, 4.8, -0.0203, -0.0141, 0.070, 0.066, 0.086, 0.0125},
      {0, kPi / 2, 0.4318, 0.82, 0, 0.019, 0, 1.8e-3, 1.3e-3, 1.8e-3},
      {0, -kPi / 2, 0, 0.34, 0, 0, 0, 0.3e-3, 0.4e-3, 0.3e-3},
      {0, 0, 0, 0.09, 0, 0, 0.032, 0.15e-3, 0.15e-3, 0.04e-3},
  };
  KDL::Chain c;
  for (const Row& r : rows)
    c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(r.a, r.alpha, r.d, 0.0),
                              KDL::RigidBodyInertia(r.m, KDL::Vector(r.rx, r.ry, r.rz),
                                                    KDL::RotationalInertia(r.ixx, r.iyy, r.izz))));
  return c;
}

// τ from KDL for the first three joints; the remaining joints sit at `locked` with zero rates.
Vec3 kdl_torques(const KDL::Chain& chain, const Vec3& q, const Vec3& qd, const Vec3& qdd, const Eigen::VectorXd& locked) {
  const unsigned n = chain.getNrOfJoints();
  KDL::JntArray jq(n), jqd(n), jqdd(n), tau(n);
  for (unsigned i = 0; i < n; ++i) {
    jq(i) = i < 3 ? q[i] : locked[i - 3];
    jqd(i) = i < 3 ? qd[i] : 0.0;
    jqdd(i) = i < 3 ? qdd[i] : 0.0;
  }
  KDL::ChainIdSolver_RNE solver(chain, KDL::Vector(0, 0, -9.81));
  KDL::Wrenches f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
  EXPECT_GE(solver.CartToJnt(jq, jqd, jqdd, f_ext, tau), 0);
  return Vec3(tau(0), tau(1), tau(2));
}

void expect_agreement(const RobotModel& model, const KDL::Chain& chain, const Eigen::VectorXd& locked, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-kPi, kPi), rate(-3.0, 3.0), accel(-20.0, 20.0);
  for (int k = 0; k < 100; ++k) {
    const Vec3 q(angle(rng), angle(rng), angle(rng)), qd(rate(rng), rate(rng), rate(rng));
    const Vec3 qdd(accel(rng), accel(rng), accel(rng));
    const Vec3 ours = rnea<double>(model, q, qd, qdd);
    const Vec3 theirs = kdl_torques(chain, q, qd, qdd, locked);
    EXPECT_LE((ours - theirs).cwiseAbs().maxCoeff(), 1e-9 * theirs.cwiseAbs().maxCoeff())
        << model.name << " q = " << q.transpose() << "\n ours   " << ours.transpose() << "\n theirs " << theirs.transpose();
  }
}
}  // namespace

TEST(Kdl, Elbow3InverseDynamics) { expect_agreement(make_elbow3(), elbow3_chain(), Eigen::VectorXd(), 11); }

TEST(Kdl, Puma560InverseDynamicsWristAtZero) {
  expect_agreement(make_puma560(), puma560_chain(), Eigen::VectorXd::Zero(3), 12);
}

TEST(Kdl, Puma560InverseDynamicsWristLockedElsewhere) {
  for (const Vec3& wrist : {Vec3(0.0, kPi / 4, 0.0), Vec3(1.3, -0.8, 2.9), Vec3(-2.0, 1.6, -0.4)})
    expect_agreement(make_puma560(wrist), puma560_chain(), wrist, 13);
}

namespace {
// The UR5 in standard DH from UR's table (jobs/robots/ur5.urdf's comment): masses and centres of
// mass in DH frame i, the cylinder inertia estimates as principal moments along DH frame i.
KDL::Chain ur5_chain() {
  struct Row { double a, alpha, d, m, rx, ry, rz, ixx, iyy, izz; };
  const Row rows[6] = {
      {0, kPi / 2, 0.089159, 3.7, 0, -0.02561, 0.00193, 0.010267, 0.010267, 0.00666},
      {-0.425, 0, 0, 8.393, 0.2125, 0, 0.11336, 0.015107, 0.133886, 0.133886},
      {-0.39225, 0, 0, 2.275, 0.15, 0, 0.0265, 0.004095, 0.031217, 0.031217},
      {0, kPi / 2, 0.10915, 1.219, 0, -0.0018, 0.01634, 0.00256, 0.00256, 0.002194},
      {0, -kPi / 2, 0.09465, 1.219, 0, 0.0018, 0.01634, 0.00256, 0.00256, 0.002194},
      {0, 0, 0.0823, 0.1879, 0, 0, -0.001159, 0.0000847, 0.0000847, 0.0001321},
  };
  KDL::Chain c;
  for (const Row& r : rows)
    c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(r.a, r.alpha, r.d, 0.0),
                              KDL::RigidBodyInertia(r.m, KDL::Vector(r.rx, r.ry, r.rz),
                                                    KDL::RotationalInertia(r.ixx, r.iyy, r.izz))));
  return c;
}

// The ABB IRB 120 from the numbers of jobs/robots/abb_irb120.urdf's comment and of its sources
// (ABB's dimensions; ROS-Industrial's CAD inertials, full tensors about the centre of mass; the
// disc estimate for link 6): per joint a fixed segment to the joint's origin, then the rotating
// segment carrying the link (in the link frame).
KDL::Chain irb120_chain() {
  struct Row { double x, y, z, pitch, ax, ay, az, m, cx, cy, cz, ixx, iyy, izz, ixy, ixz, iyz; };
  const Row rows[6] = {
      {0, 0, 0, 0, 0, 0, 1, 3.067, 9.77e-05, -0.00012, 0.23841, 0.0142175, 0.0144041, 0.0104533, -1.28579e-05, -2.31364e-05, 1.93404e-05},
      {0, 0, 0.29, 0, 0, 1, 0, 3.909, 0.00078, -0.00212, 0.10124, 0.0603111, 0.041569, 0.0259548, 9.83431e-06, 5.72407e-05, -0.00050497},
      {0, 0, 0.27, 0, 0, 1, 0, 2.944, 0.02281, 0.00106, 0.05791, 0.00835606, 0.016713, 0.0126984, -8.01545e-05, 0.00142884, -0.000182227},
      {0, 0, 0.07, 0, 1, 0, 0, 1.328, 0.2247, 0.00015, 0.00041, 0.00284661, 0.00401346, 0.0052535, -2.12765e-05, -1.6435e-05, 1.31336e-05},
      {0.302, 0, 0, 0, 0, 1, 0, 0.546, -0.00109, 3.68e-05, 6.22e-05, 0.000404891, 0.000892825, 0.000815468, 1.61943e-06, 8.46805e-07, -1.51792e-08},
      {0.072, 0, 0, kPi / 2, 0, 0, 1, 0.137, 1.32e-06, -0.00017, -0.00706, 3.197e-05, 3.197e-05, 6.165e-05, 0, 0, 0},
  };
  KDL::Chain c;
  for (const Row& r : rows) {
    c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed), KDL::Frame(KDL::Rotation::RPY(0, r.pitch, 0), KDL::Vector(r.x, r.y, r.z))));
    c.addSegment(KDL::Segment(KDL::Joint("", KDL::Vector::Zero(), KDL::Vector(r.ax, r.ay, r.az), KDL::Joint::RotAxis),
                              KDL::Frame::Identity(),
                              KDL::RigidBodyInertia(r.m, KDL::Vector(r.cx, r.cy, r.cz),
                                                    KDL::RotationalInertia(r.ixx, r.iyy, r.izz, r.ixy, r.ixz, r.iyz))));
  }
  return c;
}

// A six-joint model against a KDL chain, every joint moving: 1e-9 relative on all six torques.
void expect_six_joint_agreement(const RobotModel& model, const KDL::Chain& chain, unsigned seed) {
  ASSERT_EQ(model.dof(), 6);
  ASSERT_EQ(chain.getNrOfJoints(), 6u);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-kPi, kPi), rate(-3.0, 3.0), accel(-20.0, 20.0);
  for (int k = 0; k < 100; ++k) {
    JointVec q(6), qd(6), qdd(6);
    KDL::JntArray jq(6), jqd(6), jqdd(6), tau(6);
    for (int i = 0; i < 6; ++i) {
      jq(i) = q[i] = angle(rng);
      jqd(i) = qd[i] = rate(rng);
      jqdd(i) = qdd[i] = accel(rng);
    }
    KDL::ChainIdSolver_RNE solver(chain, KDL::Vector(0, 0, -9.81));
    KDL::Wrenches f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
    ASSERT_GE(solver.CartToJnt(jq, jqd, jqdd, f_ext, tau), 0);
    const JointVec ours = rnea<double>(model, q, qd, qdd);
    JointVec theirs(6);
    for (int i = 0; i < 6; ++i) theirs[i] = tau(i);
    EXPECT_LE((ours - theirs).cwiseAbs().maxCoeff(), 1e-9 * theirs.cwiseAbs().maxCoeff())
        << model.name << " q = " << q.transpose() << "\n ours   " << ours.transpose() << "\n theirs " << theirs.transpose();
  }
}
}  // namespace

// The six-joint PUMA 560 against the same KDL chain, every joint moving: 1e-9 relative on all six
// torques (the preset regroups Corke's inertias without changing any torque, presets.cpp).
TEST(Kdl, Puma560SixJointInverseDynamics) { expect_six_joint_agreement(make_puma560_6dof(), puma560_chain(), 14); }

// The shipped industrial arms as loaded from their URDF files.
TEST(Kdl, Ur5UrdfInverseDynamics) { expect_six_joint_agreement(shipped::load_ur5(), ur5_chain(), 15); }
TEST(Kdl, Irb120UrdfInverseDynamics) { expect_six_joint_agreement(shipped::load_irb120(), irb120_chain(), 16); }
