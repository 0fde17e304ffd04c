// Rigid-body dynamics of both presets: published PUMA 560 gravity loads, the structure of
// M(q), C(q, q̇) q̇ and g(q), AutoDiff derivatives, friction and payload.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/AutoDiff>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <random>
#include <vector>

#include "solvers/path/hermite_path.hpp"
#include "solvers/path/path_grid.hpp"
#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/lane_math.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/presets.hpp"

using namespace robotour;

// The joint count of the 3-joint arms (elbow3, puma560) used here.
constexpr int kArmDof = 3;

namespace {
constexpr double kPi = std::numbers::pi;

Vec3 uniform3(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  return Vec3(u(rng), u(rng), u(rng));
}

std::vector<RobotModel> both_presets() { return {make_elbow3(), make_puma560(Vec3(0.3, -0.7, 1.1))}; }

JointVec uniform_joints(std::mt19937& rng, int dof, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  JointVec q(dof);
  for (double& v : q) v = u(rng);
  return q;
}
}  // namespace

// Robotics Toolbox `gravload` with all six links (docs/robots.md); q4..q6 enter through the locked wrist.
TEST(Puma560, PublishedGravityAtZero) {
  const Vec3 g = gravity_torques(make_puma560(Vec3::Zero()), Vec3::Zero());
  EXPECT_NEAR(g[0], 0.0, 1e-3);
  EXPECT_NEAR(g[1], 37.4837, 1e-3);
  EXPECT_NEAR(g[2], 0.2489, 1e-3);
}

TEST(Puma560, PublishedGravityAtNominal) {
  const Vec3 g = gravity_torques(make_puma560(Vec3(0.0, kPi / 4, 0.0)), Vec3(0.0, kPi / 4, kPi));
  EXPECT_NEAR(g[0], 0.0, 1e-3);
  EXPECT_NEAR(g[1], 31.6399, 1e-3);
  EXPECT_NEAR(g[2], 6.0351, 1e-3);
}

// The six-joint PUMA 560 against the same published gravload values, all six joints (qz and qn).
TEST(Puma560SixJoints, PublishedGravityAtZeroAndNominal) {
  const RobotModel m = make_puma560_6dof();
  ASSERT_EQ(m.dof(), 6);
  const JointVec qz = JointVec::Zero(6), qn = joint_values({0.0, kPi / 4, kPi, 0.0, kPi / 4, 0.0});
  const JointVec at_zero = joint_values({0.0, 37.4837, 0.2489, 0.0, 0.0, 0.0});
  const JointVec at_nominal = joint_values({0.0, 31.6399, 6.0351, 0.0, 0.0283, 0.0});
  const JointVec gz = gravity_torques(m, qz), gn = gravity_torques(m, qn);
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(gz[j], at_zero[j], 1e-4) << "qz joint " << j + 1;  // published to 4 decimals
    EXPECT_NEAR(gn[j], at_nominal[j], 1e-4) << "qn joint " << j + 1;
  }
  // The locked-wrist model is the same arm: its three torques equal the moving arm's.
  const JointVec locked = gravity_torques(make_puma560(Vec3(0.0, kPi / 4, 0.0)), Vec3(0.0, kPi / 4, kPi));
  EXPECT_LT((locked - gn.head(3)).norm(), 1e-12);
}

TEST(Puma560SixJoints, TipIsTheWristCentreOfTheLockedModel) {
  std::mt19937 rng(17);
  for (int k = 0; k < 20; ++k) {
    const JointVec q = uniform_joints(rng, 6, -3.0, 3.0);
    const Vec3 wrist(q[3], q[4], q[5]);
    EXPECT_LT((tip_position(make_puma560_6dof(), q) - tip_position(make_puma560(wrist), q.head(3))).norm(), 1e-12);
  }
}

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

TEST(Puma560, TipIsTheWristCentre) {
  // Standard-DH wrist centre in closed form; at q = 0 Corke's fkine gives (0.4521, −0.15005, 0.4318).
  EXPECT_LT((tip_position(make_puma560(), Vec3::Zero()) - Vec3(0.4521, -0.15005, 0.4318)).norm(), 1e-12);
  std::mt19937 rng(7);
  const double a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318;
  for (int k = 0; k < 50; ++k) {
    const Vec3 q = uniform3(rng, -3.0, 3.0);
    const Vec3 tip = tip_position(make_puma560(uniform3(rng, -3.0, 3.0)), q);
    const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
    const double r = a2 * std::cos(q[1]) + a3 * std::cos(q[1] + q[2]) - d4 * std::sin(q[1] + q[2]);
    const double z = a2 * std::sin(q[1]) + a3 * std::sin(q[1] + q[2]) + d4 * std::cos(q[1] + q[2]);
    const Vec3 expect(c1 * r + s1 * d3, s1 * r - c1 * d3, z);
    EXPECT_LT((tip - expect).norm(), 1e-12) << "q = " << q.transpose();
  }
}

