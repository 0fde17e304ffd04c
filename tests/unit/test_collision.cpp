// Whole-arm collision (docs/collision.md): FCL's distances against closed forms, the allowed pairs,
// and the continuous check of a path checked by a second method — spheres on the links against
// boxes, whose distance has a closed form, sampled far more densely than the certificate steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "solvers/collision/collision_model.hpp"
#include "solvers/collision/continuous_check.hpp"
#include "solvers/collision/segment_distance.hpp"
#include "solvers/robot/kinematics.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/transfer/trajectory_sampler.hpp"
#include "solvers/transfer/transfer_refiner.hpp"
#include "solvers/transfer/transfer_solver.hpp"
#include "tests/support/cell_ur5_geometry.hpp"

using namespace robotour;

namespace {

// Distance from x to an axis-aligned box centred at c with edges `size`, the closed form.
double box_distance(const Vec3& x, const Vec3& c, const Vec3& size) {
  const Vec3 d = ((x - c).cwiseAbs() - 0.5 * size).cwiseMax(0.0);
  return d.norm();
}

Cell sphere_arm_cell(const RobotModel& m, double radius) {
  Cell cell;
  cell.settings.enabled = true;
  cell.settings.self = false;
  // Spheres along the last two bodies: at the elbow joint, halfway out, and at the tip.
  const int last = m.dof() - 1;
  cell.links.push_back({"elbow", last, Sphere{radius}, Pose{}});
  cell.links.push_back({"forearm", last, Sphere{radius}, Pose{Mat3::Identity(), 0.5 * m.tip}});
  cell.links.push_back({"tip", last, Sphere{radius}, Pose{Mat3::Identity(), m.tip}});
  return cell;
}

// The least distance between the spheres of sphere_arm_cell and an axis-aligned box along a path,
// from the closed form at 20,001 samples: the second method the continuous check is held to.
double least_sphere_box_distance(const RobotModel& m, const Cell& cell, const HermitePath& path, const Vec3& centre,
                                 const Vec3& size) {
  RobotData fk;
  double least = 1e9;
  const int last = m.dof() - 1;
  for (int k = 0; k <= 20000; ++k) {
    forward_kinematics(m, fk, path.position(k / 20000.0));
    for (const LinkShape& l : cell.links) {
      const Vec3 x = fk.world_origin[last] + fk.world_rotation[last] * l.pose.translation;
      least = std::min(least, box_distance(x, centre, size) - std::get<Sphere>(l.shape).radius);
    }
  }
  return least;
}

CellObstacle box_obstacle(const Vec3& centre, const Vec3& size) {
  return {"box", Box{size}, Pose{Mat3::Identity(), centre}};
}

// elbow3 with spheres on its last body, and a box on the tip's path halfway along the straight
// joint line from qa to qb.
struct BoxOnTheLine {
  static constexpr double kRadius = 0.03, kClearance = 0.005;
  RobotModel m = make_elbow3();
  Cell cell;
  JointVec qa = joint_values({-0.4, 0.3, 0.6}), qb = joint_values({0.4, 0.3, 0.6});
  Vec3 centre, size = Vec3(0.06, 0.06, 0.06);
};
BoxOnTheLine box_on_the_straight_line() {
  BoxOnTheLine b;
  b.cell = sphere_arm_cell(b.m, BoxOnTheLine::kRadius);
  b.cell.settings.clearance = BoxOnTheLine::kClearance;
  RobotData fk;
  forward_kinematics(b.m, fk, 0.5 * (b.qa + b.qb));
  b.centre = fk.tip;
  b.cell.obstacles.push_back(box_obstacle(b.centre, b.size));
  return b;
}

}  // namespace

