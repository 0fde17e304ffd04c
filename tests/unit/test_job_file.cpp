// Tests of job file parsing: the bundled jobs, defaults, path resolution, strict validation
// (every error names the key path and line), and the describe_job round trip.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "io/input_error.hpp"
#include "io/job_file.hpp"
#include "solvers/tour/ga/ga_fields.hpp"
#include "solvers/transfer/transfer_fields.hpp"

namespace fs = std::filesystem;
using namespace robotour;

namespace {

const fs::path kJobs = fs::path(ROBOTOUR_SOURCE_DIR) / "jobs";

// A scratch directory holding job files (and a points CSV) for one test.
struct JobDir {
  fs::path path;
  JobDir() {
    path = fs::temp_directory_path() / ("robotour-test-job-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path / "data");
    std::ofstream(path / "data" / "pts.csv") << "x,y,z\n1.0,-0.5,0.2\n1.0,0.5,0.3\n1.0,0.0,0.9\n";
  }
  ~JobDir() { fs::remove_all(path); }
  std::string write(const std::string& text, const std::string& name = "job.yaml") const {
    std::ofstream(path / name) << text;
    return (path / name).string();
  }
};

const std::string kMinimal = "name: t\nrobot:\n  model: elbow3\ntask:\n  points: data/pts.csv\n";

// Parsing `text` must fail with an InputError whose `where` contains `where` and whose message
// contains `what`.
void expect_error(const std::string& text, const std::string& where, const std::string& what) {
  JobDir dir;
  const std::string file = dir.write(text);
  try {
    parse_job_file(file);
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file, file);
    EXPECT_NE(e.where.find(where), std::string::npos) << "where: " << e.where << "\n" << e.what();
    EXPECT_NE(e.detail.find(what), std::string::npos) << e.what();
  }
}

// The keys of the top-level mapping `section` of a YAML text in the order written: the lines
// "  key: ..." after "section:" up to the next top-level key (comments and deeper lines skipped).
std::vector<std::string> section_keys(const std::string& text, const std::string& section) {
  std::vector<std::string> keys;
  std::istringstream in(text);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != ' ' && line[0] != '#') inside = line.rfind(section + ":", 0) == 0;
    else if (inside && line.size() > 2 && line.compare(0, 2, "  ") == 0 && line[2] != ' ' && line[2] != '#')
      keys.push_back(line.substr(2, line.find(':') - 2));
  }
  return keys;
}

}  // namespace

TEST(JobFile, AnnotatedExampleParsesWithItsStatedValues) {
  const JobConfig job = parse_job_file((kJobs / "example_annotated.yaml").string());
  EXPECT_EQ(job.name, "example_annotated");
  EXPECT_EQ(job.robot.model, "elbow3");
  EXPECT_FALSE(job.robot.is_urdf());
  EXPECT_EQ(*job.robot.torque_limits, Vec3(140, 140, 50));
  EXPECT_EQ(*job.robot.velocity_limits, Vec3(3.0, 3.0, 3.5));
  EXPECT_NEAR((*job.robot.position_limits)[1][1], 150.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(*job.robot.viscous, Vec3::Zero());
  EXPECT_EQ(job.task.points.size(), 8u);
  EXPECT_EQ(job.task.points_file, (kJobs / "points" / "paper8.csv").lexically_normal().string());
  ASSERT_EQ(job.obstacles.size(), 1u);
  EXPECT_EQ(job.obstacles[0].normal, Vec3::UnitX());
  // Every value the example states equals the built-in default.
  const JobConfig d = default_job();
  EXPECT_EQ(job.task.tour, d.task.tour);
  EXPECT_EQ(job.task.ik.branches, d.task.ik.branches);
  EXPECT_EQ(job.task.start.kind, d.task.start.kind);
  EXPECT_EQ(job.transfer.grid, d.transfer.grid);
  EXPECT_EQ(job.transfer.optimize_path, d.transfer.optimize_path);
  EXPECT_EQ(job.transfer.starts, d.transfer.starts);
  EXPECT_EQ(job.transfer.check_factor, d.transfer.check_factor);
  EXPECT_EQ(job.transfer.tolerance, d.transfer.tolerance);
  EXPECT_EQ(job.transfer.max_iterations, d.transfer.max_iterations);
  EXPECT_EQ(job.transfer.optimizer, d.transfer.optimizer);
  EXPECT_EQ(job.sequence.ga.islands, d.sequence.ga.islands);
  EXPECT_EQ(job.sequence.ga.population, d.sequence.ga.population);
  EXPECT_EQ(job.sequence.ga.generations, d.sequence.ga.generations);
  EXPECT_EQ(job.sequence.ga.stall_generations, d.sequence.ga.stall_generations);
  EXPECT_EQ(job.sequence.ga.migration_interval, d.sequence.ga.migration_interval);
  EXPECT_EQ(job.sequence.ga.migrants, d.sequence.ga.migrants);
  EXPECT_EQ(job.sequence.ga.time_limit, d.sequence.ga.time_limit);
  EXPECT_EQ(job.sequence.ga.seed, d.sequence.ga.seed);
  EXPECT_EQ(job.output.trajectory_rate, d.output.trajectory_rate);
  EXPECT_EQ(job.output.cache, d.output.cache);
  EXPECT_EQ(job.robot.payload, d.robot.payload);
  EXPECT_EQ(job.task.plane_tolerance, d.task.plane_tolerance);
  EXPECT_EQ(job.task.tool_rotation.angles(), d.task.tool_rotation.angles());
  EXPECT_EQ(job.robot.tool_offset, d.robot.tool_offset);
  EXPECT_FALSE(job.task.normal);
}

// The annotated example documents every transfer setting: a setting added to the field table
// (and so to the job file) must be added there too.
TEST(JobFile, AnnotatedExampleDocumentsEveryTransferSetting) {
  std::ifstream in(kJobs / "example_annotated.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  for_each_setting_field([&](const auto& field) {
    EXPECT_NE(text.find(std::string("\n  ") + field.name + ":"), std::string::npos) << field.name;
  });
  EXPECT_NE(text.find("\n  plane_tolerance:"), std::string::npos);
}

