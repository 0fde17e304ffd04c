// The flange constraint of a tool with length (docs/six_axis.md, "A tool with length"): with robot.tool the model's tip is the
// tool tip and the flange behind it is a guarded point, and one plane check (PathGeometry) keeps
// both out — in the end-point check, the certified path check, the optimisers' sampled constraint
// rows (values and exact gradients) and so in the transfer solver's results.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solvers/path/hermite_path.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/transfer/path_geometry.hpp"
#include "solvers/transfer/sampled_constraints.hpp"
#include "solvers/transfer/transfer_solver.hpp"

using namespace robotour;

namespace {

constexpr double kToolLength = 0.15;  // m, a drill's length

// The six-axis PUMA with a tool along the flange z axis, as engine/pipeline/job_plan.cpp builds it.
RobotModel puma_with_tool() {
  RobotModel m = make_puma560_6dof();
  m.guarded_points.push_back(m.tip);
  m.tip += Vec3(0, 0, kToolLength);
  return m;
}

// The flange's world position computed independently: the tool-less model's own tip.
Vec3 flange_position(const JointVec& q) { return tip_position(make_puma560_6dof(), q); }

const JointVec kQ = joint_values({0.3, -0.6, 0.4, 0.2, 0.9, -0.5});

// A motion qa → qb of one arm joint (the wrist centre, which is the flange of puma560_6dof,
// moves on an arc about that joint's axis) and a plane through that arc: both ends of the flange lie half its
// sagitta on the free side, the straight joint line's flange mid-path half a sagitta beyond. The
// wrist is chosen (from a grid) to point the tool away from the plane, so the tool tip stays
// clear of it by about the tool's length.
struct ArcSetup {
  JointVec qa, qb;
  PlaneObstacle plane;
};

// The plane through the flange's arc for the motion of joint `joint` by 0.8 rad from q.
PlaneObstacle arc_plane(const JointVec& qa, const JointVec& qb, double& sagitta) {
  const Vec3 fa = flange_position(qa), fb = flange_position(qb), fm = flange_position(0.5 * (qa + qb));
  const Vec3 chord = (fb - fa).normalized();
  Vec3 bulge = fm - 0.5 * (fa + fb);
  bulge -= bulge.dot(chord) * chord;
  sagitta = bulge.norm();
  const Vec3 n = bulge / sagitta;
  return PlaneObstacle{fa + 0.5 * sagitta * n, n, 0.0};
}

ArcSetup flange_arc_setup() {
  // The search: which joint of the arm moves, from which elbow angle, and the wrist (q4, q5)
  // within the limits whose tool axis at mid-path is most opposite to the plane normal.
  const RobotModel m = puma_with_tool();
  ArcSetup best_setup;
  double best = 2.0, best_sagitta = 0.0;
  for (int joint = 0; joint < 3; ++joint)
    for (double elbow : {-0.4, -1.2, -2.0}) {
      const JointVec qa = joint_values({0.3, -0.2, elbow, 0, 0, 0});
      JointVec qb = qa;
      qb[joint] += 0.8;
      double sagitta = 0;
      const PlaneObstacle plane = arc_plane(qa, qb, sagitta);
      const JointVec mid = 0.5 * (qa + qb);
      for (double q4 = -1.9; q4 <= 2.9; q4 += 0.1)
        for (double q5 = -1.7; q5 <= 1.7; q5 += 0.1) {
          JointVec q = mid;
          q[3] = q4;
          q[4] = q5;
          const double along = plane.normal.dot((tip_position(m, q) - flange_position(q)) / kToolLength);
          if (along < best) {
            best = along;
            best_sagitta = sagitta;
            best_setup = {qa, qb, plane};
            best_setup.qa[3] = best_setup.qb[3] = q4;
            best_setup.qa[4] = best_setup.qb[4] = q5;
          }
        }
    }
  // cos 26°: with the tool at most 26° + 23° (half the motion) off −n the tip stays ~0.1 m lower
  // than the flange, far more than the half sagitta by which the flange crosses.
  EXPECT_LT(best, -0.89) << "no wrist points the tool away from the plane";
  EXPECT_GT(best_sagitta, 0.01);
  return best_setup;
}

}  // namespace

TEST(ToolFlange, ThePlaneValueIsTheWorseOfTipAndFlange) {
  const RobotModel m = puma_with_tool();
  const Vec3 tip = tip_position(m, kQ), flange = flange_position(kQ);
  EXPECT_NEAR((tip - flange).norm(), kToolLength, 1e-12);
  const PathGeometry geometry(m, {});
  ASSERT_EQ(geometry.guarded_count(), 2);
  // A plane between the flange and the tip, its forbidden side towards the flange.
  const Vec3 n = (flange - tip).normalized();
  const PlaneObstacle between{0.5 * (tip + flange), n, 0.0};
  EXPECT_NEAR(geometry.point_plane_value(between, kQ, 0.0, 0), -0.5 * kToolLength, 1e-12);
  EXPECT_NEAR(geometry.point_plane_value(between, kQ, 0.0, 1), 0.5 * kToolLength, 1e-12);
  EXPECT_NEAR(geometry.plane_value(between, kQ, 0.0), 0.5 * kToolLength, 1e-12);
  EXPECT_DOUBLE_EQ(geometry.point_plane_value(PlaneObstacle{flange, n, 0.01}, kQ, 0.5, 1), 0.01);  // the clearance band
  // The same plane without the guarded flange: the tip alone is on the free side.
  RobotModel tip_only = m;
  tip_only.guarded_points.clear();
  const PathGeometry tip_geometry(tip_only, {between});
  EXPECT_LT(tip_geometry.endpoint_violation(kQ, kQ, nullptr), 0.0);
  std::string why;
  const PathGeometry both(m, {between});
  EXPECT_NEAR(both.endpoint_violation(kQ, kQ, &why), 0.5 * kToolLength, 1e-12);
  EXPECT_NE(why.find("tip or flange"), std::string::npos) << why;
  // On the plane: the tip touches it, the flange does not.
  const PlaneObstacle at_tip{tip, -n, 0.0};
  EXPECT_TRUE(both.touches(at_tip, kQ, 0));
  EXPECT_FALSE(both.touches(at_tip, kQ, 1));
}