TEST(Collision, DistancesMatchClosedForms) {
  const RobotModel m = make_elbow3();
  const JointVec q = joint_values({0.3, -0.2, 0.5});
  RobotData fk;
  forward_kinematics(m, fk, q);
  const int last = m.dof() - 1;
  Cell cell = sphere_arm_cell(m, 0.05);
  // A unit box on the forearm, axis-aligned in the world at (0, 1.5, 0), 1.5 m from a unit box at
  // (0, 4, 0) along y: offsets past 1.99 m are where libccd's GJK over-estimates such distances.
  cell.obstacles.push_back(box_obstacle(Vec3(0, 4, 0), Vec3(1, 1, 1)));
  const Mat3 r = fk.world_rotation[last].transpose();
  cell.links.push_back({"block", last, Box{Vec3(1, 1, 1)}, Pose{r, r * (Vec3(0, 1.5, 0) - fk.world_origin[last])}});
  const CollisionModel model(m, cell, AllowedPairs{});
  CollisionData data(model);
  data.set_configuration(q);
  for (const CollisionPair& p : model.pairs()) {
    const LinkShape& l = cell.links[p.link];
    const Vec3 centre = fk.world_origin[last] + fk.world_rotation[last] * l.pose.translation;
    const PairDistance d = data.distance(p, false);
    if (const auto* s = std::get_if<Sphere>(&l.shape)) {
      EXPECT_NEAR(d.distance, box_distance(centre, Vec3(0, 4, 0), Vec3(1, 1, 1)) - s->radius, 1e-7) << l.link;
      EXPECT_NEAR((d.on_link - d.on_other).norm(), d.distance, 1e-6) << "witness points span the distance";
    } else {
      EXPECT_NEAR(d.distance, 1.5, 1e-7) << "box to box";
    }
  }
}

TEST(Collision, AdjacentBodiesAndListedPairsAreAllowed) {
  const RobotModel m = make_elbow3();
  Cell cell;
  cell.settings.enabled = true;
  cell.links.push_back({"base", kBaseBody, Sphere{0.1}, Pose{}});
  cell.links.push_back({"shoulder", 0, Sphere{0.1}, Pose{}});
  cell.links.push_back({"upper", 1, Sphere{0.1}, Pose{}});
  cell.links.push_back({"fore", 2, Sphere{0.05}, Pose{Mat3::Identity(), m.tip}});
  cell.settings.allow = {{"upper", "base"}};
  const AllowedPairs allowed = allowed_collision_pairs(m, cell, 0, 1);
  EXPECT_TRUE(allowed.allows(0, 2));
  const CollisionModel model(m, cell, allowed);
  // Left: base–fore and shoulder–fore (bodies two apart or more, not listed).
  ASSERT_EQ(model.pairs().size(), 2u);
  for (const CollisionPair& p : model.pairs()) EXPECT_EQ(cell.links[p.other].link, "fore");
  cell.settings.allow = {{"upper", "nosuchlink"}};
  EXPECT_THROW(allowed_collision_pairs(m, cell, 0, 1), std::invalid_argument);
}

TEST(Collision, SamplingAllowsPairsThatNeverMeet) {
  const RobotModel m = make_elbow3();
  Cell cell;
  cell.settings.enabled = true;
  cell.links.push_back({"base", kBaseBody, Sphere{0.05}, Pose{Mat3::Identity(), Vec3(0, 0, -5)}});  // far below
  cell.links.push_back({"fore", 2, Sphere{0.05}, Pose{Mat3::Identity(), m.tip}});
  const AllowedPairs allowed = allowed_collision_pairs(m, cell, 500, 7);
  EXPECT_TRUE(allowed.allows(0, 1)) << "a pair in contact in no sample is allowed";
  EXPECT_EQ(allowed_collision_pairs(m, cell, 500, 7).pairs, allowed.pairs) << "deterministic";
}

