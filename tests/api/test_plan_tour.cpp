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
  s.ga["seed"] = 1;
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
  bad_ga.ga["islands"] = 0;
  EXPECT_EQ(error_code([&] { api::plan_tour(robot, points, api::Obstacles(), bad_ga); }), api::kBadInput);
  EXPECT_EQ(error_code([&] { api::plan_tour(robot, std::vector<Eigen::Vector3d>{points.front()}); }), api::kBadInput);
  const std::vector<Eigen::VectorXd> two = {Eigen::Vector3d(0.3, 0.6, -1.0), Eigen::Vector3d(-0.5, 1.1, -0.4)};
  EXPECT_EQ(error_code([&] { api::plan_tour(robot, two, {0, -3}); }), api::kBadInput);
  EXPECT_EQ(error_code([&] { api::plan_tour(robot, two, {0, 2}); }), api::kBadInput);  // no configuration of point 1
  const api::Plan& plan = paper8_plan();
  EXPECT_EQ(error_code([&] { plan.transfer(0, 0); }), api::kBadInput);
  EXPECT_EQ(error_code([&] { plan.tour("fastest"); }), api::kBadInput);
}

// jobs/paper8.yaml with its points file made absolute, `task_keys` added under task: and
// `transfer_keys` under transfer: (the job then lives in the temporary folder): the summary.json
// of `robotour run` on it.
nlohmann::json run_paper8_with(const std::string& name, const std::string& task_keys, const std::string& transfer_keys = "") {
  std::ifstream in(kJob);
  std::stringstream text;
  text << in.rdbuf();
  std::string job = text.str();
  const std::string points = "points: points/paper8.csv\n";
  const std::size_t at = job.find(points);
  EXPECT_NE(at, std::string::npos) << "jobs/paper8.yaml changed";
  job.replace(at, points.size(), "points: " + std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/points/paper8.csv\n" + task_keys);
  const std::string starts = "  starts: 4\n";
  const std::size_t transfer_at = job.find(starts);
  EXPECT_NE(transfer_at, std::string::npos) << "jobs/paper8.yaml changed";
  job.insert(transfer_at + starts.size(), transfer_keys);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("robotour_test_api_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "job.yaml") << job;
  api::RunOptions options;
  options.threads = kThreads;
  options.out = (dir / "out").string();
  options.cache = "none";
  const nlohmann::json summary = nlohmann::json::parse(api::run_job((dir / "job.yaml").string(), options).summary_json);
  std::filesystem::remove_all(dir);
  return summary;
}

void expect_same_plan(const api::Plan& plan, const nlohmann::json& summary) {
  expect_same_tour(plan.min_time, summary["methods"]["min_time"]);
  expect_same_tour(plan.min_distance, summary["methods"]["min_distance"]);
  expect_same_tour(plan.min_angle, summary["methods"]["min_angle"]);
}

// transfer.refine_grid and refine_knots: the tours re-timed on the sharp grid with the richer
// path tried, as `robotour run` re-times them; faster than the cubic alone on the same grid, so
// the knots reached the refinement.
TEST(PlanTour, RefinedToursWithTheRicherPathAreThoseOfRobotourRun) {
  api::PlanSettings settings = paper8_settings();
  settings.refine_grid = 200;
  settings.refine_knots = 1;
  const api::Robot robot = api::Robot::from_job(kJob);
  const api::Obstacles obstacles = api::Obstacles::from_job(kJob);
  const api::Plan plan = api::plan_tour(robot, paper8_points(), obstacles, settings);
  const nlohmann::json summary = run_paper8_with("refine_knots", "", "  refine_grid: 200\n  refine_knots: 1\n");
  expect_same_plan(plan, summary);
  EXPECT_EQ(plan.min_time.time, summary["refinement"]["refined_tour_time"].get<double>());
  settings.refine_knots = 0;
  EXPECT_LT(plan.min_time.time, api::plan_tour(robot, paper8_points(), obstacles, settings).min_time.time);
}

// task.standoff_m with the normals of the plane the points lie on: the tool tip visits each hole
// 2 cm out, in front of the work plane, in plan_tour as in `robotour run`.
TEST(PlanTour, AStandoffAlongThePlaneNormalsIsThatOfRobotourRun) {
  api::PlanSettings settings = paper8_settings();
  settings.standoff_m = 0.02;
  const api::Plan plan = api::plan_tour(api::Robot::from_job(kJob), paper8_points(), api::Obstacles::from_job(kJob), settings);
  expect_same_plan(plan, run_paper8_with("standoff", "  standoff_m: 0.02\n"));
  // The plane x = 1 has the normal +x (into the material): the points moved to x = 0.98.
  for (const Eigen::Vector3d& p : plan.points) EXPECT_NEAR(p.x(), 0.98, 1e-12);
}

// task.normal (one normal, not unit, for every point) and the points given with their own normals
// (a points CSV's nx, ny, nz): each is the job's.
TEST(PlanTour, TaskNormalsAndPointNormalsAreThoseOfRobotourRun) {
  const Eigen::Vector3d tilted(-2.0, 0.0, 0.5);  // out of the plane, tilted up
  api::PlanSettings one_normal = paper8_settings();
  one_normal.standoff_m = 0.015;
  one_normal.normal = tilted;
  const api::Plan plan =
      api::plan_tour(api::Robot::from_job(kJob), paper8_points(), api::Obstacles::from_job(kJob), one_normal);
  expect_same_plan(plan, run_paper8_with("task_normal", "  standoff_m: 0.015\n  normal: [-2.0, 0.0, 0.5]\n"));
  // The same direction given point by point, as a points CSV's x,y,z,nx,ny,nz rows give it: a CSV
  // normal and a task.normal that is not unit are made unit alike, so the job's tours again.
  api::PlanSettings per_point = paper8_settings();
  per_point.standoff_m = 0.015;
  per_point.normals.assign(paper8_points().size(), tilted);
  const api::Plan again =
      api::plan_tour(api::Robot::from_job(kJob), paper8_points(), api::Obstacles::from_job(kJob), per_point);
  EXPECT_EQ(again.points, plan.points);
  EXPECT_EQ(again.min_time.transfer_times, plan.min_time.transfer_times);
}

// Every value a job file refuses, plan_tour refuses by the same rule, naming its argument
// (io/job_file.hpp, "One rule per value").
struct BadValue {
  const char* what;
  std::function<void(api::PlanSettings&)> set;
  std::string argument, words;
};

std::string error_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const api::Error& e) {
    EXPECT_EQ(e.code(), api::kBadInput) << e.what();
    return e.what();
  }
  return "(no error)";
}

