// The MPI message layout (engine/mpi/wire.*): every record a rank sends comes back bit for bit,
// and a message cut short or with a damaged count is a WireError, never a crash or a huge
// allocation. Only built into the MPI build, where engine/mpi/ is compiled.
#include <gtest/gtest.h>

#ifdef ROBOTOUR_WITH_MPI

#include <atomic>
#include <cstring>
#include <type_traits>

#include "engine/mpi/wire.hpp"
#include "io/cache_key.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/tour/ga/ga_fields.hpp"
#include "solvers/tour/ga/ga_island.hpp"
#include "solvers/transfer/transfer_fields.hpp"

namespace robotour {
namespace {

// A result whose every field differs from its default, so that a field dropped by the wire
// shows up as a mismatch.
TransferResult distinct_result() {
  TransferResult r;
  r.time = 0.731;
  r.straight_time = 0.912;
  r.solve_seconds = 0.0042;
  r.path_length = 1.25;
  r.angular_travel = 2.5;
  r.alpha = 1.000001;
  r.max_torque_ratio = 0.99999;
  r.max_velocity_ratio = 0.75;
  r.slopes = slope_values({0.1, -0.2, 0.3, -0.4, 0.5, -0.6});
  r.status = TransferStatus::fallback;
  r.iterations = 17;
  r.evaluations = 311;
  r.message = "start 2 crossed plane 1";
  r.via = joint_values({0.7, -0.8, 0.9});
  r.via_slopes = slope_values({1.1, -1.2, 1.3, -1.4, 1.5, -1.6});
  return r;
}

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

TEST(Wire, TransferResultRoundTripsEveryFieldOfItsTable) {
  const TransferResult sent = distinct_result();
  wire::Writer w;
  wire::put(w, sent);
  wire::Reader r(w.bytes());
  const TransferResult got = wire::get_transfer_result(r);
  EXPECT_TRUE(r.at_end());
  const TransferResult defaults;
  auto equal = [](const auto& x, const auto& y) {  // Eigen's == does not compare sizes
    if constexpr (requires { x.size(); }) return x.size() == y.size() && x == y;
    else return x == y;
  };
  for_each_transfer_field([&](const auto& field) {
    EXPECT_TRUE(equal(got.*field.member, sent.*field.member)) << field.name;
    EXPECT_FALSE(equal(sent.*field.member, defaults.*field.member)) << field.name << ": make the test value distinct";
  });
}

TEST(Wire, RobotObstaclesSettingsAndTourProblemRoundTrip) {
  RobotModel model = make_puma560(Vec3(0.1, 0.2, 0.3));
  model.add_payload(1.5);
  model.guarded_points = {Vec3(0.01, 0.02, 0.03), Vec3(0, 0, -0.1)};  // travels, or the fingerprints differ
  std::vector<PlaneObstacle> obstacles(2);
  obstacles[1] = {Vec3(1, 2, 3), Vec3(0, 0, 1), 0.02};
  TransferSettings settings;
  settings.starts = 7;
  settings.tolerance = 3e-7;
  TourProblem problem;
  problem.cost = Eigen::MatrixXd::Random(5, 5);
  problem.cluster = {0, 0, 1, 2, 2};
  problem.closed = false;
  problem.start_cluster = 1;
  GaSettings ga;
  ga.islands = 3;
  ga.seed = 99;
  ga.target_cost = 12.5;
  ga.target_gap = 0.005;
  ga.lower_bound = 11.75;

  wire::Writer w;
  wire::put(w, model);
  wire::put(w, CellModel{obstacles, nullptr});
  wire::put(w, settings);
  wire::put(w, problem);
  wire::put(w, ga);
  wire::Reader r(w.bytes());
  EXPECT_EQ(wire::get_robot_model(r).fingerprint(), model.fingerprint());
  const CellModel cell = wire::get_cell(r, model);
  EXPECT_FALSE(cell.checks_collision());
  const std::vector<PlaneObstacle>& o = cell.planes;
  ASSERT_EQ(o.size(), 2u);
  EXPECT_EQ(o[1].point, obstacles[1].point);
  EXPECT_EQ(o[1].normal, obstacles[1].normal);
  EXPECT_EQ(o[1].clearance, obstacles[1].clearance);
  EXPECT_TRUE(same_bits(wire::get_transfer_settings(r), settings));
  const TourProblem p = wire::get_tour_problem(r);
  EXPECT_EQ(p.cost, problem.cost);
  EXPECT_EQ(p.cluster, problem.cluster);
  EXPECT_EQ(p.closed, problem.closed);
  EXPECT_EQ(p.start_cluster, problem.start_cluster);
  const GaSettings g = wire::get_ga_settings(r);
  EXPECT_EQ(g.islands, 3);
  EXPECT_EQ(g.seed, 99u);
  EXPECT_EQ(g.target_cost, 12.5);
  EXPECT_EQ(g.target_gap, 0.005);
  EXPECT_EQ(g.lower_bound, 11.75);
  EXPECT_EQ(g.population, ga.population);
  EXPECT_TRUE(r.at_end());
}

// Every setting of the GaSettings table travels (the table is the wire's list), each set to a
// value other than its default; the process-local members stay behind.
TEST(Wire, GaSettingsRoundTripEveryFieldOfItsTable) {
  const GaSettings defaults;
  GaSettings sent;
  int k = 0;
  for_each_ga_setting_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    sent.*field.member = static_cast<T>(defaults.*field.member == T(100 + k) ? 200 + k : 100 + k);
    ++k;
  });
  const std::atomic<bool> flag{false};
  sent.stop = &flag;
  sent.on_epoch = [](int, double, double) {};
  wire::Writer w;
  wire::put(w, sent);
  wire::Reader r(w.bytes());
  const GaSettings got = wire::get_ga_settings(r);
  EXPECT_TRUE(r.at_end());
  for_each_ga_setting_field([&](const auto& field) {
    EXPECT_NE(sent.*field.member, defaults.*field.member) << field.name << ": make the test value distinct";
    EXPECT_EQ(got.*field.member, sent.*field.member) << field.name;
  });
  EXPECT_EQ(got.stop, nullptr);
  EXPECT_FALSE(got.on_epoch);
  EXPECT_EQ(got.exchange, nullptr);
}