// The keys the annotated example documents under `sequence:` are exactly those describe_job echoes,
// in the same order: a GA setting added to the table with scope job must be documented there too.
TEST(JobFile, AnnotatedExampleDocumentsEverySequenceKeyInEchoOrder) {
  std::ifstream in(kJobs / "example_annotated.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string echo = describe_job(parse_job_file((kJobs / "example_annotated.yaml").string()));
  EXPECT_EQ(section_keys(text, "sequence"), section_keys(echo, "sequence")) << echo;
  std::vector<std::string> job_keys{"matrix", "candidates"};
  for_each_ga_setting_field([&](const auto& field) {
    if (field.scope == GaSettingScope::job) job_keys.emplace_back(field.name);
  });
  EXPECT_EQ(section_keys(echo, "sequence"), job_keys);
}

// Every sequence key set to a value other than its default (derived from the GaSettings table, so a
// new job setting is covered without editing this test) is read into the job's GaSettings and
// echoed by describe_job with the same value, and the echo parses back to the same settings.
TEST(JobFile, EverySequenceKeyIsReadAndEchoed) {
  const GaSettings defaults;
  GaSettings expected;
  std::string yaml = kMinimal + "sequence:\n  matrix: dense\n  candidates: 2\n";
  std::vector<std::string> echoed;  // "key: value" lines the echo must contain
  for_each_ga_setting_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    if (field.scope != GaSettingScope::job) return;
    const T d = defaults.*field.member;
    T v{};
    std::string written;
    if constexpr (std::is_same_v<T, int>) {
      v = d + 1 <= field.max ? d + 1 : d - 1;
      written = std::to_string(v);
    } else if constexpr (std::is_same_v<T, double>) {
      v = std::isfinite(field.max) ? (d + field.max) / 2 : d + 0.5;  // in range, exact in binary
      std::ostringstream os;
      os << v;
      written = os.str();
    } else {
      v = std::numeric_limits<T>::max();
      written = std::to_string(v);
    }
    ASSERT_NE(v, d) << field.name;
    expected.*field.member = v;
    yaml += std::string("  ") + field.name + ": " + written + "\n";
    echoed.push_back(std::string(field.name) + ": " + written);
  });
  JobDir dir;
  const JobConfig job = parse_job_file(dir.write(yaml));
  EXPECT_EQ(job.sequence.matrix, MatrixMode::dense);
  EXPECT_EQ(job.sequence.candidates, 2);
  const std::string echo = describe_job(job);
  const JobConfig again = parse_job_file(dir.write(echo, "echo.yaml"));
  for_each_ga_setting_field([&](const auto& field) {
    // Keys of code scope are not in the job file: they keep their defaults.
    EXPECT_EQ(job.sequence.ga.*field.member, expected.*field.member) << field.name << "\n" << yaml;
    EXPECT_EQ(again.sequence.ga.*field.member, expected.*field.member) << field.name << "\n" << echo;
  });
  const std::size_t begin = echo.find("\nsequence:\n"), end = echo.find("\noutput:\n");
  ASSERT_NE(begin, std::string::npos) << echo;
  ASSERT_NE(end, std::string::npos) << echo;
  const std::string section = echo.substr(begin, end + 1 - begin);  // each line ends in '\n'
  EXPECT_EQ(section_keys(echo, "sequence").size(), echoed.size() + 2);  // + matrix, candidates
  for (const std::string& line : echoed) EXPECT_NE(section.find("\n  " + line + "\n"), std::string::npos) << line << "\n" << echo;
}