TEST(ToolFlange, TheCertifiedCheckCatchesAFlangeCrossingMidPath) {
  const ArcSetup arc = flange_arc_setup();
  const RobotModel m = puma_with_tool();
  const HermitePath path(arc.qa, arc.qb, Slopes::Zero(12));
  const PathGeometry geometry(m, {arc.plane});
  ASSERT_LT(geometry.plane_value(arc.plane, arc.qa, 0.0), -1e-3);  // both ends are free
  ASSERT_LT(geometry.plane_value(arc.plane, arc.qb, 0.0), -1e-3);
  std::string why;
  EXPECT_GT(geometry.certified_violation(path, 500, &why), 1e-3);
  EXPECT_NE(why.find("(tip or flange) crosses obstacle plane 1"), std::string::npos) << why;
  RobotModel tip_only = m;
  tip_only.guarded_points.clear();
  // The tool tip alone stays clear of it, so only the flange check rejects the path.
  EXPECT_LT(PathGeometry(tip_only, {arc.plane}).certified_violation(path, 500, nullptr), -1e-3);
}

TEST(ToolFlange, SampledConstraintRowsHaveExactGradientsForEveryGuardedPoint) {
  const RobotModel m = puma_with_tool();
  const Vec3 tip = tip_position(m, kQ);
  const PlaneObstacle plane{tip, Vec3(0.2, -0.3, 0.9).normalized(), 0.02};
  const PathGeometry geometry(m, {plane});
  constexpr int kSamples = 5;
  SampledConstraints rows(m, geometry, kSamples);
  const JointVec qb = kQ + joint_values({0.2, 0.1, -0.3, 0.4, -0.2, 0.5});
  rows.set_endpoints(kQ, qb);
  const int dof = m.dof();
  ASSERT_EQ(rows.count(), kSamples * dof + 2 * (kSamples + 2));  // joints, then tip and flange blocks
  const Slopes u = slope_values({0.1, -0.2, 0.3, 0.05, -0.1, 0.2, -0.3, 0.1, 0.2, -0.1, 0.05, 0.15});
  std::vector<double> g(rows.count()), jac(rows.jacobian_nonzeros());
  rows.evaluate(u, g.data());
  rows.jacobian(u, jac.data());
  // The flange block's sample rows are the flange's plane values along the path.
  const HermitePath path(kQ, qb, u);
  const int flange_block = kSamples * dof + (kSamples + 2);
  for (int i = 0; i < kSamples; ++i) {
    const double s = static_cast<double>(i + 1) / (kSamples + 1);
    const double expected = plane.normal.dot(flange_position(path.position(s)) - plane.point) + 4 * 0.02 * s * (1 - s);
    EXPECT_NEAR(g[flange_block + i], expected, 1e-12) << "sample " << i;
  }
  // Central differences of every row against the analytic Jacobian.
  std::vector<std::vector<double>> dense(rows.count(), std::vector<double>(2 * dof, 0.0));
  for (int e = 0; e < rows.jacobian_nonzeros(); ++e) dense[rows.jacobian_rows()[e]][rows.jacobian_cols()[e]] += jac[e];
  constexpr double h = 1e-6;
  for (int c = 0; c < 2 * dof; ++c) {
    Slopes up = u, down = u;
    up[c] += h;
    down[c] -= h;
    std::vector<double> gp(rows.count()), gm(rows.count());
    rows.evaluate(up, gp.data());
    rows.evaluate(down, gm.data());
    for (int r = 0; r < rows.count(); ++r)
      EXPECT_NEAR(dense[r][c], (gp[r] - gm[r]) / (2 * h), 1e-7) << "row " << r << " column " << c;
  }
  // The tip touches the plane at qa, the flange does not: only the tip block has the qa slope row.
  EXPECT_EQ(rows.upper()[kSamples * dof + kSamples], 0.0);
  EXPECT_GE(rows.upper()[flange_block + kSamples], SampledConstraints::kNoBound);
}

TEST(ToolFlange, TransfersKeepTheFlangeOutOfThePlane) {
  // The straight joint line of the arc setup swings the flange through the plane: the solver
  // must bend the path, and its result keeps tip and flange out at every point of it.
  const ArcSetup arc = flange_arc_setup();
  const RobotModel m = puma_with_tool();
  TransferSettings settings;
  settings.grid = 30;
  settings.starts = 3;
  TransferSolver solver(m, {arc.plane}, settings);
  const TransferResult r = solver.solve(arc.qa, arc.qb);
  ASSERT_TRUE(is_feasible(r.status)) << r.message;
  EXPECT_GT(r.slopes.norm(), 0.0) << "the straight line crosses: the reported path cannot be it";
  const HermitePath path(arc.qa, arc.qb, r.slopes);
  const Vec3& n = arc.plane.normal;
  double worst_flange = -1, worst_tip = -1;
  for (int k = 0; k <= 4000; ++k) {
    const JointVec q = path.position(k / 4000.0);
    worst_flange = std::max(worst_flange, n.dot(flange_position(q) - arc.plane.point));
    worst_tip = std::max(worst_tip, n.dot(tip_position(m, q) - arc.plane.point));
  }
  EXPECT_LE(worst_flange, PathGeometry::kTolerance);
  EXPECT_LE(worst_tip, PathGeometry::kTolerance);
}