TEST(Wire, ToursAndGenomesRoundTrip) {
  const std::vector<Tour> tours = {{{2, 0, 1}, {5, 0, 3}, 4.25}, {{}, {}, 0.0}};
  const std::vector<Genome> genomes = {{{1, 2, 3, 0}, 7.5}};
  wire::Writer w;
  wire::put(w, tours);
  wire::put(w, genomes);
  wire::Reader r(w.bytes());
  const std::vector<Tour> t = wire::get_tours(r);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].order, tours[0].order);
  EXPECT_EQ(t[0].nodes, tours[0].nodes);
  EXPECT_EQ(t[0].cost, 4.25);
  const std::vector<Genome> g = wire::get_genomes(r);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].tour, genomes[0].tour);
  EXPECT_EQ(g[0].cost, 7.5);
  EXPECT_TRUE(r.at_end());
}

TEST(Wire, EveryTruncationOfAMessageIsAWireError) {
  wire::Writer w;
  wire::put(w, distinct_result());
  wire::put(w, std::vector<Tour>{{{2, 0, 1}, {5, 0, 3}, 4.25}});
  const wire::Bytes whole = w.bytes();
  for (std::size_t n = 0; n < whole.size(); ++n) {
    const wire::Bytes cut(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(n));
    wire::Reader r(cut);
    EXPECT_THROW(
        {
          wire::get_transfer_result(r);
          wire::get_tours(r);
        },
        wire::WireError)
        << "cut at " << n << " of " << whole.size() << " bytes";
  }
}

TEST(Wire, ADamagedListCountIsAWireErrorNotAnAllocation) {
  wire::Writer w;
  w.pod<std::uint64_t>(std::uint64_t{1} << 60);  // a list of 2^60 tours in a few bytes
  wire::Reader r(w.bytes());
  EXPECT_THROW(wire::get_tours(r), wire::WireError);
}

// A robot cell travels whole: solids with their poses, a mesh, link shapes, settings and the
// pairs left by the allowed-collision matrix; the receiver's cache context is the sender's.
TEST(Wire, RobotCellRoundTrip) {
  const RobotModel model = make_elbow3();
  Cell cell;
  cell.planes = {PlaneObstacle{Vec3(0.1, 0.2, 0.3), Vec3(0, 0, 1), 0.01}};
  cell.settings = {true, true, 0.004, {{"fore", "upper"}}};
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  mesh->triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  mesh->closed = true;
  mesh->source = "tetra.stl";
  cell.obstacles.push_back({"mesh tetra.stl", std::shared_ptr<const TriangleMesh>(mesh), Pose{Mat3::Identity(), Vec3(1, 1, 0)}});
  cell.obstacles.push_back({"box 2", Box{Vec3(0.1, 0.2, 0.3)}, Pose{rotation_from_rpy(Vec3(0.1, 0.2, 0.3)), Vec3(0, 1, 0)}});
  cell.links.push_back({"upper", 1, Cylinder{0.05, 0.4}, Pose{}});
  cell.links.push_back({"fore", 2, Sphere{0.04}, Pose{Mat3::Identity(), model.tip}});
  cell.links.push_back({"base", kBaseBody, Box{Vec3(0.2, 0.2, 0.1)}, Pose{}});
  const CellModel sent{cell.planes, std::make_shared<const CollisionModel>(model, cell, allowed_collision_pairs(model, cell, 50, 3))};
  wire::Writer w;
  wire::put(w, sent);
  wire::Reader r(w.bytes());
  const CellModel got = wire::get_cell(r, model);
  EXPECT_TRUE(r.at_end());
  ASSERT_TRUE(got.checks_collision());
  const TransferSettings settings;
  EXPECT_EQ(make_cell_cache_context("elbow3", model.fingerprint(), got, settings).canonical,
            make_cell_cache_context("elbow3", model.fingerprint(), sent, settings).canonical);
  EXPECT_EQ(got.collision->pairs().size(), sent.collision->pairs().size());
}

}  // namespace
}  // namespace robotour

#else

TEST(Wire, NeedsTheMpiBuild) { GTEST_SKIP() << "engine/mpi/ is only compiled with ROBOTOUR_MPI"; }

#endif
