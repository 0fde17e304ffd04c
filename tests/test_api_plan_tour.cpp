// plan_tour, the library's entry point for a whole plan, used as a consumer uses it (the public
// header only): on the source paper's 8-point job its tours are `robotour run`'s bit for bit (the
// same job through run_job), each tour visits every point once through one of its
// configurations on the plan's own transfers, and bad settings are exit-2 errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "robotour/robotour.hpp"

namespace api = robotour::api;

namespace {

const std::string kJob = std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/paper8.yaml";
// Two threads: the machine's other users keep the rest (the numbers do not depend on it).
constexpr int kThreads = 2;

// jobs/points/paper8.csv: a header line, then x,y,z per line.
std::vector<Eigen::Vector3d> paper8_points() {
  std::ifstream in(std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/points/paper8.csv");
  std::string line;
  std::getline(in, line);
  std::vector<Eigen::Vector3d> points;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    Eigen::Vector3d p;
    fields >> p.x() >> p.y() >> p.z();
    points.push_back(p);
  }
  return points;
}

// jobs/paper8.yaml's transfer and task keys; everything else is the job file's default.
api::PlanSettings paper8_settings() {
  api::PlanSettings s;
  s.transfer.grid = 50;
  s.transfer.optimize_path = true;
  s.transfer.starts = 4;
  s.ik = {"front_up"};
  s.seed = 1;
  s.threads = kThreads;
  return s;
}

const api::Plan& paper8_plan() {
  static const api::Plan plan =
      api::plan_tour(api::Robot::from_job(kJob), paper8_points(), api::Obstacles::from_job(kJob), paper8_settings());
  return plan;
}

void expect_same_tour(const api::Tour& tour, const nlohmann::json& method) {
  SCOPED_TRACE(tour.method);
  EXPECT_EQ(tour.order, method["order"].get<std::vector<int>>());
  EXPECT_EQ(tour.configurations, method["configs"].get<std::vector<int>>());
  EXPECT_EQ(tour.transfer_times, method["transfer_times"].get<std::vector<double>>());
  EXPECT_EQ(tour.time, method["total_time"].get<double>());  // bit for bit: JSON keeps every double exactly
  EXPECT_EQ(tour.path_length, method["path_length"].get<double>());
  EXPECT_EQ(tour.angular_travel, method["angular_travel"].get<double>());
}

TEST(PlanTour, ToursAreThoseOfRobotourRunOnTheSameJob) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "robotour_test_api_plan_tour";
  std::filesystem::remove_all(out);
  api::RunOptions options;
  options.threads = kThreads;
  options.out = out.string();
  options.cache = "none";
  const nlohmann::json summary = nlohmann::json::parse(api::run_job(kJob, options).summary_json);
  std::filesystem::remove_all(out);
  const api::Plan& plan = paper8_plan();
  expect_same_tour(plan.min_time, summary["methods"]["min_time"]);
  expect_same_tour(plan.min_distance, summary["methods"]["min_distance"]);
  expect_same_tour(plan.min_angle, summary["methods"]["min_angle"]);
  EXPECT_EQ(plan.configurations.size(), summary["configs"].get<std::size_t>());
}

TEST(PlanTour, EveryTourVisitsEveryPointOnceOnThePlansTransfers) {
  const api::Plan& plan = paper8_plan();
  const Eigen::MatrixXd time = plan.time_matrix();
  for (const api::Tour* tour : {&plan.min_time, &plan.min_distance, &plan.min_angle}) {
    SCOPED_TRACE(tour->method);
    std::vector<int> seen = tour->order;
    std::sort(seen.begin(), seen.end());
    for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], static_cast<int>(i));
    ASSERT_EQ(seen.size(), plan.points.size());
    ASSERT_EQ(tour->configurations.size(), tour->order.size());
    ASSERT_EQ(tour->transfer_times.size(), tour->order.size());  // closed: back to the first point
    double sum = 0;
    for (std::size_t i = 0; i < tour->order.size(); ++i) {
      const int a = tour->configurations[i], b = tour->configurations[(i + 1) % tour->order.size()];
      EXPECT_EQ(plan.point_of[static_cast<std::size_t>(a)], tour->order[i]);
      EXPECT_EQ(tour->transfer_times[i], time(a, b));
      EXPECT_EQ(tour->transfer_times[i], plan.transfer(a, b).time);
      sum += tour->transfer_times[i];
    }
    EXPECT_EQ(tour->time, sum);
    EXPECT_LE(plan.min_time.time, tour->time);
  }
}