// The certificate on random paths past a box, against spheres-to-box closed forms sampled at
// 20,000 points per path: a path it certifies is clear everywhere, and one it rejects comes
// within its margin somewhere (or is rejected where the steps would not end).
TEST(Collision, TheContinuousCheckAgreesWithDenseClosedFormSampling) {
  const RobotModel m = make_elbow3();
  constexpr double kRadius = 0.04, kClearance = 0.01;
  Cell cell = sphere_arm_cell(m, kRadius);
  cell.settings.clearance = kClearance;
  RobotData fk;
  const JointVec q0 = JointVec::Zero(m.dof());
  forward_kinematics(m, fk, q0);
  const Vec3 centre = fk.tip + Vec3(0.05, 0.0, 0.0), size(0.1, 0.3, 0.3);
  cell.obstacles.push_back(box_obstacle(centre, size));
  const CollisionModel model(m, cell, AllowedPairs{});
  ContinuousCheck check(model);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  int certified = 0, rejected = 0;
  for (int trial = 0; trial < 60; ++trial) {
    JointVec qa(3), qb(3);
    for (int j = 0; j < 3; ++j) {
      qa[j] = u(rng);
      qb[j] = u(rng);
    }
    Slopes slopes(6);
    for (int i = 0; i < 6; ++i) slopes[i] = 2 * u(rng);
    const HermitePath path(qa, qb, slopes);
    const ClearanceCheck c = check.check(path);
    const double least = least_sphere_box_distance(m, cell, path, centre, size);
    if (c.clear) {
      ++certified;
      EXPECT_GE(least, kClearance - 1e-9) << "trial " << trial << ": certified but too close";
    } else {
      ++rejected;
      EXPECT_LT(least, kClearance + ContinuousCheck::kMinimumGap + 1e-3)
          << "trial " << trial << ": rejected at s = " << c.s << " although the path keeps " << least;
    }
  }
  EXPECT_GT(certified, 5);
  EXPECT_GT(rejected, 5);
  std::printf("certified %d, rejected %d of 60 paths\n", certified, rejected);
}

// Paths between the same two configurations, checked one after another (the check first looks
// where the last failing one failed) and each on a fresh check: the same verdict on every path, and
// after start_pair the same report of a failure too, whatever the paths checked before.
TEST(Collision, TheCheckReportsAsAFreshOneWhateverItCheckedBefore) {
  const RobotModel m = make_elbow3();
  Cell cell = sphere_arm_cell(m, 0.04);
  cell.settings.clearance = 0.01;
  RobotData fk;
  forward_kinematics(m, fk, JointVec::Zero(m.dof()));
  cell.obstacles.push_back(box_obstacle(fk.tip + Vec3(0.05, 0.0, 0.0), Vec3(0.1, 0.3, 0.3)));
  const CollisionModel model(m, cell, AllowedPairs{});
  ContinuousCheck warm(model);
  const JointVec qa = joint_values({-0.3, 0.1, 0.2}), qb = joint_values({0.3, -0.1, 0.1});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  int failures = 0, reported_elsewhere = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Slopes slopes(6);
    for (int i = 0; i < 6; ++i) slopes[i] = u(rng);
    const HermitePath path(qa, qb, slopes);
    ContinuousCheck fresh(model);
    const ClearanceCheck expected = fresh.check(path);
    const ClearanceCheck seen = warm.check(path);
    EXPECT_EQ(seen.clear, expected.clear) << "trial " << trial;
    if (expected.clear) continue;
    ++failures;
    reported_elsewhere += seen.s != expected.s;
    // A different path first, then a new pair: the report is the fresh one's to the bit.
    warm.check(HermitePath(qa, qb, -slopes));
    warm.start_pair();
    const ClearanceCheck again = warm.check(path);
    EXPECT_EQ(again.s, expected.s) << "trial " << trial;
    EXPECT_EQ(again.margin, expected.margin) << "trial " << trial;
    EXPECT_EQ(again.pair, expected.pair) << "trial " << trial;
  }
  EXPECT_GT(failures, 5);
  // The look at the last failure's place is taken (and so start_pair has something to undo).
  EXPECT_GT(reported_elsewhere, 0);
}

