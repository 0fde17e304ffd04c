// The example cell's output checked by a second method (docs/collision.md, "Checked by a second
// method"): a tour of the cell's first holes is planned end to end by `robotour run`, and its
// trajectory.csv, sampled at 2 kHz, is checked against the panel's analytic shape and the
// clamp's exact box distance at points on every link shape and on the drill — no FCL, no mesh
// and no certificate involved. Points on a shape's surface are never closer to an obstacle than
// the shape itself, so every sampled distance must keep the clearance; what the samples can
// miss (between surface points 10 mm apart, between time samples 0.5 ms apart) is what the
// certificate covers. The arm's own pairs (those the allowed-collision matrix leaves to check) are
// checked the same way: the surface points of each link shape against the other's closed-form
// solid, both ways round.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "api/pipeline.hpp"
#include "solvers/collision/collision_model.hpp"
#include "solvers/robot/kinematics.hpp"
#include "tests/support/cell_ur5_geometry.hpp"
#include "tests/support/cli_run.hpp"

using namespace robotour;
using namespace robotour::cell_ur5;

namespace {

constexpr int kHoles = 6;         // the first holes of holes.csv: a short tour, planned in about a minute
constexpr double kRate = 2000.0;  // Hz, twice the 1 kHz asked of the check

// The example cell job with its first kHoles holes, sampled at kRate, written into `dir`.
std::string small_cell_job(const std::filesystem::path& dir) {
  const std::string cell = std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/cell_ur5/";
  std::ifstream holes(cell + "holes.csv");
  std::ofstream points(dir / "holes.csv");
  std::string line;
  int rows = 0;
  while (std::getline(holes, line) && rows <= kHoles) {
    if (line.empty() || line[0] == '#') continue;
    points << line << "\n";
    ++rows;  // the header, then the holes
  }
  std::ifstream in(cell + "cell_ur5.yaml");
  std::stringstream job;
  job << in.rdbuf();
  std::string text = job.str();
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("model: ../robots/ur5.urdf", "model: " + std::string(ROBOTOUR_SOURCE_DIR) + "/jobs/robots/ur5.urdf");
  replace("file: panel.stl", "file: " + cell + "panel.stl");
  replace("trajectory_rate: 500", "trajectory_rate: " + std::to_string(static_cast<int>(kRate)));
  // One drill rotation: half the configurations, so that the test plans in about a minute.
  replace("tool_rotation: {angles_deg: [0, 180]}", "tool_rotation: {angles_deg: [0]}");
  replace("candidates: 6", "candidates: 4");  // fewer than the holes
  const std::filesystem::path file = dir / "cell_small.yaml";
  std::ofstream(file) << text;
  return file.string();
}

}  // namespace

TEST(CellTrajectory, TheTourKeepsTheClearanceAtEverySampleByASecondMethod) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "robotour_cell_trajectory";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string job = small_cell_job(dir);
  const auto run = test_support::run_robotour("run " + job + " --threads 2 --cache none --out " + (dir / "out").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;

  const JobPlan plan = load_job_plan(job, {});
  const Cell cell = plan.cell.description();
  const double clearance = cell.settings.clearance;
  const Box& clamp = std::get<Box>(cell.obstacles[1].shape);
  std::vector<std::pair<const LinkShape*, std::vector<Vec3>>> samples;
  for (const LinkShape& s : cell.links)
    if (s.body != kBaseBody) samples.emplace_back(&s, surface_samples(s.shape));
  std::vector<std::pair<int, int>> self_pairs;
  for (const CollisionPair& p : plan.cell.collision->pairs())
    if (p.self) self_pairs.emplace_back(p.link, p.other);
  ASSERT_FALSE(self_pairs.empty()) << "the example cell checks the arm against itself";
  std::vector<std::vector<Vec3>> link_points;
  for (const LinkShape& s : cell.links) link_points.push_back(surface_samples(s.shape));
  double least_self = std::numeric_limits<double>::infinity();
  // Shapes on neighbouring bodies overlap at their joint (an allowed pair): the same measure must
  // see that contact, or it could not see one between the checked pairs either.
  std::vector<std::pair<int, int>> adjacent_pairs;
  for (std::size_t a = 0; a < cell.links.size(); ++a)
    for (std::size_t b = 0; b < cell.links.size(); ++b)
      if (cell.links[b].body == cell.links[a].body + 1) adjacent_pairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
  double least_adjacent = std::numeric_limits<double>::infinity();

  std::ifstream csv(dir / "out" / "trajectory.csv");
  std::string line;
  std::getline(csv, line);  // t,segment,q1..q6,...
  const int dof = plan.model.dof();
  long rows = 0;
  double least = std::numeric_limits<double>::infinity(), t_end = 0;
  RobotData data;
  while (std::getline(csv, line)) {
    std::stringstream fields(line);
    std::string cellText;
    std::vector<double> values;
    while (std::getline(fields, cellText, ',')) values.push_back(std::stod(cellText));
    ASSERT_GE(static_cast<int>(values.size()), 2 + dof);
    JointVec q(dof);
    for (int j = 0; j < dof; ++j) q[j] = values[2 + j];
    forward_kinematics(plan.model, data, q);
    for (const auto& [shape, points] : samples) {
      const Pose world = Pose{data.world_rotation[shape->body], data.world_origin[shape->body]}.then(shape->pose);
      for (const Vec3& p : points) {
        const Vec3 w = world.apply(p);
        least = std::min({least, panel_distance(w), box_distance(clamp, cell.obstacles[1].pose, w)});
      }
    }
    std::vector<Pose> placed;  // every link shape in the world at this sample
    for (const LinkShape& s : cell.links)
      placed.push_back(s.body == kBaseBody ? s.pose
                                           : Pose{data.world_rotation[s.body], data.world_origin[s.body]}.then(s.pose));
    const auto least_between = [&](const std::vector<std::pair<int, int>>& pairs) {
      double least_here = std::numeric_limits<double>::infinity();
      for (const auto& [a, b] : pairs)
        for (const auto& [from, to] : {std::pair{a, b}, std::pair{b, a}})
          for (const Vec3& p : link_points[static_cast<std::size_t>(from)])
            least_here = std::min(least_here, shape_distance(cell.links[static_cast<std::size_t>(to)].shape,
                                                             placed[static_cast<std::size_t>(to)],
                                                             placed[static_cast<std::size_t>(from)].apply(p)));
      return least_here;
    };
    least_self = std::min(least_self, least_between(self_pairs));
    if (rows == 0) least_adjacent = least_between(adjacent_pairs);
    t_end = values[0];
    ++rows;
  }
  ASSERT_GT(rows, static_cast<long>(kRate / 4));  // a tour of the close holes: about 0.4 s of motion
  EXPECT_GE(least, clearance) << "a sampled point of the arm came within the clearance";
  EXPECT_GT(least_self, 0.0) << "a sampled point of one link shape lies inside another it must not touch";
  EXPECT_EQ(least_adjacent, 0.0) << "the closed-form measure did not see the contact of neighbouring links";
  std::printf("[ measure  ] %ld samples over %.3f s: least sampled distance %.4f m (clearance %.3f m); "
              "%zu self pairs, least %.4f m\n",
              rows, t_end, least, clearance, self_pairs.size(), least_self);
  std::filesystem::remove_all(dir);
}