TEST(PlanTour, TheMinTimeTrajectoryRunsBackToBackToTheTourTime) {
  const api::Plan& plan = paper8_plan();
  const api::Trajectory s = plan.sample(plan.min_time, 500.0);
  ASSERT_GT(s.t.size(), 2);
  ASSERT_EQ(s.segment.size(), static_cast<std::size_t>(s.t.size()));
  EXPECT_EQ(s.t[0], 0.0);
  EXPECT_NEAR(s.t[s.t.size() - 1], plan.min_time.time, 1e-9);
  EXPECT_EQ(s.segment.front(), 0);
  EXPECT_EQ(s.segment.back(), static_cast<int>(plan.min_time.order.size()) - 1);
  // At rest at every stop: the tour starts and ends on its first configuration.
  const Eigen::VectorXd& first = plan.configurations[static_cast<std::size_t>(plan.min_time.configurations.front())];
  EXPECT_LT((s.q.row(0).transpose() - first).norm(), 1e-12);
  EXPECT_LT((s.q.row(s.q.rows() - 1).transpose() - first).norm(), 1e-9);
}

TEST(PlanTour, GivenConfigurationsPlanTheSameMinTimeTour) {
  const api::Plan& plan = paper8_plan();
  api::PlanSettings settings = paper8_settings();
  const api::Plan again = api::plan_tour(api::Robot::from_job(kJob), plan.configurations, plan.point_of,
                                         api::Obstacles::from_job(kJob), settings);
  EXPECT_EQ(again.min_time.order, plan.min_time.order);
  EXPECT_EQ(again.min_time.transfer_times, plan.min_time.transfer_times);
  EXPECT_EQ(again.min_time.time, plan.min_time.time);
}

int error_code(const std::function<void()>& f) {
  try {
    f();
  } catch (const api::Error& e) {
    return e.code();
  }
  return 0;
}

TEST(PlanTour, BadSettingsAreBadInput) {
  const api::Robot robot("elbow3");
  const std::vector<Eigen::Vector3d> points = paper8_points();
  api::PlanSettings bad_matrix;
  bad_matrix.matrix = "tiled";
  EXPECT_EQ(error_code([&] { api::plan_tour(robot, points, api::Obstacles(), bad_matrix); }), api::kBadInput);
  api::PlanSettings bad_start;
  bad_start.start = static_cast<int>(points.size());
  EXPECT_EQ(error_code([&] { api::plan_tour(robot, points, api::Obstacles(), bad_start); }), api::kBadInput);
  api::PlanSettings bad_ga;
  bad_ga.islands = 0;
  EXPECT_EQ(error_code([&] { api::plan_tour(robot, points, api::Obstacles(), bad_ga); }), api::kBadInput);
  EXPECT_EQ(error_code([&] { api::plan_tour(robot, std::vector<Eigen::Vector3d>{points.front()}); }), api::kBadInput);
  const std::vector<Eigen::VectorXd> two = {Eigen::Vector3d(0.3, 0.6, -1.0), Eigen::Vector3d(-0.5, 1.1, -0.4)};
  EXPECT_EQ(error_code([&] { api::plan_tour(robot, two, {0, -3}); }), api::kBadInput);
  EXPECT_EQ(error_code([&] { api::plan_tour(robot, two, {0, 2}); }), api::kBadInput);  // no configuration of point 1
  const api::Plan& plan = paper8_plan();
  EXPECT_EQ(error_code([&] { plan.transfer(0, 0); }), api::kBadInput);
  EXPECT_EQ(error_code([&] { plan.tour("fastest"); }), api::kBadInput);
}

}  // namespace