// A 2 mm plate the tool tip crosses between two of 10 samples: a sampled check misses it, the
// continuous check does not.
TEST(Collision, TheContinuousCheckFindsAThinPlateBetweenSamples) {
  const RobotModel m = make_elbow3();
  Cell cell;
  cell.settings.enabled = true;
  cell.settings.self = false;
  cell.links.push_back({"tip", m.dof() - 1, Sphere{0.001}, Pose{Mat3::Identity(), m.tip}});
  const JointVec qa = joint_values({-0.3, 0.2, 0.4}), qb = joint_values({0.3, 0.2, 0.4});
  const HermitePath path(qa, qb, HermitePath::straight_slopes(qa, qb));
  RobotData fk;
  forward_kinematics(m, fk, path.position(0.55));
  const Vec3 mid = fk.tip;
  forward_kinematics(m, fk, path.position(0.56));
  const Vec3 across = (fk.tip - mid).normalized();
  // A plate normal to the motion at s = 0.55, thinner than the tip moves in a tenth of the path.
  CellObstacle plate{"plate", Box{Vec3(0.002, 0.5, 0.5)}, Pose{}};
  Vec3 x = across, y = across.unitOrthogonal(), z = x.cross(y);
  plate.pose.rotation << x, y, z;
  plate.pose.translation = mid;
  cell.obstacles.push_back(plate);
  const CollisionModel model(m, cell, AllowedPairs{});
  ContinuousCheck check(model);
  for (int k = 0; k <= 10; ++k) EXPECT_GT(check.margin_at(path.position(k / 10.0)), 0.0) << "sample " << k;
  const ClearanceCheck c = check.check(path);
  EXPECT_FALSE(c.clear);
  EXPECT_NEAR(c.s, 0.55, 0.01);
}

// A box across the straight line of a transfer: the straight path collides, the optimiser bends
// the path around it (the clearance is a constraint of the search, not only a filter), and the
// reported path keeps the clearance at every one of 20,001 samples of the closed form.
TEST(Collision, ATransferBendsAroundABoxOnItsStraightLine) {
  auto [m, cell, qa, qb, centre, size] = box_on_the_straight_line();
  constexpr double kClearance = BoxOnTheLine::kClearance;
  auto collision = std::make_shared<const CollisionModel>(m, cell, AllowedPairs{});
  TransferSolver solver(m, {}, TransferSettings{}, collision);
  const TransferResult r = solver.solve(qa, qb);
  EXPECT_FALSE(std::isfinite(r.straight_time)) << "the straight line must collide";
  ASSERT_TRUE(std::isfinite(r.time)) << r.message;
  const HermitePath path(qa, qb, r.slopes);
  const double least = least_sphere_box_distance(m, cell, path, centre, size);
  EXPECT_GE(least, kClearance);
  // The sharp grid (as tour refinement runs it in a cell): the same certified path, re-timed, no
  // slower, and its trajectory within every bound.
  TransferRefiner refiner(m, {}, TransferSettings{}, 200, collision);
  const RefinedTransfer refined = refiner.refine(qa, qb, r);
  EXPECT_EQ(refined.result.slopes, r.slopes);
  EXPECT_LE(refined.result.time, r.time);
  EXPECT_TRUE(refined.refined) << "the fine grid verified this transfer no faster: the check below proves little";
  const std::vector<TrajectorySample> samples =
      sample_transfer(m, qa, qb, refined.result, settings_of(refined, TransferSettings{}), 20000.0);
  ASSERT_FALSE(samples.empty());
  EXPECT_NEAR(samples.back().t, refined.result.time, 1e-9);
  for (const TrajectorySample& x : samples)
    for (int j = 0; j < m.dof(); ++j) {
      EXPECT_LE(std::abs(x.tau[j]), m.torque_limits[j] * (1 + 1e-9));
      EXPECT_LE(std::abs(x.qd[j]), m.velocity_limits[j] * (1 + 1e-9));
    }
}

namespace {

// The least distance, from the closed form, along both legs of a detour (or the one path).
double least_distance_of(const RobotModel& m, const Cell& cell, const JointVec& qa, const JointVec& qb,
                         const TransferResult& r, const Vec3& centre, const Vec3& size) {
  if (!r.has_detour()) return least_sphere_box_distance(m, cell, HermitePath(qa, qb, r.slopes), centre, size);
  return std::min(least_sphere_box_distance(m, cell, HermitePath(qa, r.via, r.slopes), centre, size),
                  least_sphere_box_distance(m, cell, HermitePath(r.via, qb, r.via_slopes), centre, size));
}

}  // namespace

