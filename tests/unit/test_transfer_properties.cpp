// Properties of the transfer solver that hold by construction and must stay so:
//   - more effort is never worse: a larger `starts` or `max_iterations` never gives a slower
//     verified time (the starts of a smaller setting are a prefix of a larger one's, and every
//     start's result competes);
//   - without friction T(a→b) = T(b→a), in the solver and in `robotour transfer` (3 and 6 joints);
//   - start_tolerance and same_basin_distance steer the search (each changes the work done).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "solvers/robot/presets.hpp"
#include "solvers/transfer/transfer_solver.hpp"
#include "tests/support/paper8_fixture.hpp"

using namespace robotour;

namespace {

// Pairs of the paper8 task on its work plane (the plane is active on every one of them).
std::vector<std::pair<Vec3, Vec3>> plane_pairs() {
  const auto q = test_support::paper8_configurations();
  return {{q[0], q[3]}, {q[3], q[0]}, {q[1], q[6]}, {q[2], q[4]}, {q[5], q[7]}, {q[7], q[1]}};
}

TransferResult solve_with(int starts, int max_iterations, const Vec3& qa, const Vec3& qb) {
  TransferSettings s;
  s.starts = starts;
  s.max_iterations = max_iterations;
  TransferSolver solver(make_elbow3(), {test_support::paper8_work_plane()}, s);
  return solver.solve(qa, qb);
}

std::string run_command(const std::string& command) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return out;
  std::array<char, 4096> buf;
  while (fgets(buf.data(), buf.size(), pipe.get())) out += buf.data();
  return out;
}

double json_time(const std::string& json) {
  const auto at = json.find("\"time\":");
  if (at == std::string::npos) return -1.0;
  return std::stod(json.substr(at + 7));
}

}  // namespace

// The search settings of the job file reach the solver: a start run to a looser tolerance takes
// fewer evaluations, and a same-basin distance spanning the box polishes only the first
// promising start (fewer evaluations than polishing every one).
TEST(TransferProperties, StartToleranceAndSameBasinDistanceSteerTheSearch) {
  auto evaluations = [](auto&& change) {
    long total = 0;
    for (const auto& [qa, qb] : plane_pairs()) {
      TransferSettings s;
      change(s);
      TransferSolver solver(make_elbow3(), {test_support::paper8_work_plane()}, s);
      const TransferResult r = solver.solve(qa, qb);
      EXPECT_TRUE(std::isfinite(r.time));
      total += r.evaluations;
    }
    return total;
  };
  EXPECT_LT(evaluations([](TransferSettings& s) { s.start_tolerance = 1e-2; }),
            evaluations([](TransferSettings& s) { s.start_tolerance = 1e-5; }));
  EXPECT_LT(evaluations([](TransferSettings& s) { s.same_basin_distance = 2.0; }),
            evaluations([](TransferSettings& s) { s.same_basin_distance = 1e-9; }));
}

TEST(TransferProperties, MoreStartsAreNeverSlower) {
  const TransferSettings defaults;
  for (const auto& [qa, qb] : plane_pairs()) {
    double previous = solve_with(1, defaults.max_iterations, qa, qb).time;
    for (int starts = 2; starts <= defaults.starts + 3; ++starts) {
      const double t = solve_with(starts, defaults.max_iterations, qa, qb).time;
      EXPECT_LE(t, previous) << starts << " starts";
      previous = t;
    }
  }
}

TEST(TransferProperties, MoreIterationsAreNeverSlower) {
  const TransferSettings defaults;
  for (const auto& [qa, qb] : plane_pairs()) {
    const double base = solve_with(defaults.starts, defaults.max_iterations, qa, qb).time;
    for (int factor : {2, 4}) EXPECT_LE(solve_with(defaults.starts, factor * defaults.max_iterations, qa, qb).time, base);
  }
}

TEST(TransferProperties, FrictionlessTransfersAreSymmetricInBothDirections) {
  TransferSolver solver(make_elbow3(), {test_support::paper8_work_plane()}, TransferSettings{});
  for (const auto& [qa, qb] : plane_pairs()) {
    const TransferResult fwd = solver.solve(qa, qb), back = solver.solve(qb, qa);
    ASSERT_TRUE(is_feasible(fwd.status)) << fwd.message;
    EXPECT_NEAR(back.time / fwd.time, 1.0, 1e-9);
    EXPECT_EQ(back.slopes, HermitePath::reversed_slopes(fwd.slopes));
  }
}

// A pair once reported as 0.53060 s one way and 0.52456 s the other (docs/transfer.md, "Symmetry").
TEST(TransferProperties, CommandLineTransferIsSymmetric) {
  const std::string bin = ROBOTOUR_BINARY;
  const std::string a = "0.1,-0.4,0.9", b = "0.9,0.3,-0.2";
  const double fwd = json_time(run_command(bin + " transfer --robot elbow3 --qa " + a + " --qb " + b + " --grid 100 --json"));
  const double back = json_time(run_command(bin + " transfer --robot elbow3 --qa " + b + " --qb " + a + " --grid 100 --json"));
  ASSERT_GT(fwd, 0.0);
  EXPECT_NEAR(back / fwd, 1.0, 1e-9) << fwd << " vs " << back;
}

// The six-joint PUMA 560 from the command line: six angles per end, twelve slopes, a verified
// time within the bounds, the same time both ways; three angles are refused (exit 2).
TEST(TransferProperties, CommandLineSixJointTransfer) {
  const std::string bin = ROBOTOUR_BINARY;
  const std::string a = "0.2,0.6,-1.9,0.4,0.5,-0.3", b = "1.1,0.9,-2.4,-0.6,1.1,0.8";
  const std::string common = " transfer --robot puma560_6dof --grid 50 --json";
  const nlohmann::json fwd = nlohmann::json::parse(run_command(bin + common + " --qa " + a + " --qb " + b));
  const nlohmann::json back = nlohmann::json::parse(run_command(bin + common + " --qa " + b + " --qb " + a));
  EXPECT_EQ(fwd["qa"].size(), 6u);
  EXPECT_EQ(fwd["slopes"].size(), 12u);
  EXPECT_EQ(fwd["status"], "optimal");
  const double t = fwd["time"].get<double>();
  EXPECT_GT(t, 0.0);
  EXPECT_LE(t, fwd["straight_time"].get<double>());
  EXPECT_LE(fwd["max_torque_ratio"].get<double>(), 1.0 + 1e-9);
  EXPECT_LE(fwd["max_velocity_ratio"].get<double>(), 1.0 + 1e-9);
  EXPECT_NEAR(back["time"].get<double>() / t, 1.0, 1e-9);
  const int status = std::system((bin + " transfer --robot puma560_6dof --qa 0,0,0 --qb 1,1,1 > /dev/null 2>&1").c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << status;
}