TEST(Presets, ValidAndListed) {
  for (const std::string& name : preset_names()) EXPECT_NO_THROW(make_preset(name).validate()) << name;
  EXPECT_THROW(make_preset("no-such-robot"), ModelError);
  EXPECT_EQ(make_preset("puma560").fingerprint(), make_puma560().fingerprint());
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

// The lane sincos of the fused kernel against libm: every quadrant, both signs, multiples of π/2,
// tiny and large arguments, and the libm fallback beyond the reduction range (inf and NaN too).
TEST(LaneMath, SincosMatchesLibm) {
  std::mt19937 rng(8);
  std::vector<double> xs = {0.0, -0.0, 1e-300, -1e-20, kPi / 4, -kPi / 4, kPi / 2, kPi, 3 * kPi / 2, 2 * kPi,
                            99999.9, -99999.9, 1e5 + 1.0, 1e12, -3e7, INFINITY, -INFINITY, NAN};
  for (int k = -40; k <= 40; ++k) xs.push_back(k * kPi / 4 * (1.0 + 1e-15));
  std::uniform_real_distribution<double> wide(-400.0, 400.0), narrow(-4.0, 4.0);
  for (int k = 0; k < 20000; ++k) xs.push_back(k % 2 ? wide(rng) : narrow(rng));
  while (xs.size() % lanes::kLanes) xs.push_back(0.5);
  std::vector<double> s(xs.size()), c(xs.size());
  lanes::sincos_array(xs.data(), s.data(), c.data(), static_cast<int>(xs.size()));
  double worst = 0.0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double x = xs[i];
    if (!std::isfinite(x)) {
      EXPECT_TRUE(std::isnan(s[i]) && std::isnan(c[i])) << x;
      continue;
    }
    // Error in units of 2^-53 (the rounding of a value of size 1), so values near zero count too.
    worst = std::max({worst, std::abs(s[i] - std::sin(x)) * 0x1p53, std::abs(c[i] - std::cos(x)) * 0x1p53});
    EXPECT_LE(std::abs(s[i] - std::sin(x)), 0x1p-51) << x;
    EXPECT_LE(std::abs(c[i] - std::cos(x)), 0x1p-51) << x;
  }
  EXPECT_LT(worst, 4.0);
}

// PathGrid::compute (fused batched kernel) against compute_reference (RNEA path_dynamics point
// by point): m, c, g, v and q' at every node to 1e-12 relative, on both presets, with payload and
// friction, many random paths and grid sizes that leave every padding remainder.
TEST(FusedPathDynamics, MatchesReferenceRnea) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<RobotModel> models;
  std::vector<RobotModel> presets = both_presets();
  presets.push_back(make_puma560_6dof());
  for (RobotModel m : presets) {
    models.push_back(m);
    m.add_payload(2.5);
    m.viscous = JointVec::LinSpaced(m.dof(), 0.5, 0.3);
    m.coulomb = JointVec::LinSpaced(m.dof(), 1.0, 0.5);
    models.push_back(m);
  }
  RobotModel skewed = make_elbow3();  // a chain with oblique axes and a rotated, off-axis joint frame
  skewed.joints[1].axis = Vec3(0.3, -0.8, 0.52).normalized();
  skewed.joints[2].rotation = Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  skewed.joints[2].origin = Vec3(0.8, 0.1, -0.05);
  skewed.gravity = Vec3(0.5, -1.0, -9.7);
  models.push_back(skewed);
  PathGrid fused, reference;
  double worst = 0.0;
  for (const RobotModel& model : models) {
    for (int trial = 0; trial < 40; ++trial) {
      const int dof = model.dof();
      const JointVec qa = uniform_joints(rng, dof, -3, 3), qb = uniform_joints(rng, dof, -3, 3);
      Slopes s(2 * dof);
      for (double& v : s) v = 4.0 * u(rng);
      if (trial % 5 == 0) s.setZero();  // q' = 0 at both ends: exact zeros must stay zeros
      const HermitePath path(qa, qb, s);
      const int n = 1 + trial * 7 % 103;
      fused.compute(model, path, n);
      reference.compute_reference(model, path, n);
      ASSERT_EQ(fused.intervals(), n);
      for (int k = 0; k <= n; ++k) {
        const PathPoint &f = fused[k], &r = reference[k];
        EXPECT_EQ(f.dq, r.dq);
        EXPECT_EQ(f.v, r.v);
        for (const auto& [a, b] : {std::pair{f.m, r.m}, {f.c, r.c}, {f.g, r.g}}) {
          const double err = (a - b).norm(), scale = b.norm();
          EXPECT_LE(err, 1e-12 * scale) << model.name << " trial " << trial << " node " << k;
          if (scale > 0.0) worst = std::max(worst, err / scale);
        }
      }
    }
  }
  std::printf("worst relative difference fused vs reference: %.3g\n", worst);
}
