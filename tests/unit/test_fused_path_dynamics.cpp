// The fused batched path kernel (PathGrid::compute, solvers/path/path_grid.hpp) against the RNEA
// path dynamics point by point.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <random>
#include <utility>
#include <vector>

#include "solvers/path/hermite_path.hpp"
#include "solvers/path/path_grid.hpp"
#include "solvers/robot/presets.hpp"
#include "tests/support/random_states.hpp"

using namespace robotour;
using robotour::test_support::both_presets;
using robotour::test_support::uniform_joints;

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