TEST(JobFile, EveryBundledJobParses) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kJobs)) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const JobConfig job = parse_job_file(e.path().string());
    EXPECT_EQ(job.name, e.path().stem().string());
    EXPECT_GE(job.task.points.size(), 2u);
    ++n;
  }
  EXPECT_GE(n, 2);
  const JobConfig all = parse_job_file((kJobs / "task10_all.yaml").string());
  EXPECT_TRUE(all.task.ik.all);
  EXPECT_EQ(all.task.ik.branches.size(), 4u);
  EXPECT_TRUE(all.task.ik.allows("back_down"));
}

// The defaults of a job file, as jobs/example_annotated.yaml and docs/formats.md give them.
TEST(JobFile, DefaultsAreTheDocumentedOnes) {
  const JobConfig d = default_job();
  EXPECT_EQ(d.task.tour, TourKind::closed);
  EXPECT_FALSE(d.task.ik.all);
  EXPECT_EQ(d.task.ik.branches, std::vector<std::string>{"front_up"});
  EXPECT_TRUE(d.task.ik.allows("front_up"));
  EXPECT_FALSE(d.task.ik.allows("back_up"));
  EXPECT_EQ(d.transfer.grid, 50);
  EXPECT_TRUE(d.transfer.optimize_path);
  EXPECT_EQ(d.transfer.starts, 4);
  EXPECT_EQ(d.transfer.optimizer, PathOptimizer::slsqp);
  EXPECT_EQ(d.transfer.check_factor, 10);
  EXPECT_EQ(d.transfer.tolerance, 1e-7);
  EXPECT_EQ(d.transfer.max_iterations, 200);
  EXPECT_EQ(d.task.plane_tolerance, 1e-5);
  EXPECT_EQ(d.sequence.ga.islands, 4);
  EXPECT_EQ(d.sequence.ga.population, 64);
  EXPECT_EQ(d.sequence.ga.generations, 2000);
  EXPECT_EQ(d.sequence.ga.stall_generations, 300);
  EXPECT_EQ(d.sequence.ga.migration_interval, 50);
  EXPECT_EQ(d.sequence.ga.migrants, 2);
  EXPECT_EQ(d.sequence.ga.time_limit, 60.0);
  EXPECT_EQ(d.sequence.ga.seed, 1u);
  EXPECT_EQ(d.output.trajectory_rate, 500.0);
  EXPECT_TRUE(d.output.cache_enabled());
}

TEST(JobFile, DefaultCachePathFollowsXdg) {
  const char* old_xdg = std::getenv("XDG_CACHE_HOME");
  const std::string saved = old_xdg ? old_xdg : "";
  ::setenv("XDG_CACHE_HOME", "/var/tmp/xdg", 1);
  EXPECT_EQ(default_cache_path(), "/var/tmp/xdg/robotour/transfers.h5");
  ::unsetenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  ASSERT_TRUE(home);
  EXPECT_EQ(default_cache_path(),
            (fs::path(home) / ".cache/robotour/transfers.h5").lexically_normal().string());
  if (old_xdg) ::setenv("XDG_CACHE_HOME", saved.c_str(), 1);
}

TEST(JobFile, MinimalJobGetsDefaultsAndResolvedPaths) {
  JobDir dir;
  const JobConfig job = parse_job_file(dir.write(kMinimal));
  EXPECT_EQ(job.name, "t");
  EXPECT_EQ(job.task.points.size(), 3u);
  EXPECT_EQ(job.task.points_file, (dir.path / "data" / "pts.csv").string());
  EXPECT_EQ(job.output.dir, (fs::current_path() / "out" / "t").string());
  EXPECT_EQ(job.output.cache, default_cache_path());
  EXPECT_TRUE(job.obstacles.empty());
  EXPECT_FALSE(job.robot.torque_limits);
  EXPECT_FALSE(job.robot.position_limits);
  EXPECT_EQ(job.job_file, (dir.path / "job.yaml").string());
}

