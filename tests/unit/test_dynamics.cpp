// Rigid-body dynamics of both presets: the structure of M(q), C(q, q̇) q̇ and g(q), AutoDiff
// derivatives, friction and payload. The published PUMA 560 values are test_puma560.cpp's, the
// fused path kernel test_fused_path_dynamics.cpp's and its sincos test_lane_math.cpp's.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <random>
#include <unsupported/Eigen/AutoDiff>

#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/presets.hpp"
#include "tests/support/random_states.hpp"

using namespace robotour;
using robotour::test_support::both_presets;
using robotour::test_support::uniform3;
using robotour::test_support::uniform_joints;

// The joint count of the 3-joint arms (elbow3, puma560) used here.
constexpr int kArmDof = 3;

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

TEST(Dynamics, SixJointMassMatrixSymmetricPositiveDefiniteAndReassembled) {
  std::mt19937 rng(21);
  const RobotModel m = make_puma560_6dof();
  for (int k = 0; k < 20; ++k) {
    const JointVec q = uniform_joints(rng, 6, -kPi, kPi), qd = uniform_joints(rng, 6, -3, 3);
    const JointVec qdd = uniform_joints(rng, 6, -10, 10);
    const JointMat mm = mass_matrix(m, q);
    ASSERT_EQ(mm.rows(), 6);
    EXPECT_LT((mm - mm.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Eigen::MatrixXd(mm)).eigenvalues().minCoeff(), 0.0);
    const JointVec tau = rnea<double>(m, q, qd, qdd);
    const JointVec parts = mm * qdd + coriolis_torques(m, q, qd) + gravity_torques(m, q);
    EXPECT_LT((tau - parts).norm(), 1e-10 * (1.0 + tau.norm()));
  }
}

TEST(Dynamics, MassMatrixSymmetricPositiveDefinite) {
  std::mt19937 rng(1);
  for (const RobotModel& m : both_presets()) {
    for (int k = 0; k < 100; ++k) {
      const Mat3 M = mass_matrix(m, uniform3(rng, -kPi, kPi));
      EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12) << m.name;
      const Vec3 ev = Eigen::SelfAdjointEigenSolver<Mat3>(M, Eigen::EigenvaluesOnly).eigenvalues();
      EXPECT_GT(ev.minCoeff(), 1e-6) << m.name;
    }
  }
}

TEST(Dynamics, ReassembledTermsEqualRnea) {
  std::mt19937 rng(2);
  for (const RobotModel& m : both_presets()) {
    for (int k = 0; k < 100; ++k) {
      const Vec3 q = uniform3(rng, -kPi, kPi), qd = uniform3(rng, -3, 3), qdd = uniform3(rng, -10, 10);
      const Vec3 tau = rnea<double>(m, q, qd, qdd);
      const Vec3 parts = mass_matrix(m, q) * qdd + coriolis_torques(m, q, qd) + gravity_torques(m, q);
      EXPECT_LT((tau - parts).norm(), 1e-10 * (1.0 + tau.norm())) << m.name;
    }
  }
}

TEST(Dynamics, CoriolisIsQuadraticInVelocity) {
  std::mt19937 rng(3);
  for (const RobotModel& m : both_presets()) {
    const Vec3 q = uniform3(rng, -kPi, kPi), qd = uniform3(rng, -3, 3);
    const Vec3 c = coriolis_torques(m, q, qd);
    EXPECT_LT((coriolis_torques(m, q, 2.5 * qd) - 6.25 * c).norm(), 1e-10 * (1.0 + c.norm())) << m.name;
    EXPECT_LT((coriolis_torques(m, q, -qd) - c).norm(), 1e-10 * (1.0 + c.norm())) << m.name;
  }
}

