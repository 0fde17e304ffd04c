// The free-path minimum-time reference (solvers/transfer/collocation/, docs/collocation.md)
// against closed forms, against the Hermite solver, and its forward check; forward dynamics itself
// is test_forward_dynamics.cpp's.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "solvers/robot/dynamics.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/transfer/collocation/collocation_solver.hpp"
#include "solvers/transfer/collocation/forward_check.hpp"
#include "solvers/transfer/transfer_solver.hpp"
#include "tests/support/cli_run.hpp"

namespace robotour {
namespace {

// A one-joint arm. RobotModel has at least three joints, so the arm has three coaxial joints about
// the vertical at the origin, each link's mass on the axis (gravity has no torque): M is constant,
// there are no Coriolis terms, and links 1 and 2 carry a millionth of link 0's inertia (and ten
// millionths of its torque bound). By the angular momentum L about the axis (dL/dt = τ_0, L = 0 at both ends, ∫L dt = I·D with
// I = M_00 the whole arm's inertia when links 1 and 2 end where they started), the waist moves as a
// double integrator I·θ̈ = τ, |τ| ≤ τ_b, |θ̇| ≤ v_b; links 1 and 2 could bend that only by their
// share of the momentum (~1e-6). Its minimum time over a distance D from rest to rest
// (Pontryagin): full torque forward, coast at v_b if it is reached, full torque back. With
// t_1 = v_b·I/τ_b the time to reach v_b and D_1 = v_b·t_1 the distance of accelerating to v_b and
// braking again,
//   D ≤ D_1: bang-bang, T = 2·sqrt(D·I/τ_b) (the switch at T/2);
//   D > D_1: bang-coast-bang, T = D/v_b + t_1 (switches at t_1 and T − t_1).
struct OneJointArm {
  RobotModel model;
  JointVec qa;
  double inertia, torque, speed;
};

OneJointArm one_joint_arm() {
  constexpr double kLinkInertia = 0.5, kTorque = 10.0, kSpeed = 2.0, kMinorShare = 1e-6;
  const char* const kNames[3] = {"waist", "minor1", "minor2"};
  RobotModel m = RobotModel::with_dof(3);
  m.name = "one_joint";
  for (int k = 0; k < 3; ++k) {
    const double share = k == 0 ? 1.0 : kMinorShare;
    m.joints[k].name = kNames[k];
    m.joints[k].axis = Vec3::UnitZ();
    m.joints[k].link.mass = share;
    m.joints[k].link.inertia = Vec3(0.5, 0.5, 1.0).asDiagonal() * (kLinkInertia * share);
    // Holding links 1 and 2 on link 0 takes (I_1 + I_2)·θ̈ ≈ 2·share·τ_b at joint 1: ten times the
    // share leaves them free to follow.
    m.torque_limits[k] = kTorque * (k == 0 ? 1.0 : 10.0 * kMinorShare);
    m.velocity_limits[k] = kSpeed;
  }
  m.tip = Vec3(0.5, 0.0, 0.0);
  m.validate();
  OneJointArm a{m, joint_values({0.0, 0.0, 0.0}), 0.0, kTorque, kSpeed};
  a.inertia = mass_matrix(m, a.qa)(0, 0);
  return a;
}

double one_joint_minimum_time(const OneJointArm& a, double distance) {
  const double t1 = a.speed * a.inertia / a.torque;
  const double d1 = a.speed * t1;
  return distance <= d1 ? 2.0 * std::sqrt(distance * a.inertia / a.torque) : distance / a.speed + t1;
}

CollocationResult solve_reference(const RobotModel& model, const std::vector<PlaneObstacle>& planes, const JointVec& qa,
                                  const JointVec& qb, TransferResult* hermite = nullptr) {
  TransferSolver solver(model, planes, TransferSettings{});
  const TransferResult r = solver.solve(qa, qb);
  EXPECT_TRUE(is_feasible(r.status));
  if (hermite) *hermite = r;
  const HermitePath path(qa, qb, r.slopes);
  const CollocationSettings settings;
  const PathGeometry geometry(model, planes);
  return solve_collocation(model, geometry, warm_start_from_profile(model, path, solver.verify(qa, qb, r.slopes),
                                                                    settings.intervals),
                           settings);
}

void expect_closed_form(double distance_over_d1) {
  const OneJointArm a = one_joint_arm();
  const double t1 = a.speed * a.inertia / a.torque;
  const double distance = distance_over_d1 * a.speed * t1;
  JointVec qb = a.qa;
  qb[0] += distance;
  const CollocationResult c = solve_reference(a.model, {}, a.qa, qb);
  const double exact = one_joint_minimum_time(a, distance);
  EXPECT_TRUE(c.converged) << c.status;
  EXPECT_NEAR(c.time, exact, 1e-4 * exact) << "D/D1 = " << distance_over_d1 << ", " << c.status << " after "
                                            << c.iterations << " iterations from " << c.warm_start_time;
  EXPECT_TRUE(c.check.passed) << "end error " << c.check.end_position_error << " rad, " << c.check.end_velocity_error
                              << " rad/s, velocity ratio " << c.check.max_velocity_ratio;
  EXPECT_LE(c.time, c.warm_start_time);
}

// D = D_1/2: bang-bang, the switch at T/2, a knot of the default 40 intervals.
TEST(Collocation, OneJointBangBangClosedForm) { expect_closed_form(0.5); }

// D = 3·D_1: T = 4·t_1, the switches at T/4 and 3T/4, knots of the default 40 intervals.
TEST(Collocation, OneJointBangCoastBangClosedForm) { expect_closed_form(3.0); }

// Free paths include every Hermite path (up to the knots' discretisation), so the reference is
// at most the Hermite time (here the uncertified path's pair of docs/transfer.md), and passes its
// check.
TEST(Collocation, ElbowPairBeatsHermiteAndPassesCheck) {
  const RobotModel m = make_elbow3();
  const JointVec qa = joint_values({0.1, -0.4, 0.9}), qb = joint_values({0.9, 0.3, -0.2});
  TransferResult hermite;
  const CollocationResult c = solve_reference(m, {}, qa, qb, &hermite);
  EXPECT_TRUE(c.converged) << c.status;
  EXPECT_LE(c.time, hermite.time);
  EXPECT_TRUE(c.check.passed) << "end error " << c.check.end_position_error << " rad, " << c.check.end_velocity_error
                              << " rad/s, velocity ratio " << c.check.max_velocity_ratio;
}

// Both forms of `robotour transfer --method collocation --json`: the job form on a pair of the
// work plane of jobs/task25.yaml (planes at the knots), the preset form without obstacles.
void expect_reference_json(const std::string& args) {
  const test_support::CliRun run = test_support::run_robotour("transfer " + args + " --method collocation --json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json j = nlohmann::json::parse(run.output);
  const nlohmann::json& c = j.at("collocation");
  EXPECT_EQ(c.at("hermite_time").get<double>(), j.at("time").get<double>());
  EXPECT_LE(c.at("time").get<double>(), j.at("time").get<double>());
  EXPECT_GT(c.at("time").get<double>(), 0.9 * j.at("time").get<double>());  // a gap of percents, not more
  EXPECT_TRUE(c.at("check").at("passed").get<bool>()) << c.dump(2);
  EXPECT_GT(c.at("solve_seconds").get<double>(), 0.0);
  EXPECT_EQ(c.at("intervals").get<int>(), CollocationSettings{}.intervals);
}

TEST(CollocationCli, JobForm) { expect_reference_json(std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/task25.yaml --from 1 --to 2"); }

TEST(CollocationCli, PresetForm) { expect_reference_json("--robot elbow3 --qa 0.3,0.2,0.5 --qb -0.4,0.6,-0.3"); }

TEST(CollocationCli, BadKnotsAndMethodAreInputErrors) {
  const std::string pair = "transfer --robot elbow3 --qa 0.3,0.2,0.5 --qb -0.4,0.6,-0.3 --method ";
  const test_support::CliRun knots = test_support::run_robotour(pair + "collocation --knots 1");
  EXPECT_EQ(knots.exit_code, 2) << knots.output;
  EXPECT_NE(knots.output.find("--knots"), std::string::npos) << knots.output;
  const test_support::CliRun method = test_support::run_robotour(pair + "shooting");
  EXPECT_EQ(method.exit_code, 2) << method.output;
}

}  // namespace
}  // namespace robotour