TEST(JobFile, OptionalKeysAreRead) {
  JobDir dir;
  std::ofstream(dir.path / "arm.urdf") << "<robot name='x'/>\n";
  const JobConfig job = parse_job_file(dir.write(R"(name: full
robot:
  model: arm.urdf
  base_link: base
  tip_link: tool
  joints: [j1, j2, j3]
  locked: {j4: 0.5, j5: -1}
  torque_limits: [10, 20, 30]
  velocity_limits: [1, 2, 3.5]
  position_limits: [[-1, 1], [-2, 2.5], [-3, 3]]
  friction: {viscous: [0.1, 0.2, 0.3], coulomb: [1, 0, 2]}
  payload: 1.5
task:
  points: [[1, 0, 0.5], [1, 0.2, 0.5]]
  tour: open
  start: 1
  ik: [front_up, back_down]
obstacles:
  - plane: {point: [1, 0, 0], normal: [2, 0, 0]}
  - plane: {point: [0, 0, 0.05], normal: [0, 0, -1], clearance: 0.02}
transfer: {grid: 80, optimize_path: false, starts: 5, check_factor: 4, tolerance: 1e-8, max_iterations: 30,
           optimizer: slsqp}
sequence: {islands: 2, population: 10, generations: 50, stall_generations: 20, migration_interval: 5,
           migrants: 1, time_limit: 2.5, seed: 18446744073709551615, target_gap: 0.005}
output: {dir: results/here, cache: caches/t.h5, trajectory_rate: 250}
)"));
  EXPECT_TRUE(job.robot.is_urdf());
  EXPECT_EQ(job.robot.model, (dir.path / "arm.urdf").string());
  EXPECT_EQ(job.robot.joints, (std::vector<std::string>{"j1", "j2", "j3"}));
  EXPECT_EQ(job.robot.locked.at("j5"), -1.0);
  EXPECT_EQ(*job.robot.velocity_limits, Vec3(1, 2, 3.5));
  EXPECT_EQ((*job.robot.position_limits)[1][1], 2.5);
  EXPECT_EQ(*job.robot.coulomb, Vec3(1, 0, 2));
  EXPECT_EQ(job.robot.payload, 1.5);
  EXPECT_TRUE(job.task.points_file.empty());
  EXPECT_EQ(job.task.tour, TourKind::open);
  EXPECT_EQ(job.task.start.kind, TourStart::Kind::point);
  EXPECT_EQ(job.task.start.point, 1);
  EXPECT_EQ(job.task.ik.branches, (std::vector<std::string>{"front_up", "back_down"}));
  EXPECT_FALSE(job.task.ik.allows("front_down"));
  ASSERT_EQ(job.obstacles.size(), 2u);
  EXPECT_EQ(job.obstacles[0].normal, Vec3::UnitX());  // normalised
  EXPECT_EQ(job.obstacles[1].clearance, 0.02);
  EXPECT_EQ(job.transfer.grid, 80);
  EXPECT_FALSE(job.transfer.optimize_path);
  EXPECT_EQ(job.transfer.tolerance, 1e-8);
  EXPECT_EQ(job.transfer.optimizer, PathOptimizer::slsqp);
  EXPECT_EQ(job.sequence.ga.seed, 18446744073709551615ull);
  EXPECT_EQ(job.sequence.ga.time_limit, 2.5);
  EXPECT_EQ(job.sequence.ga.target_gap, 0.005);
  EXPECT_NE(describe_job(job).find("target_gap: 0.005"), std::string::npos);
  EXPECT_EQ(job.output.dir, (dir.path / "results" / "here").string());
  EXPECT_EQ(job.output.cache, (dir.path / "caches" / "t.h5").string());
  EXPECT_EQ(job.output.trajectory_rate, 250.0);
}

TEST(JobFile, CacheNoneAndStartHome) {
  JobDir dir;
  const JobConfig job =
      parse_job_file(dir.write(kMinimal + "  start: home\n  ik: all\noutput:\n  cache: none\n"));
  EXPECT_FALSE(job.output.cache_enabled());
  EXPECT_EQ(job.task.start.kind, TourStart::Kind::home);
  EXPECT_TRUE(job.task.ik.all);
}

TEST(JobFile, DescribeRoundTrips) {
  JobDir dir;
  for (const std::string& text :
       {kMinimal,
        std::string("name: r\nrobot: {model: puma560, torque_limits: [1.5, 2, 0.1], payload: 0.25,\n"
                    "  position_limits: [[-1, 1], [-2, 2], [-0.30000000000000004, 3]],\n"
                    "  friction: {viscous: [0.1, 0, 0]}}\n"
                    "task: {points: [[1, 0.1, 0.2], [1, -0.1, 0.7]], start: 0, ik: [back_up, front_up]}\n"
                    "obstacles: [{plane: {point: [1, 0, 0], normal: [1, 1, 0], clearance: 0.01}}]\n"
                    "sequence: {seed: 7, time_limit: 0.1}\noutput: {cache: none}\n")}) {
    const JobConfig a = parse_job_file(dir.write(text));
    const std::string described = describe_job(a);
    const JobConfig b = parse_job_file(dir.write(described, "described.yaml"));
    EXPECT_EQ(describe_job(b), described) << described;
    EXPECT_EQ(b.task.points, a.task.points);
    EXPECT_EQ(b.output.dir, a.output.dir);
    EXPECT_EQ(b.robot.position_limits, a.robot.position_limits);
    ASSERT_EQ(b.obstacles.size(), a.obstacles.size());
    for (std::size_t k = 0; k < a.obstacles.size(); ++k)
      EXPECT_EQ(b.obstacles[k].normal, a.obstacles[k].normal);
  }
  const std::string d = describe_job(parse_job_file(dir.write(kMinimal)));
  for (const char* key :
       {"grid: 50", "optimize_path: true", "starts: 4", "check_factor: 10", "tolerance: 1e-07",
        "max_iterations: 200", "optimizer: slsqp", "islands: 4", "population: 64", "generations: 2000", "stall_generations: 300",
        "migration_interval: 50", "migrants: 2", "time_limit: 60", "seed: 1", "target_gap: 0", "trajectory_rate: 500",
        "tour: closed", "ik: front_up", "3 points", "plane_tolerance: 1e-05"})
    EXPECT_NE(d.find(key), std::string::npos) << key << "\n" << d;
}

TEST(JobFile, MissingAndMalformedFiles) {
  expect_error("name: [unclosed\n", "line", "malformed YAML");
  expect_error("name: a\n  bad: indentation\n robot: x\n", "line", "malformed YAML");
  expect_error("- just\n- a list\n", "(top level)", "expected a mapping");
  expect_error("", "(top level)", "found nothing");
  try {
    parse_job_file("/nonexistent/job.yaml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(e.detail.find("not found"), std::string::npos);
  }
}

TEST(JobFile, RequiredKeysAndUnknownKeys) {
  expect_error("robot: {model: elbow3}\ntask: {points: data/pts.csv}\n", "name", "missing required key");
  expect_error("name: a\ntask: {points: data/pts.csv}\n", "robot", "missing required key");
  expect_error("name: a\nrobot: {payload: 1}\ntask: {points: data/pts.csv}\n", "robot.model",
               "missing required");
  expect_error("name: a\nrobot: {model: elbow3}\n", "task", "missing required key");
  expect_error("name: a\nrobot: {model: elbow3}\ntask: {tour: open}\n", "task.points", "missing required");
  expect_error(kMinimal + "colour: red\n", "colour (line 6)", "unknown key 'colour'");
  expect_error(kMinimal + "transfer:\n  grid: 40\n  gird: 50\n", "transfer.gird (line 8)", "unknown key");
  expect_error(kMinimal + "output: {dir: a, cahce: b}\n", "output.cahce", "expected one of: dir, cache");
  expect_error(kMinimal + "sequence: {seed: 1, seed: 2}\n", "sequence.seed", "appears twice");
  expect_error(kMinimal + "obstacles:\n  - torus: {}\n", "obstacles[0].torus (line 7)", "unknown key");
  expect_error(kMinimal + "obstacles:\n  - plane: {normal: [1, 0, 0]}\n", "obstacles[0].plane.point",
               "missing");
}

TEST(JobFile, RobotErrors) {
  const std::string tail = "task: {points: data/pts.csv}\n";
  expect_error("name: a\nrobot: {model: ur5}\n" + tail, "robot.model (line 2)",
               "expected a preset (elbow3, puma560, puma560_6dof)");
  expect_error("name: a\nrobot: {model: missing.urdf}\n" + tail, "robot.model", "URDF file not found");
  expect_error("name: a\nrobot: {model: elbow3, joints: [a, b, c]}\n" + tail, "robot.joints",
               "URDF models only");
  expect_error("name: a\nrobot: {model: elbow3, torque_limits: [1, 0, 1]}\n" + tail, "robot.torque_limits[1]",
               "expected a bound > 0, found 0");
  expect_error("name: a\nrobot: {model: elbow3, torque_limits: [1, -3, 1]}\n" + tail, "torque_limits[1]",
               "> 0");
  expect_error("name: a\nrobot: {model: elbow3, velocity_limits: [1, 2]}\n" + tail, "robot.velocity_limits",
               "expected a list of one number per joint (3 to 7), found a list of 2 items");
  expect_error("name: a\nrobot: {model: elbow3, torque_limits: [1, .nan, 1]}\n" + tail, "torque_limits[1]",
               "expected a finite number, found '.nan'");
  expect_error("name: a\nrobot: {model: elbow3, torque_limits: [1, .inf, 1]}\n" + tail, "torque_limits[1]",
               "finite");
  expect_error("name: a\nrobot: {model: elbow3, torque_limits: [1, big, 1]}\n" + tail, "torque_limits[1]",
               "expected a number, found 'big'");
  expect_error("name: a\nrobot: {model: elbow3, position_limits: [[0, 1], [2, 1], [0, 1]]}\n" + tail,
               "robot.position_limits[1]", "lower < upper");
  expect_error("name: a\nrobot: {model: elbow3, position_limits: [[0, 1], [0, 1]]}\n" + tail,
               "robot.position_limits", "one [lower, upper] pair (rad) per joint (3 to 7)");
  expect_error("name: a\nrobot: {model: elbow3, friction: {viscous: [0, -1, 0]}}\n" + tail,
               "robot.friction.viscous[1]", ">= 0");
  expect_error("name: a\nrobot: {model: elbow3, friction: {dry: [0, 1, 0]}}\n" + tail, "robot.friction.dry",
               "unknown key");
  expect_error("name: a\nrobot: {model: elbow3, payload: -1}\n" + tail, "robot.payload", ">= 0");
}

TEST(JobFile, UrdfJointErrors) {
  JobDir dir;
  std::ofstream(dir.path / "arm.urdf") << "<robot name='x'/>\n";
  auto parse = [&](const std::string& robot) {
    return parse_job_file(
        dir.write("name: a\nrobot: {model: arm.urdf, " + robot + "}\ntask: {points: data/pts.csv}\n"));
  };
  EXPECT_THROW(parse("joints: [a, b]"), InputError);
  EXPECT_THROW(parse("joints: [a, b, a]"), InputError);
  EXPECT_THROW(parse("joints: [a, b, c], locked: {b: 0}"), InputError);
  EXPECT_THROW(parse("locked: {d: nan}"), InputError);
  EXPECT_EQ(parse("joints: [a, b, c], locked: {d: 0.1}").robot.locked.at("d"), 0.1);
}

TEST(JobFile, TaskErrors) {
  const std::string head = "name: a\nrobot: {model: elbow3}\n";
  expect_error(head + "task: {points: nope.csv}\n", "task.points (line 3)", "point file not found");
  expect_error(head + "task: {points: [[1, 0, 0]]}\n", "task.points", "at least 2 points, found 1");
  expect_error(head + "task: {points: [[1, 0, 0], [1, 0]]}\n", "task.points[1]", "3 numbers");
  expect_error(head + "task:\n  points:\n    - [1, 0, 0]\n    - [1, 1, 0]\n    - [1, 0, 0.0000000000001]\n",
               "task.points", "points 0 and 2 (0-based) coincide");
  expect_error(head + "task: {points: data/pts.csv, tour: round}\n", "task.tour", "expected closed or open");
  expect_error(head + "task: {points: data/pts.csv, start: 3}\n", "task.start", "in [0, 2], found 3");
  expect_error(head + "task: {points: data/pts.csv, start: -1}\n", "task.start", "0-based point index");
  expect_error(head + "task: {points: data/pts.csv, start: first}\n", "task.start", "home or a 0-based");
  expect_error(head + "task: {points: data/pts.csv, ik: elbow_up}\n", "task.ik", "found 'elbow_up'");
  expect_error(head + "task: {points: data/pts.csv, ik: [front_up, all]}\n", "task.ik[1]", "found 'all'");
  expect_error(head + "task: {points: data/pts.csv, ik: [front_up, front_up]}\n", "task.ik[1]", "twice");
  expect_error(head + "task: {points: data/pts.csv, ik: []}\n", "task.ik", "expected all");
  expect_error(head + "task: {points: data/pts.csv, plane_tolerance: -1e-6}\n", "task.plane_tolerance", ">= 0");
  expect_error(head + "task: {points: data/pts.csv, plane_tolerance: 0.01}\n", "task.plane_tolerance",
               "expected a distance <= 0.001 m");
  expect_error(head + "task: {points: data/pts.csv, plane_tolerance: tiny}\n", "task.plane_tolerance",
               "expected a number");
  JobDir dir;
  std::ofstream(dir.path / "bad.csv") << "x,y,z\n1,2\n";
  EXPECT_THROW(parse_job_file(dir.write(head + "task: {points: bad.csv}\n")), InputError);
}

TEST(JobFile, ObstacleTransferSequenceOutputErrors) {
  expect_error(kMinimal + "obstacles: {plane: {}}\n", "obstacles", "expected a list");
  expect_error(kMinimal + "obstacles:\n  - plane: {point: [1, 0, 0], normal: [0, 0, 0]}\n",
               "obstacles[0].plane.normal (line 7)", "nonzero normal");
  expect_error(kMinimal + "obstacles:\n  - plane: {point: [1, 0, 0], normal: [1, 0, 0], clearance: -0.1}\n",
               "obstacles[0].plane.clearance", ">= 0");
  expect_error(kMinimal + "transfer: {grid: 1}\n", "transfer.grid", "integer >= 2, found 1");
  expect_error(kMinimal + "transfer: {grid: 50.5}\n", "transfer.grid", "expected an integer, found '50.5'");
  expect_error(kMinimal + "transfer: {optimize_path: maybe}\n", "transfer.optimize_path", "true or false");
  expect_error(kMinimal + "transfer: {starts: 0}\n", "transfer.starts", ">= 1");
  expect_error(kMinimal + "transfer: {check_factor: 0}\n", "transfer.check_factor", ">= 1");
  expect_error(kMinimal + "transfer: {tolerance: 0}\n", "transfer.tolerance", "> 0");
  expect_error(kMinimal + "transfer: {max_iterations: -5}\n", "transfer.max_iterations", ">= 1");
  expect_error(kMinimal + "transfer: {optimizer: newton}\n", "transfer.optimizer (line 6)", "expected slsqp");
  // The optimisers that were measured against the default are not job modes (docs/path_optimisers.md).
  for (const char* measured : {"pattern", "ipopt", "mma", "ccsaq", "cobyla", "pattern+slsqp"})
    expect_error(kMinimal + "transfer: {optimizer: '" + measured + "'}\n", "transfer.optimizer (line 6)",
                 "unknown path optimizer '" + std::string(measured) + "' (expected slsqp;");
  expect_error(kMinimal + "transfer: {optimizer: [pattern]}\n", "transfer.optimizer", "expected a string");
  expect_error(kMinimal + "sequence: {islands: 0}\n", "sequence.islands", ">= 1");
  expect_error(kMinimal + "sequence: {population: 1}\n", "sequence.population", ">= 2");
  expect_error(kMinimal + "sequence: {population: 4, migrants: 4}\n", "sequence.migrants",
               "migrants < population");
  expect_error(kMinimal + "sequence: {population: 2}\n", "sequence.population", "migrants < population");
  expect_error(kMinimal + "sequence: {time_limit: 0}\n", "sequence.time_limit", "> 0");
  expect_error(kMinimal + "sequence: {target_gap: -0.01}\n", "sequence.target_gap", ">= 0");
  expect_error(kMinimal + "sequence: {target_gap: 5}\n", "sequence.target_gap", "fraction in [0, 1]");
  expect_error(kMinimal + "sequence: {target_gap: 1%}\n", "sequence.target_gap", "expected a number");
  expect_error(kMinimal + "sequence: {seed: -1}\n", "sequence.seed", "[0, 2^64)");
  expect_error(kMinimal + "output: {trajectory_rate: -500}\n", "output.trajectory_rate", "> 0");
  expect_error(kMinimal + "output: {dir: [a]}\n", "output.dir", "expected a string");
  expect_error("name: ../up\nrobot: {model: elbow3}\ntask: {points: data/pts.csv}\n", "name",
               "directory name");
}

// ---- six-axis keys: robot.tool, task.normal, task.tool_rotation, CSV normals ------------------

TEST(JobFile, ToolNormalAndToolRotationAreRead) {
  JobDir dir;
  std::ofstream(dir.path / "data" / "normals.csv") << "x,y,z,nx,ny,nz\n1,0,0.5,-2,0,0\n1,0.2,0.5,-1,0,1\n";
  const JobConfig job = parse_job_file(dir.write(
      "name: t\nrobot: {model: puma560_6dof, tool: {length_m: 0.15}}\n"
      "task: {points: data/normals.csv, normal: [0, 0, 2], tool_rotation: {step_deg: 45, min_deg: -90, max_deg: 90}}\n"));
  EXPECT_EQ(job.robot.tool_offset, Vec3(0, 0, 0.15));
  ASSERT_EQ(job.task.normals.size(), 2u);
  EXPECT_EQ(job.task.normals[0], Vec3(-1, 0, 0));
  EXPECT_NEAR((job.task.normals[1] - Vec3(-1, 0, 1) / std::sqrt(2.0)).norm(), 0.0, 1e-15);
  EXPECT_EQ(*job.task.normal, Vec3(0, 0, 1));
  EXPECT_EQ(job.task.tool_rotation.angles(), (std::vector<double>{-90, -45, 0, 45, 90}));
  const JobConfig offset = parse_job_file(
      dir.write(kMinimal + "  tool_rotation: {angles_deg: [0, 90, -90]}\n", "offset.yaml"));
  EXPECT_EQ(offset.task.tool_rotation.angles(), (std::vector<double>{0, 90, -90}));
  const JobConfig tool = parse_job_file(dir.write(
      "name: t\nrobot: {model: elbow3, tool: {offset_m: [0.01, 0, 0.2]}}\ntask: {points: data/pts.csv}\n", "o.yaml"));
  EXPECT_EQ(tool.robot.tool_offset, Vec3(0.01, 0, 0.2));
}

TEST(JobFile, ToolRotationDefaultsToTwelveStepsOfAWholeTurn) {
  const ToolRotation d = default_job().task.tool_rotation;
  std::vector<double> twelve;
  for (int k = 0; k < 12; ++k) twelve.push_back(30.0 * k);
  EXPECT_EQ(d.angles(), twelve);
  ToolRotation t;
  t.step_deg = 7;  // 360 is no multiple of 7: the last angle is 357
  EXPECT_EQ(t.angles().size(), 52u);
  EXPECT_EQ(t.angles().back(), 357.0);
  t.step_deg = 360;
  EXPECT_EQ(t.angles(), std::vector<double>{0});
  t = ToolRotation{};
  t.min_deg = 10;
  t.max_deg = 10;  // a single angle
  EXPECT_EQ(t.angles(), std::vector<double>{10});
}

TEST(JobFile, DescribeRoundTripsTheSixAxisKeys) {
  JobDir dir;
  std::ofstream(dir.path / "data" / "normals.csv") << "x,y,z,nx,ny,nz\n1,0,0.5,-1,0,0\n1,0.2,0.5,-1,0,0\n";
  for (const std::string& text :
       {std::string("name: t\nrobot: {model: puma560_6dof, tool: {length_m: 0.15}}\n"
                    "task: {points: data/normals.csv, normal: [0, 0, 2], tool_rotation: {step_deg: 45, max_deg: 90}}\n"),
        std::string("name: t\nrobot: {model: puma560_6dof, tool: {offset_m: [0, 0.1, 0.2]}}\n"
                    "task: {points: data/normals.csv, tool_rotation: {angles_deg: [15, -30]}}\n")}) {
    const JobConfig a = parse_job_file(dir.write(text));
    const std::string described = describe_job(a);
    const JobConfig b = parse_job_file(dir.write(described, "described.yaml"));
    EXPECT_EQ(describe_job(b), described) << described;
    EXPECT_EQ(b.robot.tool_offset, a.robot.tool_offset);
    EXPECT_EQ(b.task.normals, a.task.normals);
    EXPECT_EQ(b.task.normal, a.task.normal);
    EXPECT_EQ(b.task.tool_rotation.angles(), a.task.tool_rotation.angles());
  }
}

TEST(JobFile, SixAxisKeyErrorsNameTheKey) {
  const std::string robot = "name: t\nrobot:\n  model: puma560_6dof\n";
  const std::string task = "task:\n  points: data/pts.csv\n";
  expect_error(robot + "  tool: {length_m: -0.1}\n" + task, "robot.tool.length_m", "expected a number >= 0");
  expect_error(robot + "  tool: {length_m: 0.1, offset_m: [0, 0, 0.1]}\n" + task, "robot.tool", "found both");
  expect_error(robot + "  tool: {}\n" + task, "robot.tool", "found neither");
  expect_error(robot + "  tool: {length: 0.1}\n" + task, "robot.tool.length", "unknown key");
  expect_error(robot + "  tool: {offset_m: [0, 0]}\n" + task, "robot.tool.offset_m", "list of 3 numbers");
  expect_error(robot + "  tool: {length_m: 150}\n" + task, "robot.tool.length_m", "at most 5 m");
  expect_error(robot + task + "  normal: [0, 0, 0]\n", "task.normal", "nonzero direction");
  expect_error(robot + task + "  normal: [0, 1]\n", "task.normal", "list of 3 numbers");
  expect_error(robot + task + "  tool_rotation: {step_deg: 0}\n", "task.tool_rotation.step_deg", "> 0");
  expect_error(robot + task + "  tool_rotation: {step_deg: 400}\n", "task.tool_rotation.step_deg", "<= 360");
  expect_error(robot + task + "  tool_rotation: {step_deg: 0.5}\n", "task.tool_rotation.step_deg", "at most 360 rotations");
  expect_error(robot + task + "  tool_rotation: {min_deg: 90, max_deg: 0}\n", "task.tool_rotation.max_deg", "min_deg <= max_deg");
  expect_error(robot + task + "  tool_rotation: {min_deg: -360, max_deg: 360}\n", "task.tool_rotation.max_deg", "whole turn");
  expect_error(robot + task + "  tool_rotation: {max_deg: 1000}\n", "task.tool_rotation.max_deg", "[-360, 360]");
  expect_error(robot + task + "  tool_rotation: {angles_deg: []}\n", "task.tool_rotation.angles_deg", "1 to 360 angles");
  expect_error(robot + task + "  tool_rotation: {angles_deg: [0, 360]}\n", "task.tool_rotation.angles_deg[1]", "listed twice");
  expect_error(robot + task + "  tool_rotation: {angles_deg: [0], step_deg: 30}\n", "task.tool_rotation.step_deg",
               "angles_deg lists the rotations itself");
  expect_error(robot + task + "  tool_rotation: {step: 30}\n", "task.tool_rotation.step", "unknown key");
  expect_error(robot + task + "  tool_rotation: 30\n", "task.tool_rotation", "expected a mapping");
}

TEST(JobFile, ArmBranchesAllowTheirWristBranches) {
  IkSelection ik;  // front_up
  EXPECT_TRUE(ik.allows("front_up"));
  EXPECT_TRUE(ik.allows("front_up_flip"));
  EXPECT_TRUE(ik.allows("front_up_noflip"));
  EXPECT_FALSE(ik.allows("front_upper"));
  EXPECT_FALSE(ik.allows("front_down_flip"));
  EXPECT_FALSE(ik.allows("front"));
}
