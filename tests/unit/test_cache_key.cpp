// The transfer cache's keys (io/cache_key.hpp): deterministic, pinned for the default settings,
// and changed by every input, transfer setting, robot parameter and obstacle parameter.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "io/cache_key.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/transfer/transfer_fields.hpp"

using namespace robotour;

// The joint count of the 3-joint arms (elbow3, puma560) used here.
constexpr int kArmDof = 3;

namespace {

struct KeyInputs {
  std::string robot = make_elbow3().fingerprint();
  std::vector<PlaneObstacle> obstacles{PlaneObstacle{Vec3(1, 0, 0), Vec3::UnitX(), 0.0}};
  TransferSettings settings;
  Vec3 qa{0.1, 0.2, -0.3};
  Vec3 qb{-0.4, 0.5, 0.6};
  CacheKey key() const { return transfer_cache_key(robot, obstacles, settings, qa, qb); }
};

}  // namespace

TEST(CacheKey, DeterministicAndHexRoundTrip) {
  const KeyInputs in;
  const CacheKey k = in.key();
  EXPECT_EQ(k, in.key());
  EXPECT_EQ(k.to_hex().size(), 32u);
  EXPECT_EQ(CacheKey::from_hex(k.to_hex()), k);
  EXPECT_EQ(CacheKey::from_hex(std::string(32, 'F')), (CacheKey{~0ull, ~0ull}));
  EXPECT_FALSE(CacheKey::from_hex("123"));
  EXPECT_FALSE(CacheKey::from_hex(std::string(31, '0') + "g"));
  // The context form used by the engine gives the same key as the one-shot form.
  const CacheContext ctx = make_cache_context("elbow3", in.robot, in.obstacles, in.settings);
  EXPECT_EQ(transfer_cache_key(ctx, in.qa, in.qb), k);
  EXPECT_NE(ctx.description.find("elbow3"), std::string::npos);
  EXPECT_EQ(std::hash<CacheKey>{}(k), CacheKeyHash{}(k));
}

// The key of a default transfer, pinned: a change to it makes every existing cache miss, so it
// may change only with the results (kTransferSolverVersion). The settings enter by the field
// table, enums by name, so a setting that keeps its default and its name keeps the key.
TEST(CacheKey, DefaultSettingsKeepTheirKey) {
  EXPECT_EQ(KeyInputs{}.key().to_hex(), "e8227aabb427cb5d27fe246d950c14a9");
}

TEST(CacheKey, NegativeZeroIsNormalised) {
  KeyInputs a, b;
  a.qa = Vec3(0.0, 0.2, -0.3);
  b.qa = Vec3(-0.0, 0.2, -0.3);
  EXPECT_EQ(a.key(), b.key());
}

TEST(CacheKey, EveryInputChangesTheKey) {
  const CacheKey base = KeyInputs{}.key();
  std::vector<KeyInputs> variants(14);
  variants[0].robot += " ";
  variants[1].obstacles.clear();
  variants[2].obstacles[0].clearance = 0.01;
  variants[3].obstacles[0].point.y() = 1e-12;
  variants[4].obstacles[0].normal = Vec3(0, 1, 0);
  variants[5].settings.grid = 51;
  variants[6].settings.optimize_path = false;
  variants[7].settings.starts = 5;
  variants[8].settings.check_factor = 11;
  variants[9].settings.tolerance = 1e-8;
  variants[10].settings.max_iterations = 99;
  variants[11].qa.x() = std::nextafter(0.1, 1.0);  // exact doubles, not rounded text
  variants[12].qb.z() = 0.6000000001;
  std::swap(variants[13].qa, variants[13].qb);  // direction matters (friction makes T asymmetric)
  std::set<std::pair<std::uint64_t, std::uint64_t>> seen{{base.hi, base.lo}};
  for (const KeyInputs& v : variants) {
    const CacheKey k = v.key();
    EXPECT_NE(k, base);
    seen.insert({k.hi, k.lo});
  }
  EXPECT_EQ(seen.size(), variants.size() + 1);
}

// Every TransferSettings field, by the same table make_cache_context hashes (a setting missing
// from the table fails the static_assert in transfer_fields.hpp): changed alone, each one gives a
// key of its own.
TEST(CacheKey, EveryTransferSettingChangesTheKey) {
  const KeyInputs base;
  std::set<std::pair<std::uint64_t, std::uint64_t>> seen{{base.key().hi, base.key().lo}};
  std::size_t changed = 0;
  for_each_setting_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    KeyInputs v;
    T& x = v.settings.*field.member;
    if constexpr (std::is_same_v<T, bool>) {
      x = !x;
    } else if constexpr (std::is_enum_v<T>) {
      // The neighbouring value; for transfer.optimizer, which offers one value, a value outside
      // the enum, named "unknown": the name, not the number, enters the key.
      const T next = static_cast<T>(static_cast<int>(x) + 1);
      x = std::string(to_string(next)) != "unknown" ? next : static_cast<T>(static_cast<int>(x) - 1);
    } else if constexpr (std::is_same_v<T, double>) {
      x = std::nextafter(x, 2 * x);  // the smallest change: keys hash exact bits
    } else {
      x += 1;
    }
    const CacheKey k = v.key();
    EXPECT_NE(k, base.key()) << field.name;
    EXPECT_TRUE(seen.insert({k.hi, k.lo}).second) << field.name << " collides with another setting";
    EXPECT_NE(make_cache_context("r", base.robot, base.obstacles, v.settings).description,
              make_cache_context("r", base.robot, base.obstacles, base.settings).description)
        << field.name << " is missing from the context description";
    ++changed;
  });
  EXPECT_EQ(changed, aggregate_arity<TransferSettings>());
}