TEST(PlanTour, RefusesEveryBadValueWithItsArgumentName) {
  const api::Robot robot("elbow3");
  const std::vector<Eigen::Vector3d> three = {{1.0, 0.0, 0.5}, {1.0, 0.2, 0.5}, {1.0, -0.2, 0.4}};
  const std::vector<BadValue> cases = {
      {"refine grid below the grid", [](auto& s) { s.transfer.grid = 50; s.refine_grid = 40; }, "refine_grid",
       "expected 0 (off) or a grid finer than grid (50), found 40"},
      {"refine grid too fine", [](auto& s) { s.refine_grid = 20000; }, "refine_grid", "expected an integer <= 10000, found 20000"},
      {"negative refine grid", [](auto& s) { s.refine_grid = -1; }, "refine_grid", "expected an integer >= 0, found -1"},
      {"refine knots without the refine grid", [](auto& s) { s.refine_knots = 1; }, "refine_knots",
       "expected 0: the richer path is part of tour refinement (refine_grid)"},
      {"refine knots the refine grid cannot hold", [](auto& s) { s.refine_grid = 200; s.refine_knots = 2; }, "refine_knots",
       "expected a knot count whose pieces are whole stretches of refine_grid (200 is not a multiple of 3), found 2"},
      {"too many refine knots", [](auto& s) { s.refine_grid = 200; s.refine_knots = 4; }, "refine_knots",
       "expected an integer <= 3, found 4"},
      {"no candidates", [](auto& s) { s.candidates = 0; }, "candidates", "expected an integer >= 1, found 0"},
      {"too many candidates", [](auto& s) { s.candidates = 1001; }, "candidates", "expected an integer <= 1000, found 1001"},
      {"as many candidates as points", [](auto& s) { s.matrix = "sparse"; s.candidates = 3; }, "candidates",
       "expected fewer candidate successors than task points (3), found 3; lower it or use matrix: dense"},
      {"a matrix mode", [](auto& s) { s.matrix = "tiled"; }, "matrix", "expected dense, sparse or auto, found 'tiled'"},
      {"an IK branch", [](auto& s) { s.ik = {"sideways"}; }, "ik",
       "expected all or a branch name (front_up, front_down, back_up, back_down), found 'sideways'"},
      {"an IK branch twice", [](auto& s) { s.ik = {"front_up", "back_up", "front_up"}; }, "ik[2]",
       "branch 'front_up' is listed twice"},
      {"all among branches", [](auto& s) { s.ik = {"front_up", "all"}; }, "ik[1]", "found 'all'"},
      {"negative plane tolerance", [](auto& s) { s.plane_tolerance = -1e-6; }, "plane_tolerance",
       "expected a number >= 0, found -1e-06"},
      {"plane tolerance too large", [](auto& s) { s.plane_tolerance = 0.01; }, "plane_tolerance",
       "expected a distance <= 0.001 m (a larger one would move task points visibly; fix the points instead), found 0.01"},
      {"negative standoff", [](auto& s) { s.standoff_m = -0.1; }, "standoff_m", "expected a number >= 0, found -0.1"},
      {"standoff too large", [](auto& s) { s.standoff_m = 2; }, "standoff_m",
       "expected a standoff <= 1 m (a larger one is a unit mistake), found 2"},
      {"standoff without normals", [](auto& s) { s.standoff_m = 0.01; }, "normals",
       "points[0] (1.000000, 0.000000, 0.500000) has no surface normal for standoff_m"},
      {"a zero task normal", [](auto& s) { s.normal = Eigen::Vector3d::Zero(); }, "normal",
       "expected a nonzero direction, found a zero vector"},
      {"too few point normals", [](auto& s) { s.normals = {Eigen::Vector3d::UnitX()}; }, "normals",
       "expected one surface normal per point (3), got 1"},
      {"start beyond the points", [](auto& s) { s.start = 3; }, "start", "expected a 0-based point index in [0, 2], found 3"},
      {"start below -1", [](auto& s) { s.start = -2; }, "start", "expected a 0-based point index in [0, 2], found -2"},
      {"no islands", [](auto& s) { s.ga["islands"] = 0; }, "islands", "expected an integer >= 1, found 0"},
      {"a target gap", [](auto& s) { s.ga["target_gap"] = 5.0; }, "target_gap", "found 5"},
      {"migrants", [](auto& s) { s.ga["migrants"] = 50; s.ga["population"] = 40; }, "migrants",
       "expected migrants < population, found migrants 50 with population 40"},
      {"a tool rotation step", [](auto& s) { s.tool_rotation_step_deg = 400.0; }, "tool_rotation_step_deg",
       "expected a step <= 360 degrees, found 400"},
      {"tool rotations as angles and as a step", [](auto& s) { s.tool_rotation_deg = {0.0}; s.tool_rotation_min_deg = 0.0; },
       "tool_rotation_deg", "the angles list the rotations themselves"},
      {"a transfer grid", [](auto& s) { s.transfer.grid = 10001; }, "grid", "expected an integer <= 10000, found 10001"},
      {"a coarse transfer grid", [](auto& s) { s.transfer.grid = 1; }, "grid", "expected an integer >= 2, found 1"},
      {"a zero point normal", [](auto& s) { s.normals.assign(3, Eigen::Vector3d::Zero()); }, "normals[0]",
       "expected a nonzero surface normal, found (0, 0, 0)"},
      {"a start tolerance", [](auto& s) { s.transfer.start_tolerance = 2.0; }, "start_tolerance",
       "expected a number > 0 and <= 1, found 2"},
  };
  for (const BadValue& c : cases) {
    SCOPED_TRACE(c.what);
    api::PlanSettings s;
    c.set(s);
    const std::string message = error_message([&] { api::plan_tour(robot, three, api::Obstacles(), s); });
    EXPECT_NE(message.find("argument: " + c.argument + ": "), std::string::npos) << message;
    EXPECT_NE(message.find(c.words), std::string::npos) << message;
  }
  const std::string one = error_message([&] { api::plan_tour(robot, std::vector<Eigen::Vector3d>{three.front()}); });
  EXPECT_NE(one.find("argument: points: expected at least 2 points, found 1"), std::string::npos) << one;
  const std::string twice = error_message([&] { api::plan_tour(robot, {three[0], three[1], three[0]}); });
  EXPECT_NE(twice.find("argument: points: points 0 and 2 (0-based) coincide"), std::string::npos) << twice;
  const std::vector<api::Plane> flat_plane = {api::Plane{Eigen::Vector3d::UnitX(), Eigen::Vector3d(1e-13, 0, 0), 0.0}};
  const std::string flat = error_message([&] { const api::Obstacles planes(flat_plane); });
  EXPECT_NE(flat.find("argument: obstacles[0].normal: expected a nonzero normal, found a zero vector"), std::string::npos)
      << flat;
  const std::vector<api::Plane> below = {api::Plane{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX(), -0.1}};
  const std::string clearance = error_message([&] { const api::Obstacles planes(below); });
  EXPECT_NE(clearance.find("argument: obstacles[0].clearance: expected a number >= 0, found -0.1"), std::string::npos)
      << clearance;
  const std::vector<api::Plane> wall = {api::Plane{Eigen::Vector3d(0.95, 0, 0), Eigen::Vector3d::UnitX(), 0.0}};
  const std::string beyond = error_message([&] { api::plan_tour(robot, three, api::Obstacles(wall)); });
  EXPECT_NE(beyond.find("argument: points: 3 task points lie beyond an obstacle plane by more than plane_tolerance = "
                        "1e-05 m, where the tool may only touch it:\n  P1 (1.000000, 0.000000, 0.500000) is 5.000e-02 m "
                        "beyond obstacles[0]"),
            std::string::npos)
      << beyond;
  // A six-axis arm's tool rotations, listed.
  const api::Robot six("puma560_6dof");
  api::PlanSettings rotations;
  rotations.normal = Eigen::Vector3d(-1.0, 0.0, 0.0);
  for (int a = 0; a <= 360; ++a) rotations.tool_rotation_deg.push_back(a);
  const std::string many = error_message([&] { api::plan_tour(six, three, api::Obstacles(), rotations); });
  EXPECT_NE(many.find("argument: tool_rotation_deg: expected a list of 1 to 360 angles in degrees, found a list of 361 items"),
            std::string::npos)
      << many;
}

}  // namespace