// Straight joint lines only (no path optimisation): the line through the box collides, so without
// detours the pair is infeasible; with them the arm goes qa → via → qb on two straight lines,
// stopping at a sampled collision-free configuration. Checked by the closed form on both legs,
// by the trajectory (at rest at the stop, within every bound), and by the mirrored direction.
TEST(Collision, ADetourThroughASampledStopGoesAroundWhatNoSinglePathClears) {
  auto [m, cell, qa, qb, centre, size] = box_on_the_straight_line();
  constexpr double kClearance = BoxOnTheLine::kClearance;
  TransferSettings straight;
  straight.optimize_path = false;

  cell.settings.detour_samples = 0;
  TransferSolver without(m, {}, straight, std::make_shared<const CollisionModel>(m, cell, AllowedPairs{}));
  const TransferResult blocked = without.solve(qa, qb);
  EXPECT_EQ(blocked.status, TransferStatus::infeasible);
  EXPECT_FALSE(blocked.has_detour());

  cell.settings.detour_samples = 8;
  TransferSolver with(m, {}, straight, std::make_shared<const CollisionModel>(m, cell, AllowedPairs{}));
  const TransferResult r = with.solve(qa, qb);
  ASSERT_TRUE(std::isfinite(r.time)) << r.message;
  ASSERT_TRUE(r.has_detour());
  EXPECT_EQ(r.status, TransferStatus::straight);
  EXPECT_EQ(r.via.size(), m.dof());
  EXPECT_GE(least_distance_of(m, cell, qa, qb, r, centre, size), kClearance);
  // Its time is the sum of its legs' verified times.
  const double legs = with.verify(qa, r.via, r.slopes).time + with.verify(r.via, qb, r.via_slopes).time;
  EXPECT_NEAR(r.time, legs, 1e-12 * r.time);

  const std::vector<TrajectorySample> samples = sample_transfer(m, qa, qb, r, straight, 5000.0);
  ASSERT_GT(samples.size(), 2u);
  EXPECT_NEAR(samples.back().t, r.time, 1e-9);
  EXPECT_TRUE(samples.back().q.isApprox(qb, 1e-12));
  bool stopped_at_via = false;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (i > 0) {
      EXPECT_GT(samples[i].t, samples[i - 1].t) << "times must increase (no repeated instant at the stop)";
    }
    if ((samples[i].q - r.via).norm() < 1e-12 && samples[i].qd.norm() < 1e-12) stopped_at_via = true;
    for (int j = 0; j < m.dof(); ++j) {
      EXPECT_LE(std::abs(samples[i].tau[j]), m.torque_limits[j] * (1 + 1e-9));
      EXPECT_LE(std::abs(samples[i].qd[j]), m.velocity_limits[j] * (1 + 1e-9));
    }
  }
  EXPECT_TRUE(stopped_at_via) << "the trajectory must come to rest at the detour's stop";

  // The other direction: the same detour run backwards, to the bit.
  const TransferResult back = with.solve(qb, qa);
  EXPECT_EQ(back.time, r.time);
  EXPECT_EQ(back.via, r.via);
  EXPECT_EQ(mirror_result(back).slopes, r.slopes);
  EXPECT_EQ(mirror_result(back).via_slopes, r.via_slopes);

  // A detour keeps its time under tour refinement (each leg would need its own law).
  TransferRefiner refiner(m, {}, straight, 200, std::make_shared<const CollisionModel>(m, cell, AllowedPairs{}));
  const RefinedTransfer refined = refiner.refine(qa, qb, r);
  EXPECT_FALSE(refined.refined);
  EXPECT_EQ(refined.result.time, r.time);

  // More samples are never slower: a smaller count's candidates are a prefix of a larger one's.
  double previous = std::numeric_limits<double>::infinity();
  for (int samples_tried : {1, 2, 8, 32}) {
    cell.settings.detour_samples = samples_tried;
    TransferSolver solver(m, {}, straight, std::make_shared<const CollisionModel>(m, cell, AllowedPairs{}));
    const double t = solver.solve(qa, qb).time;
    EXPECT_LE(t, previous) << samples_tried << " samples";
    previous = t;
  }
  EXPECT_LE(previous, r.time) << "32 samples against the 8 above";
}