// Every robot parameter that can change a transfer time, component by component, through the
// robot fingerprint. The arity checks make a new RobotModel / JointModel / LinkInertia member a
// compile error here until it is perturbed below (or listed as not affecting the time).
TEST(CacheKey, EveryRobotParameterChangesTheKey) {
  // name and JointModel::name are labels; payload records a mass already lumped into joint 3's
  // link (LinkInertia), which is perturbed. None of them changes a transfer time.
  static_assert(aggregate_arity<RobotModel>() == 12, "perturb the new RobotModel member below");
  static_assert(aggregate_arity<JointModel>() == 5, "perturb the new JointModel member below");
  static_assert(aggregate_arity<LinkInertia>() == 3, "perturb the new LinkInertia member below");
  const RobotModel model = make_elbow3();
  const KeyInputs in;
  auto key_of = [&](const RobotModel& m) {
    return transfer_cache_key(m.fingerprint(), in.obstacles, in.settings, in.qa, in.qb);
  };
  const CacheKey base = key_of(model);
  std::set<std::pair<std::uint64_t, std::uint64_t>> seen{{base.hi, base.lo}};
  std::size_t perturbations = 0;
  auto expect_changes = [&](const std::string& what, auto&& perturb) {
    RobotModel m = model;
    perturb(m);
    const CacheKey k = key_of(m);
    EXPECT_TRUE(seen.insert({k.hi, k.lo}).second) << what << " does not change the cache key";
    ++perturbations;
  };
  auto bump = [](double& v) { v = v == 0.0 ? 1e-7 : v * (1.0 + 1e-12); };
  for (int j = 0; j < kArmDof; ++j) {
    const std::string joint = "joint " + std::to_string(j + 1) + " ";
    for (int c = 0; c < 9; ++c) {
      expect_changes(joint + "rotation " + std::to_string(c), [&](RobotModel& m) { bump(m.joints[j].rotation(c / 3, c % 3)); });
      expect_changes(joint + "inertia " + std::to_string(c), [&](RobotModel& m) { bump(m.joints[j].link.inertia(c / 3, c % 3)); });
    }
    for (int c = 0; c < 3; ++c) {
      expect_changes(joint + "origin", [&](RobotModel& m) { bump(m.joints[j].origin[c]); });
      expect_changes(joint + "axis", [&](RobotModel& m) { bump(m.joints[j].axis[c]); });
      expect_changes(joint + "com", [&](RobotModel& m) { bump(m.joints[j].link.com[c]); });
    }
    expect_changes(joint + "mass", [&](RobotModel& m) { bump(m.joints[j].link.mass); });
  }
  for (Vec3 RobotModel::*v : {&RobotModel::tip, &RobotModel::gravity})
    for (int c = 0; c < 3; ++c) expect_changes("a tip or gravity component", [&](RobotModel& m) { bump((m.*v)[c]); });
  for (JointVec RobotModel::*v : {&RobotModel::torque_limits, &RobotModel::velocity_limits, &RobotModel::lower,
                                  &RobotModel::upper, &RobotModel::viscous, &RobotModel::coulomb})
    for (int c = 0; c < kArmDof; ++c) expect_changes("a bound, friction, tip or gravity component", [&](RobotModel& m) { bump((m.*v)[c]); });
  EXPECT_EQ(perturbations, 3u * (9 + 9 + 3 + 3 + 3 + 1) + 8u * 3);
  // A tool (robot.tool): the flange becomes a guarded point; each of its components, and the
  // point itself, change the key.
  RobotModel tooled = model;
  tooled.guarded_points.push_back(model.tip);
  tooled.tip += Vec3(0, 0, 0.15);
  const CacheKey with_tool = key_of(tooled);
  EXPECT_NE(with_tool, base);
  RobotModel tip_only = tooled;
  tip_only.guarded_points.clear();
  EXPECT_NE(key_of(tip_only), with_tool) << "the guarded flange does not change the key";
  for (int c = 0; c < 3; ++c) {
    RobotModel m = tooled;
    bump(m.guarded_points[0][c]);
    EXPECT_NE(key_of(m), with_tool) << "guarded point component " << c << " does not change the key";
  }
  // The payload as a whole (what a job's robot.payload does).
  RobotModel loaded = model;
  loaded.add_payload(2.0);
  EXPECT_NE(key_of(loaded), base);
}

// Every obstacle parameter, component by component, and the number and order of the planes.
TEST(CacheKey, EveryObstacleParameterChangesTheKey) {
  KeyInputs base;
  base.obstacles.push_back(PlaneObstacle{Vec3(0, 0, -0.5), Vec3(0, 0, -1), 0.02});
  std::set<std::pair<std::uint64_t, std::uint64_t>> seen{{base.key().hi, base.key().lo}};
  auto expect_changes = [&](const std::string& what, auto&& perturb) {
    KeyInputs v = base;
    perturb(v.obstacles);
    const CacheKey k = v.key();
    EXPECT_TRUE(seen.insert({k.hi, k.lo}).second) << what;
  };
  for (std::size_t o = 0; o < base.obstacles.size(); ++o) {
    for (int c = 0; c < 3; ++c) {
      expect_changes("point", [&](auto& obs) { obs[o].point[c] += 1e-9; });
      expect_changes("normal", [&](auto& obs) { obs[o].normal[c] += 1e-9; });
    }
    expect_changes("clearance", [&](auto& obs) { obs[o].clearance += 1e-9; });
  }
  expect_changes("order", [](auto& obs) { std::swap(obs[0], obs[1]); });
  expect_changes("count", [](auto& obs) { obs.pop_back(); });
}