// d τ / d q and d τ / d q̇ by forward-mode AutoDiff through the templated RNEA, against central
// differences of the double version.
TEST(Dynamics, AutoDiffMatchesFiniteDifferences) {
  using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
  std::mt19937 rng(4);
  for (RobotModel m : both_presets()) {
    m.viscous = Vec3(0.4, 0.3, 0.2);  // smooth friction must differentiate too
    for (int k = 0; k < 20; ++k) {
      const Vec3 q = uniform3(rng, -kPi, kPi), qd = uniform3(rng, -3, 3), qdd = uniform3(rng, -10, 10);
      Vec3T<Ad> q_ad, qd_ad, qdd_ad;
      for (int i = 0; i < kArmDof; ++i) {
        q_ad[i] = Ad(q[i], 6, i);
        qd_ad[i] = Ad(qd[i], 6, kArmDof + i);
        qdd_ad[i] = Ad(qdd[i]);
      }
      const Vec3T<Ad> tau_ad = inverse_dynamics<Ad>(m, q_ad, qd_ad, qdd_ad);
      const Vec3 tau = inverse_dynamics<double>(m, q, qd, qdd);
      const double h = 1e-6;
      for (int v = 0; v < 2 * kArmDof; ++v) {
        Vec3 qp = q, qm = q, qdp = qd, qdm = qd;
        if (v < kArmDof) { qp[v] += h; qm[v] -= h; } else { qdp[v - kArmDof] += h; qdm[v - kArmDof] -= h; }
        const Vec3 fd = (inverse_dynamics<double>(m, qp, qdp, qdd) - inverse_dynamics<double>(m, qm, qdm, qdd)) / (2 * h);
        for (int i = 0; i < kArmDof; ++i) {
          EXPECT_NEAR(tau_ad[i].value(), tau[i], 1e-12 * (1.0 + std::abs(tau[i])));
          EXPECT_NEAR(tau_ad[i].derivatives()[v], fd[i], 1e-6 * (1.0 + std::abs(fd[i]))) << m.name << " var " << v;
        }
      }
    }
  }
}

TEST(Dynamics, FrictionSignsAndSize) {
  RobotModel m = make_elbow3();
  m.viscous = Vec3(1.0, 2.0, 3.0);
  m.coulomb = Vec3(0.5, 0.6, 0.7);
  const Vec3 qd(0.2, -0.3, 0.0);
  const Vec3 f = friction_torques<double>(m, qd);
  EXPECT_DOUBLE_EQ(f[0], 1.0 * 0.2 + 0.5);     // moving forward: friction opposes, motor adds
  EXPECT_DOUBLE_EQ(f[1], 2.0 * -0.3 - 0.6);    // moving backward: negative
  EXPECT_DOUBLE_EQ(f[2], 0.0);                 // at rest: no Coulomb torque is assumed
  const Vec3 q(0.1, 0.2, 0.3), qdd(1.0, -1.0, 0.5);
  EXPECT_LT((inverse_dynamics<double>(m, q, qd, qdd) - rnea<double>(m, q, qd, qdd) - f).norm(), 1e-12);
  EXPECT_TRUE(m.has_friction());
  EXPECT_FALSE(make_elbow3().has_friction());
}

TEST(Dynamics, PayloadAddsWeightTimesLever) {
  // elbow3 stretched horizontally: the tip is 1.6 m from the shoulder axis, 0.8 m from the elbow's.
  RobotModel m = make_elbow3();
  const Vec3 before = gravity_torques(m, Vec3::Zero());
  m.add_payload(1.5);
  const Vec3 delta = gravity_torques(m, Vec3::Zero()) - before;
  EXPECT_NEAR(delta[0], 0.0, 1e-12);
  EXPECT_NEAR(delta[1], 1.5 * 9.81 * 1.6, 1e-10);
  EXPECT_NEAR(delta[2], 1.5 * 9.81 * 0.8, 1e-10);
  EXPECT_DOUBLE_EQ(m.payload, 1.5);
  EXPECT_THROW(m.add_payload(-1.0), ModelError);
  // Anywhere, on either arm: the extra load is the weight mapped through the tip Jacobian.
  std::mt19937 rng(5);
  for (const RobotModel& base : both_presets()) {
    RobotModel loaded = base;
    loaded.add_payload(2.0);
    for (int k = 0; k < 20; ++k) {
      const Vec3 q = uniform3(rng, -kPi, kPi);
      RobotData data;
      const Vec3 expect = tip_jacobian(base, data, q).transpose() * (-2.0 * base.gravity);
      EXPECT_LT((gravity_torques(loaded, q) - gravity_torques(base, q) - expect).norm(), 1e-10) << base.name;
    }
  }
}

TEST(Dynamics, PathDynamicsWithFrictionReassemblesInverseDynamics) {
  std::mt19937 rng(6);
  for (RobotModel m : both_presets()) {
    m.viscous = Vec3(0.5, 0.4, 0.3);
    m.coulomb = Vec3(1.0, 2.0, 0.5);
    for (int k = 0; k < 50; ++k) {
      const Vec3 q = uniform3(rng, -kPi, kPi), dq = uniform3(rng, -1, 1), ddq = uniform3(rng, -2, 2);
      const double sd = 0.9, sdd = 0.4;  // ṡ > 0, so sign(q̇) = sign(q')
      const PathDynamicsPoint p = path_dynamics(m, q, dq, ddq);
      const Vec3 tau = inverse_dynamics<double>(m, q, dq * sd, ddq * sd * sd + dq * sdd);
      EXPECT_LT((p.m * sdd + p.c * sd * sd + p.v * sd + p.g - tau).norm(), 1e-10 * (1.0 + tau.norm())) << m.name;
    }
  }
}