namespace {
// A closed box as 12 triangles (a mesh obstacle with a known shape).
std::shared_ptr<const TriangleMesh> box_mesh(const Vec3& size) {
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = "box.stl";
  for (int corner = 0; corner < 8; ++corner)
    mesh->vertices.push_back(0.5 * Vec3((corner & 1) ? size.x() : -size.x(), (corner & 2) ? size.y() : -size.y(),
                                        (corner & 4) ? size.z() : -size.z()));
  // Two triangles per face, from the corners' bit patterns.
  mesh->triangles = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                     {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  mesh->closed = true;
  return mesh;
}

// A flat square plate of side `side` in its own xy-plane, cut into n × n squares of two triangles:
// a large mesh that the collision model splits into many parts.
std::shared_ptr<const TriangleMesh> plate_mesh(double side, int n) {
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = "plate.stl";
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) mesh->vertices.push_back(Vec3(side * (double(i) / n - 0.5), side * (double(j) / n - 0.5), 0.0));
  auto at = [n](int i, int j) { return i * (n + 1) + j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      mesh->triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      mesh->triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return mesh;
}
}  // namespace

TEST(Collision, SegmentDistanceMatchesDenseSampling) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto point = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  constexpr int kSteps = 400;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 p0 = point(), q0 = point();
    // Every tenth pair degenerate (a point), every tenth parallel: the cases a closed form trips on.
    const Vec3 p1 = trial % 10 == 0 ? p0 : point();
    const Vec3 q1 = trial % 10 == 1 ? Vec3(q0 + 0.7 * (p1 - p0)) : point();
    double sampled = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= kSteps; ++i)
      for (int j = 0; j <= kSteps; ++j) {
        const Vec3 x = p0 + (p1 - p0) * (double(i) / kSteps), y = q0 + (q1 - q0) * (double(j) / kSteps);
        sampled = std::min(sampled, (x - y).norm());
      }
    const double d = segment_distance(p0, p1, q0, q1);
    // Never above a sampled distance, and within the grid's spacing of the sampled least.
    EXPECT_LE(d, sampled + 1e-12) << trial;
    EXPECT_GE(d, sampled - 2.0 * std::sqrt(3.0) * 2.0 / kSteps) << trial;
    EXPECT_NEAR(segment_distance(q0, q1, p0, p1), d, 1e-12) << "symmetric";
  }
  // Closed forms: skew perpendicular lines 1 apart, and collinear segments 0.5 apart end to end.
  EXPECT_NEAR(segment_distance(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, 1), Vec3(0, 1, 1)), 1.0, 1e-15);
  EXPECT_NEAR(segment_distance(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1.5, 0, 0), Vec3(3, 0, 0)), 0.5, 1e-15);
}

namespace {
// Long links and a long bar, where a capsule is far tighter than a sphere, a post and a mesh box.
Cell long_links_cell(const RobotModel& m) {
  const int last = m.dof() - 1;
  Cell cell;
  cell.settings.enabled = true;
  cell.settings.self = true;
  const Mat3 along_tip = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), m.tip.normalized()).toRotationMatrix();
  cell.links.push_back({"forearm", last, Cylinder{0.04, 0.9 * m.tip.norm()}, Pose{along_tip, 0.5 * m.tip}});
  cell.links.push_back({"hand", last, Box{Vec3(0.03, 0.05, 0.2)}, Pose{along_tip, m.tip}});
  cell.links.push_back({"shoulder", 0, Sphere{0.08}, Pose{}});
  cell.obstacles.push_back({"bar", Box{Vec3(1.6, 0.05, 0.05)}, Pose{Mat3::Identity(), Vec3(0.3, 0.4, 0.3)}});
  cell.obstacles.push_back({"post", Cylinder{0.05, 1.2}, Pose{Mat3::Identity(), Vec3(-0.5, -0.3, 0.0)}});
  cell.obstacles.push_back({"mesh box.stl", box_mesh(Vec3(0.3, 0.2, 0.1)), Pose{Mat3::Identity(), Vec3(0.2, -0.6, 0.4)}});
  return cell;
}
}  // namespace

