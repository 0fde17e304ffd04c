// A robot cell built from values (Obstacles::cell), used as a consumer uses it (the public header
// only): jobs/cell_ur5's obstacles and collision settings given in code time a transfer and a
// small matrix bit for bit as the same cell read from the job file, and values the job file
// refuses are refused in its words, naming the argument.
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "robotour/robotour.hpp"

namespace api = robotour::api;

namespace {

const std::string kCell = std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/cell_ur5";
const std::string kJob = kCell + "/cell_ur5.yaml";

// jobs/cell_ur5's obstacles: and collision: sections, as values.
api::Obstacles ur5_cell(const api::Robot& robot) {
  api::CollisionSettings collision;
  collision.self = true;
  collision.clearance_m = 0.005;
  const std::vector<api::Solid> solids = {
      api::Mesh{kCell + "/panel.stl", 1.0, Eigen::Vector3d(0.45, 0.0, -0.1), Eigen::Vector3d::Zero()},
      api::Box{Eigen::Vector3d(0.04, 0.7, 0.03), Eigen::Vector3d(0.45, 0.0, -0.085), Eigen::Vector3d::Zero()}};
  return api::Obstacles::cell(robot, {}, solids, collision);
}

// Two poses of the arm above the panel (rad).
Eigen::VectorXd pose(double pan) {
  Eigen::VectorXd q(6);
  q << pan, -1.2, 1.4, -1.8, -1.5708, 0.0;
  return q;
}

std::string message_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const api::Error& e) {
    EXPECT_EQ(e.code(), api::kBadInput);
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return {};
}

}  // namespace

TEST(ApiCell, TransfersEqualTheJobFilesBitForBit) {
  const api::Robot robot = api::Robot::from_job(kJob);
  const api::Obstacles ours = ur5_cell(robot), theirs = api::Obstacles::from_job(kJob);
  ASSERT_TRUE(ours.checks_collision());
  const api::Transfer a = api::solve_transfer(robot, pose(-0.3), pose(0.4), ours);
  const api::Transfer b = api::solve_transfer(robot, pose(-0.3), pose(0.4), theirs);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.straight_time, b.straight_time);
  EXPECT_EQ(a.slopes, b.slopes);
  EXPECT_EQ(a.via, b.via);

  api::MatrixOptions options;
  options.threads = 2;
  const std::vector<Eigen::VectorXd> q = {pose(-0.3), pose(0.1), pose(0.4)};
  const Eigen::MatrixXd ma = api::solve_matrix(robot, q, ours, {}, options).time;
  const Eigen::MatrixXd mb = api::solve_matrix(robot, q, theirs, {}, options).time;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(ma(i, j), mb(i, j)) << i << " -> " << j;
}

TEST(ApiCell, RefusesWhatAJobFileRefusesNamingTheArgument) {
  const api::Robot robot = api::Robot::from_job(kJob);
  EXPECT_EQ(message_of([&] { api::Obstacles::cell(robot, {}, {api::Sphere{-1.0}}); }),
            "robotour: error: argument: solids[0].radius: expected a number > 0, found -1");
  EXPECT_EQ(message_of([&] { api::Obstacles::cell(robot, {}, {api::Box{Eigen::Vector3d(0.1, 0.0, 0.1)}}); }),
            "robotour: error: argument: solids[0].size[1]: expected an edge length > 0 m, found 0");
  EXPECT_EQ(message_of([&] { api::Obstacles::cell(robot, {}, {api::Mesh{kCell + "/missing.stl"}}); }),
            "robotour: error: argument: solids[0].file: STL file not found: " + kCell + "/missing.stl");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message_of([&] { api::Obstacles::cell(robot, {}, {api::Sphere{0.1, Eigen::Vector3d(0, nan, 0)}}); }),
            "robotour: error: argument: solids[0].xyz[1]: expected a finite number, found nan");
  api::CollisionSettings far;
  far.clearance_m = 2.0;
  EXPECT_EQ(message_of([&] { api::Obstacles::cell(robot, {}, {}, far); }),
            "robotour: error: argument: collision.clearance_m: expected a clearance <= 1 m (a larger one is a unit "
            "mistake), found 2");
  api::CollisionSettings unknown;
  unknown.allow = {{"link2", "gripper"}};
  EXPECT_NE(message_of([&] { api::Obstacles::cell(robot, {}, {}, unknown); })
                .find("argument: collision.allow[0]: link 'gripper' has no collision geometry"),
            std::string::npos);
  // A preset has no link geometry to check.
  EXPECT_NE(message_of([&] { api::Obstacles::cell(api::Robot("elbow3"), {}, {api::Sphere{0.1}}); })
                .find("has no collision geometry"),
            std::string::npos);
}