TEST(Collision, BoundingBoundsNeverExceedTheDistance) {
  // At random configurations no pair's cheap bound may exceed FCL's distance (the sweep steps on
  // it without a query), and the capsules must tighten the spheres' bound somewhere.
  const RobotModel m = make_elbow3();
  const CollisionModel model(m, long_links_cell(m), AllowedPairs{});
  CollisionData data(model);
  std::mt19937_64 rng(11);
  int tighter = 0, checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    JointVec q(m.dof());
    for (int j = 0; j < m.dof(); ++j) q[j] = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
    data.set_configuration(q);
    for (const CollisionPair& p : model.pairs()) {
      const double bound = data.distance_lower_bound(p), exact = data.distance(p, false).distance;
      ++checked;
      EXPECT_LE(bound, exact + 1e-9) << model.describe(p) << " at trial " << trial;
      const Vec3 other = p.self ? data.link_centre(p.other) : model.part_sphere(p.other).centre;
      const double other_radius = p.self ? model.link_sphere(p.other).radius : model.part_sphere(p.other).radius;
      const double spheres = (data.link_centre(p.link) - other).norm() - model.link_sphere(p.link).radius - other_radius;
      if (bound > spheres + 0.05) ++tighter;
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(tighter, checked / 10) << "the capsules should tighten the spheres' bound by 5 cm on many pairs";
}

TEST(Collision, APenetrationReadsAsANegativeDistance) {
  // At random configurations of long links crossing a bar, a post and a mesh box, a pair in contact
  // must read as a penetration (≤ 0) when its depth is asked for, whatever the shapes: FCL reports
  // some primitive pairs' depths negated, which read as a clearance would let an optimiser's row
  // believe a link inside the post is clear of it. A pair apart reads the same either way.
  const RobotModel m = make_elbow3();
  const CollisionModel model(m, long_links_cell(m), AllowedPairs{});
  CollisionData data(model);
  std::mt19937_64 rng(3);
  int contacts = 0;
  for (int trial = 0; trial < 400; ++trial) {
    JointVec q(m.dof());
    for (int j = 0; j < m.dof(); ++j) q[j] = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
    data.set_configuration(q);
    for (const CollisionPair& p : model.pairs()) {
      const double apart = data.distance(p, false).distance, depth = data.distance(p, true).distance;
      if (apart > 0.0) {
        EXPECT_EQ(depth, apart) << model.describe(p) << " at trial " << trial;
        continue;
      }
      ++contacts;
      EXPECT_LE(depth, 0.0) << model.describe(p) << " at trial " << trial;
    }
  }
  EXPECT_GT(contacts, 20) << "the test should see contacts";
}

TEST(Collision, NoPointOfALinkMovesFurtherThanItsDisplacementBound) {
  // The bound from two placements (CollisionData::displacement_since), checked against the
  // motion of points sampled on every link shape, from forward kinematics alone; and it must be
  // tighter than the joint-path bound Σ reach·|Δq| it replaces for small steps.
  RobotModel six_axis = make_puma560_6dof();
  six_axis.tip = Vec3(0.0, 0.0, 0.15);  // a tool, so that the long links have a length
  for (const RobotModel& m : {make_elbow3(), six_axis}) {
    const Cell cell = long_links_cell(m);
    const CollisionModel model(m, cell, AllowedPairs{});
    CollisionData data(model);
    std::mt19937_64 rng(11);
    double by_poses = 0.0, by_joints = 0.0;
    for (int trial = 0; trial < 200; ++trial) {
      const double size = trial % 2 == 0 ? 0.05 : 1.5;
      JointVec q0(m.dof()), q1(m.dof());
      for (int j = 0; j < m.dof(); ++j) {
        q0[j] = std::uniform_real_distribution<double>(-2.0, 2.0)(rng);
        q1[j] = q0[j] + std::uniform_real_distribution<double>(-size, size)(rng);
      }
      RobotData at0, at1;
      forward_kinematics(m, at0, q0);
      forward_kinematics(m, at1, q1);
      data.set_configuration(q0);
      std::vector<Vec3> centre;
      std::vector<Mat3> rotation;
      for (int l = 0; l < model.link_count(); ++l) {
        centre.push_back(data.link_centre(l));
        rotation.push_back(data.link_rotation(l));
      }
      data.set_configuration(q1);
      for (int l = 0; l < model.link_count(); ++l) {
        const LinkShape& link = cell.links[static_cast<std::size_t>(l)];
        const double bound = data.displacement_since(l, centre[l], rotation[l]);
        double moved = 0.0;
        for (const Vec3& x : cell_ur5::surface_samples(link.shape)) {
          const Vec3 on_body = link.pose.apply(x);
          const Vec3 w0 = at0.world_rotation[link.body] * on_body + at0.world_origin[link.body];
          const Vec3 w1 = at1.world_rotation[link.body] * on_body + at1.world_origin[link.body];
          moved = std::max(moved, (w1 - w0).norm());
        }
        EXPECT_LE(moved, bound + 1e-12) << link.link << " in trial " << trial;
        if (size > 0.1) continue;
        by_poses += bound;
        for (int k = 0; k <= link.body; ++k) by_joints += model.reach(l, k) * std::abs(q1[k] - q0[k]);
      }
    }
    EXPECT_LT(by_poses, 0.8 * by_joints) << "the placements should bound small steps more tightly";
  }
}

TEST(Collision, RememberedDistancesBoundFromBelowAndLeaveTheClosestPairUnchanged) {
  // A random walk of small and large steps, as an optimiser's iterates make: at every step the
  // search with a memory must find the very pair and distance a search without one finds, every
  // bound it remembers must stay below FCL's distance of its pair, and it must need fewer queries.
  const RobotModel m = make_elbow3();
  Cell cell = long_links_cell(m);
  cell.obstacles.push_back({"mesh plate.stl", plate_mesh(2.0, 48), Pose{Mat3::Identity(), Vec3(0.0, 0.0, -0.3)}});
  const CollisionModel model(m, cell, AllowedPairs{});
  ASSERT_GT(model.part_count(), 30);
  CollisionData data(model);
  DistanceMemory memory;
  std::mt19937_64 rng(5);
  JointVec q = JointVec::Zero(m.dof());
  long with_memory = 0, without = 0;
  for (int step = 0; step < 400; ++step) {
    const double size = step % 10 == 0 ? 0.5 : 0.02;
    for (int j = 0; j < m.dof(); ++j) q[j] += std::uniform_real_distribution<double>(-size, size)(rng);
    data.set_configuration(q);
    PairDistance fresh, remembered;
    long before = data.queries();
    const long without_before = without;
    const int expected = data.closest_pair(true, fresh);
    without += data.queries() - before;
    before = data.queries();
    const int found = data.closest_pair(true, remembered, std::numeric_limits<double>::infinity(), &memory);
    EXPECT_LE(data.queries() - before, without - without_before) << "step " << step;
    with_memory += data.queries() - before;
    ASSERT_EQ(found, expected) << "step " << step;
    EXPECT_EQ(remembered.distance, fresh.distance) << "step " << step;
    ASSERT_EQ(memory.lower.size(), model.pairs().size());
    for (std::size_t p = 0; p < model.pairs().size(); ++p)
      EXPECT_LE(memory.lower[p], data.distance(model.pairs()[p], false).distance + 1e-9)
          << model.describe(model.pairs()[p]) << " at step " << step;
  }
  // The plate's pairs are mostly decided by its triangles' planes and edges (triangle_bound.hpp)
  // before a query, with or without a memory, so the memory spares far less than the fifth it
  // spared without them (540 queries against 566 when this was written): it must still spare some.
  EXPECT_LT(with_memory, without) << "the memory should spare queries";
}
