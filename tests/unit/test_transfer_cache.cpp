// Tests of the HDF5 helpers, cache keys, the crash-safe transfer cache and `robotour inspect`.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <type_traits>

#include "engine/cli/cli.hpp"
#include "engine/cli/commands.hpp"
#include "io/cache_key.hpp"
#include "io/file_seal.hpp"
#include "io/hdf5_util.hpp"
#include "io/input_error.hpp"
#include "io/transfer_cache.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/transfer/transfer_fields.hpp"
#include "tests/support/transfer_result_testing.hpp"

namespace fs = std::filesystem;
using namespace robotour;

// The joint count of the 3-joint arms (elbow3, puma560) used here.
constexpr int kArmDof = 3;

namespace {

// A fresh directory per test, removed afterwards.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("robotour-test-cache-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

}  // namespace

TEST(Hdf5Util, DatasetsAndAttributesRoundTrip) {
  TempDir dir;
  const std::string file = (dir.path / "t.h5").string();
  {
    h5::File f = h5::File::create(file);
    f.set_attribute("schema", "test/1");
    f.set_attribute("seed", 42);
    f.set_attribute("rate", 500.0);
    f.set_attribute("big_seed", std::uint64_t{18446744073709551615ull});
    f.set_attribute("limits", std::vector<double>{140, 140, 50});
    {
      h5::Group g = f.create_group("matrix");
      g.write("time", std::vector<double>{1, 2, 3, 4, 5, 6}, {2, 3}).set_attribute("unit", "s");
      g.write("slopes", std::vector<double>(2 * 2 * 6, 0.5), {2, 2, 6});
      g.write("iterations", std::vector<std::int32_t>{-1, 7});
      g.write("from_cache", std::vector<std::int8_t>{0, 1, 1, 0}, {2, 2});
      g.write("keys", std::vector<std::uint64_t>{0xFFFFFFFFFFFFFFFFull, 3});
      g.write("status", std::vector<std::string>{"optimal", "", "fallback", "ü"}, {2, 2});
      g.write("empty", std::vector<double>{});
      EXPECT_THROW(f.close(), h5::Error);  // g is still open
    }
    f.close();
  }
  const h5::File f = h5::File::open_read(file);
  EXPECT_EQ(f.string_attribute("schema"), "test/1");
  EXPECT_EQ(f.int_attribute("seed"), 42);
  EXPECT_EQ(f.double_attribute("rate"), 500.0);
  EXPECT_EQ(f.uint64_attribute("big_seed"), 18446744073709551615ull);
  EXPECT_EQ(f.uint64_attribute("seed"), 42u);
  EXPECT_EQ(f.double_array_attribute("limits"), (std::vector<double>{140, 140, 50}));
  EXPECT_FALSE(f.has_attribute("missing"));
  EXPECT_THROW(f.string_attribute("missing"), h5::Error);
  EXPECT_THROW(f.string_attribute("seed"), h5::Error);
  const h5::Group g = f.open_group("matrix");
  EXPECT_TRUE(g.has("time"));
  EXPECT_FALSE(g.has("nothing"));
  const auto time = g.read_double("time");
  EXPECT_EQ(time.shape, (h5::Shape{2, 3}));
  EXPECT_EQ(time.data, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(g.open_dataset("time").string_attribute("unit"), "s");
  EXPECT_EQ(g.read_double("slopes").shape, (h5::Shape{2, 2, 6}));
  EXPECT_EQ(g.read_int("iterations").data, (std::vector<std::int32_t>{-1, 7}));
  EXPECT_EQ(g.read_int8("from_cache").data, (std::vector<std::int8_t>{0, 1, 1, 0}));
  EXPECT_EQ(g.read_uint64("keys").data[0], 0xFFFFFFFFFFFFFFFFull);
  const auto status = g.read_string("status");
  EXPECT_EQ(status.shape, (h5::Shape{2, 2}));
  EXPECT_EQ(status.data, (std::vector<std::string>{"optimal", "", "fallback", "ü"}));
  EXPECT_TRUE(g.read_double("empty").data.empty());
  EXPECT_THROW(g.read_string("time"), h5::Error);
  EXPECT_THROW(g.read_double("status"), h5::Error);
  EXPECT_THROW(g.read_double("nothing"), h5::Error);
  EXPECT_EQ(g.children().size(), 7u);
}

TEST(Hdf5Util, ShapeMismatchAndBadFilesThrow) {
  TempDir dir;
  h5::File f = h5::File::create((dir.path / "s.h5").string());
  EXPECT_THROW(f.write("x", std::vector<double>{1, 2, 3}, {2, 2}), h5::Error);
  const std::string text = (dir.path / "text.h5").string();
  std::ofstream(text) << "not hdf5\n";
  EXPECT_FALSE(h5::File::is_hdf5(text));
  EXPECT_FALSE(h5::File::is_hdf5((dir.path / "missing.h5").string()));
  EXPECT_THROW(h5::File::open_read(text), h5::Error);
  EXPECT_THROW(h5::File::open_read((dir.path / "missing.h5").string()), h5::Error);
}

// ---- cache keys ------------------------------------------------------------------------------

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

// ---- the cache -------------------------------------------------------------------------------

namespace {

// A result whose every field is a function of (batch, index), so a record can be checked intact.
TransferResult synthetic_result(std::uint64_t batch, std::uint64_t index) {
  TransferResult r;
  const double b = static_cast<double>(batch), i = static_cast<double>(index);
  r.time = 1.0 + b + i * 1e-3;
  r.straight_time = r.time * 1.05;
  r.slopes.resize(6);  // a 3-joint arm
  for (int k = 0; k < 6; ++k) r.slopes[k] = b - i + 0.1 * k;
  r.status = static_cast<TransferStatus>((batch + index) % 5);
  if (r.status == TransferStatus::infeasible) r.time = std::numeric_limits<double>::infinity();
  r.iterations = static_cast<int>(index * 3);
  r.evaluations = static_cast<int>(batch * 7 + index);
  r.solve_seconds = 1e-4 * i;
  r.path_length = 0.5 + i;
  r.angular_travel = 2.0 + b;
  r.alpha = 1.0 + 1e-3 * i;
  r.max_torque_ratio = 0.99;
  r.max_velocity_ratio = 0.5;
  r.message = r.status == TransferStatus::optimal
                  ? ""
                  : "batch " + std::to_string(batch) + " item " + std::to_string(index);
  return r;
}

std::vector<std::pair<CacheKey, TransferResult>> synthetic_batch(std::uint64_t batch, std::uint64_t size) {
  std::vector<std::pair<CacheKey, TransferResult>> out;
  for (std::uint64_t i = 0; i < size; ++i) out.emplace_back(CacheKey{batch, i}, synthetic_result(batch, i));
  return out;
}

// Field by field through the field table; names the first field that differs.
void expect_same(const TransferResult& a, const TransferResult& b) {
  EXPECT_EQ(test_support::first_difference(a, b), "");
}

bool same_result(const TransferResult& a, const TransferResult& b) { return test_support::first_difference(a, b).empty(); }

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::size_t count_files(const fs::path& dir, const std::string& infix) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(infix) != std::string::npos) ++n;
  return n;
}

}  // namespace

TEST(TransferCache, CreatesDirectoryAndRoundTripsEveryField) {
  TempDir dir;
  const fs::path file = dir.path / "nested" / "deeper" / "transfers.h5";
  const CacheContext ctx = make_cache_context("elbow3", "fp", {}, TransferSettings{});
  {
    TransferCache cache = TransferCache::open(file.string());
    EXPECT_TRUE(fs::exists(file));
    EXPECT_EQ(cache.size(), 0u);
    EXPECT_FALSE(cache.find(CacheKey{0, 0}));
    cache.append_batch(synthetic_batch(0, 10), ctx);
    cache.append_batch(synthetic_batch(1, 5));
    EXPECT_EQ(cache.size(), 15u);
    ASSERT_TRUE(cache.find(CacheKey{1, 4}));
    expect_same(*cache.find(CacheKey{1, 4}), synthetic_result(1, 4));
  }
  const TransferCache cache = TransferCache::open(file.string());
  EXPECT_EQ(cache.size(), 15u);
  EXPECT_EQ(cache.segment_count(), 2u);
  EXPECT_TRUE(cache.warnings().empty());
  for (std::uint64_t b = 0; b < 2; ++b)
    for (std::uint64_t i = 0; i < (b == 0 ? 10u : 5u); ++i) {
      const auto found = cache.find(CacheKey{b, i});
      ASSERT_TRUE(found) << b << " " << i;
      expect_same(*found, synthetic_result(b, i));
    }
  EXPECT_EQ(cache.contexts().at(ctx.fingerprint), ctx.description);
  const auto records = cache.records();
  ASSERT_EQ(records.size(), 15u);
  EXPECT_EQ(records.front().context, ctx.fingerprint);
  EXPECT_EQ(records.back().context, 0u);
}

TEST(TransferCache, FirstRecordWinsAndDuplicatesWriteNothing) {
  TempDir dir;
  const std::string file = (dir.path / "c.h5").string();
  TransferCache cache = TransferCache::open(file);
  auto batch = synthetic_batch(3, 2);
  batch.push_back({CacheKey{3, 0}, synthetic_result(9, 9)});  // same key within one batch
  cache.append_batch(batch);
  EXPECT_EQ(cache.size(), 2u);
  expect_same(*cache.find(CacheKey{3, 0}), synthetic_result(3, 0));
  cache.append_batch({{CacheKey{3, 1}, synthetic_result(8, 8)}});  // already cached
  EXPECT_EQ(cache.segment_count(), 1u);
  expect_same(*TransferCache::open(file).find(CacheKey{3, 1}), synthetic_result(3, 1));
}

TEST(TransferCache, RejectsNaNTimes) {
  TempDir dir;
  TransferCache cache = TransferCache::open((dir.path / "c.h5").string());
  TransferResult bad = synthetic_result(0, 0);
  bad.time = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(cache.append_batch({{CacheKey{0, 0}, bad}}), std::invalid_argument);
  EXPECT_EQ(cache.size(), 0u);
}

TEST(TransferCache, CompactsAfterManySegmentsAndOnRequest) {
  TempDir dir;
  const std::string file = (dir.path / "c.h5").string();
  TransferCache cache = TransferCache::open(file);
  for (std::uint64_t b = 0; b < TransferCache::kMaxSegments; ++b) cache.append_batch(synthetic_batch(b, 3));
  EXPECT_EQ(cache.segment_count(), TransferCache::kMaxSegments);
  EXPECT_EQ(count_files(dir.path, ".seg-"), TransferCache::kMaxSegments);
  cache.append_batch(synthetic_batch(100, 3));  // one too many: merged into the main file
  EXPECT_EQ(cache.segment_count(), 0u);
  EXPECT_EQ(count_files(dir.path, ".seg-"), 0u);
  EXPECT_EQ(count_files(dir.path, ".tmp-"), 0u);
  EXPECT_EQ(cache.main_entries(), 3 * (TransferCache::kMaxSegments + 1));
  cache.append_batch(synthetic_batch(200, 4));
  cache.compact();
  EXPECT_EQ(count_files(dir.path, ".seg-"), 0u);
  const TransferCache reopened = TransferCache::open(file);
  EXPECT_EQ(reopened.size(), 3 * (TransferCache::kMaxSegments + 1) + 4);
  EXPECT_EQ(reopened.main_entries(), reopened.size());
  expect_same(*reopened.find(CacheKey{200, 3}), synthetic_result(200, 3));
  expect_same(*reopened.find(CacheKey{5, 2}), synthetic_result(5, 2));
}

TEST(TransferCache, TwoWritersShareOneCache) {
  TempDir dir;
  const std::string file = (dir.path / "c.h5").string();
  TransferCache a = TransferCache::open(file);
  TransferCache b = TransferCache::open(file);
  a.append_batch(synthetic_batch(1, 4));
  b.append_batch(synthetic_batch(2, 4));
  for (int k = 0; k < 20; ++k) a.append_batch(synthetic_batch(10 + static_cast<std::uint64_t>(k), 1));
  b.compact();  // merges a's segments too, leaving a's in-memory view valid
  a.append_batch(synthetic_batch(50, 2));
  const TransferCache c = TransferCache::open(file);
  EXPECT_EQ(c.size(), 4u + 4u + 20u + 2u);
  EXPECT_TRUE(c.find(CacheKey{1, 3}) && c.find(CacheKey{2, 3}) && c.find(CacheKey{29, 0}) &&
              c.find(CacheKey{50, 1}));
}

TEST(TransferCache, ConcurrentFindsDuringAppend) {
  TempDir dir;
  TransferCache cache = TransferCache::open((dir.path / "c.h5").string());
  cache.append_batch(synthetic_batch(0, 50));
  std::atomic<bool> stop{false};
  std::atomic<int> bad{0};
  std::thread reader([&] {
    while (!stop) {
      for (std::uint64_t i = 0; i < 50; ++i) {
        const auto r = cache.find(CacheKey{0, i});
        if (!r || !same_result(*r, synthetic_result(0, i))) ++bad;
      }
    }
  });
  for (std::uint64_t b = 1; b < 6; ++b) cache.append_batch(synthetic_batch(b, 20));
  stop = true;
  reader.join();
  EXPECT_EQ(bad.load(), 0);
  EXPECT_EQ(cache.size(), 150u);
}

TEST(TransferCache, ReadOnlyOpenCreatesNothing) {
  TempDir dir;
  const fs::path file = dir.path / "missing.h5";
  EXPECT_THROW(TransferCache::open_read_only(file.string()), InputError);
  EXPECT_FALSE(fs::exists(file));
  TransferCache::open(file.string()).append_batch(synthetic_batch(0, 2));
  TransferCache ro = TransferCache::open_read_only(file.string());
  EXPECT_EQ(ro.size(), 2u);
  EXPECT_TRUE(ro.read_only());
  EXPECT_THROW(ro.append_batch(synthetic_batch(1, 1)), std::logic_error);
  EXPECT_THROW(ro.compact(), std::logic_error);
}

namespace {

// Opening `file` must fail with an InputError that names it and says how to get going again, and
// the file must be left exactly as it was.
// Re-seals a sealed file after it was modified through HDF5 (the user block is zeroed first, as
// seal_file expects a fresh one), to test the checks behind the seal.
void seal_file_again(const fs::path& file) {
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  const std::string zeros(kSealBytes, '\0');
  f.write(zeros.data(), static_cast<std::streamsize>(zeros.size()));
  f.close();
  seal_file(file.string());
}

void expect_rejected(const fs::path& file, const std::string& reason) {
  const std::string before = read_bytes(file);
  try {
    TransferCache::open(file.string());
    ADD_FAILURE() << "opened a bad cache: " << reason;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("--cache none"), std::string::npos) << what;
    EXPECT_NE(what.find(reason), std::string::npos) << what;
  }
  EXPECT_EQ(read_bytes(file), before) << "a bad cache file was modified";
  EXPECT_THROW(TransferCache::open_read_only(file.string()), InputError);
}

}  // namespace

TEST(TransferCache, RejectsNonHdf5AndGarbageFiles) {
  TempDir dir;
  const fs::path text = dir.path / "text.h5";
  std::ofstream(text) << "x,y,z\n1,2,3\n";
  expect_rejected(text, "not an HDF5 file");
  const fs::path garbage = dir.path / "garbage.h5";
  {
    std::mt19937 rng(7);
    std::ofstream out(garbage, std::ios::binary);
    out << "\x89HDF\r\n\x1a\n";  // a valid signature followed by noise
    for (int i = 0; i < 4096; ++i) out.put(static_cast<char>(rng() & 0xFF));
  }
  expect_rejected(garbage, "cannot use this transfer cache");
  const fs::path empty = dir.path / "empty.h5";
  std::ofstream(empty).close();
  expect_rejected(empty, "not an HDF5 file");
}

TEST(TransferCache, RejectsOtherSchemasAndForeignHdf5) {
  TempDir dir;
  // HDF5 files robotour did not seal are refused before HDF5 parses them (docs/damage.md).
  const fs::path results = dir.path / "results.h5";
  h5::File::create(results.string()).set_attribute("schema", "robotour.results/1");
  expect_rejected(results, "no robotour seal");
  const fs::path foreign = dir.path / "foreign.h5";
  h5::File::create(foreign.string()).write("data", std::vector<double>{1, 2});
  expect_rejected(foreign, "no robotour seal");
  // Sealed files are checked for their schema and contents.
  const fs::path unlabelled = dir.path / "unlabelled.h5";
  h5::File::create(unlabelled.string(), kSealBytes).write("data", std::vector<double>{1, 2});
  seal_file(unlabelled.string());
  expect_rejected(unlabelled, "no schema attribute");
  const fs::path future = dir.path / "future.h5";
  TransferCache::open(future.string()).compact();
  {
    h5::File f = h5::File::open_readwrite(future.string());
    f.set_attribute("schema", "robotour.cache/99");
    f.close();
  }
  expect_rejected(future, "damaged");  // changed behind robotour's back
  seal_file_again(future);
  expect_rejected(future, "schema is 'robotour.cache/99'");
}

TEST(TransferCache, RejectsTruncatedAndTamperedFiles) {
  TempDir dir;
  const fs::path file = dir.path / "c.h5";
  {
    TransferCache cache = TransferCache::open(file.string());
    cache.append_batch(synthetic_batch(0, 500));
    cache.compact();
  }
  const fs::path tampered = dir.path / "tampered.h5";
  fs::copy_file(file, tampered);
  {
    h5::File f = h5::File::open_readwrite(tampered.string());
    f.set_attribute("checksum", "0000000000000000");
    f.close();
  }
  expect_rejected(tampered, "damaged");
  seal_file_again(tampered);  // the records checksum still catches it
  expect_rejected(tampered, "checksum mismatch (damaged records)");
  const std::uintmax_t size = fs::file_size(file);
  for (std::uintmax_t keep : {size / 2, size - 100, std::uintmax_t{800}}) {
    fs::resize_file(file, keep);
    expect_rejected(file, "cannot use this transfer cache");
  }
}

TEST(TransferCache, IgnoresUnreadableSegmentsAndStaleTemporaries) {
  TempDir dir;
  const fs::path file = dir.path / "c.h5";
  TransferCache::open(file.string()).append_batch(synthetic_batch(0, 3));
  std::ofstream(dir.path / "c.h5.seg-00000000000000000001-1-0.h5") << "half a segment";
  // A temporary whose writer (pid 999999999, which cannot exist) died before its rename.
  std::ofstream(dir.path / "c.h5.tmp-00000000000000000002-999999999-0") << "unfinished";
  // Inspection reports both and changes nothing.
  const auto seen = TransferCache::open_read_only(file.string()).warnings();
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_NE(seen[1].find("ignored"), std::string::npos) << seen[1];
  EXPECT_EQ(count_files(dir.path, ".tmp-"), 1u);
  // A writable open removes the stale temporary and keeps the bad segment for the user to look at.
  TransferCache cache = TransferCache::open(file.string());
  EXPECT_EQ(cache.size(), 3u);
  const auto warnings = cache.warnings();
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("unreadable segment"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("unfinished temporary"), std::string::npos) << warnings[1];
  EXPECT_NE(warnings[1].find("removed"), std::string::npos) << warnings[1];
  EXPECT_EQ(count_files(dir.path, ".tmp-"), 0u);
  cache.compact();
  EXPECT_EQ(count_files(dir.path, ".seg-"), 1u);
  const auto after = TransferCache::open(file.string()).warnings();
  ASSERT_EQ(after.size(), 1u);
  EXPECT_NE(after[0].find("unreadable segment"), std::string::npos);
}

TEST(TransferCache, FailedCompactionKeepsTheCacheUsable) {
  TempDir dir;
  const fs::path file = dir.path / "c.h5";
  TransferCache cache = TransferCache::open(file.string());
  for (std::uint64_t b = 0; b < TransferCache::kMaxSegments; ++b) cache.append_batch(synthetic_batch(b, 2));
  std::ofstream(file, std::ios::trunc) << "clobbered by another program\n";
  cache.append_batch(synthetic_batch(99, 2));  // durable, although the automatic compaction fails
  ASSERT_FALSE(cache.warnings().empty());
  EXPECT_NE(cache.warnings().back().find("compaction failed"), std::string::npos) << cache.warnings().back();
  EXPECT_THROW(cache.compact(), InputError);
  EXPECT_EQ(cache.size(), 2 * (TransferCache::kMaxSegments + 1));
  expect_same(*cache.find(CacheKey{99, 1}), synthetic_result(99, 1));
  expect_same(*cache.find(CacheKey{0, 0}), synthetic_result(0, 0));
  EXPECT_EQ(read_bytes(file), "clobbered by another program\n");
  EXPECT_EQ(count_files(dir.path, ".seg-"), TransferCache::kMaxSegments + 1);
}

// The docs/cache.md property, for real: a writer killed by SIGKILL at random instants (inside HDF5
// writes, fsyncs, renames and compactions alike) never leaves the cache unreadable, and what
// survives is exactly a prefix of the batches it completed, every record intact.
// The kill instants are measured in units of the writer's own batch time, so the test exercises
// the same phases (segment write, rename, compaction) in a Release, a sanitizer or a debug build:
// the child reports every durable batch through a pipe, the parent waits for the first one, then
// kills at a random instant within the next few batches.
TEST(TransferCache, SurvivesKillNineAtRandomInstants) {
  TempDir dir;
  const std::string file = (dir.path / "transfers.h5").string();
  constexpr std::uint64_t kBatchSize = 40;
  constexpr int kRounds = 16;
  // Kills land up to this many batch times after the first durable batch of a round.
  constexpr double kMaxBatchesAfterFirst = 3.0;
  // A writer that has not finished one batch in this long is stuck, not slow.
  constexpr int kFirstBatchTimeoutMs = 120000;
  std::mt19937 rng(20261212);
  std::uniform_real_distribution<double> delay_in_batches(0.0, kMaxBatchesAfterFirst);
  for (int round = 0; round < kRounds; ++round) {
    int done_pipe[2];
    ASSERT_EQ(::pipe(done_pipe), 0);
    const auto started = std::chrono::steady_clock::now();
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(done_pipe[0]);
      ::alarm(kFirstBatchTimeoutMs / 1000 * 2);  // never outlive a crashed parent
      try {
        TransferCache cache = TransferCache::open(file);
        for (std::uint64_t k = 0;; ++k) {
          cache.append_batch(synthetic_batch(static_cast<std::uint64_t>(round) * 100000 + k, kBatchSize));
          const char durable = 'b';
          if (::write(done_pipe[1], &durable, 1) != 1) ::_exit(4);
        }
      } catch (...) {
        ::_exit(3);
      }
    }
    ::close(done_pipe[1]);
    pollfd first_batch{done_pipe[0], POLLIN, 0};
    const int ready = ::poll(&first_batch, 1, kFirstBatchTimeoutMs);
    const auto batch_time = std::chrono::steady_clock::now() - started;
    if (ready != 1) ::kill(child, SIGKILL);
    ASSERT_EQ(ready, 1) << "round " << round << ": no batch became durable in " << kFirstBatchTimeoutMs << " ms";
    std::this_thread::sleep_for(std::chrono::duration_cast<std::chrono::microseconds>(
        batch_time * delay_in_batches(rng)));
    ::kill(child, SIGKILL);
    ::close(done_pipe[0]);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the writer failed on its own (exit " << WEXITSTATUS(status) << ")";

    const TransferCache cache = TransferCache::open(file);
    std::map<std::uint64_t, std::uint64_t> batch_sizes;
    for (const CacheRecord& r : cache.records()) {
      ASSERT_TRUE(same_result(r.result, synthetic_result(r.key.hi, r.key.lo))) << r.key.hi << "/" << r.key.lo;
      ++batch_sizes[r.key.hi];
    }
    std::map<int, std::uint64_t> batches_per_round;
    for (const auto& [batch, n] : batch_sizes) {
      EXPECT_EQ(n, kBatchSize) << "batch " << batch << " is incomplete";
      ++batches_per_round[static_cast<int>(batch / 100000)];
    }
    for (const auto& [r, n] : batches_per_round)
      for (std::uint64_t k = 0; k < n; ++k)
        EXPECT_TRUE(batch_sizes.count(static_cast<std::uint64_t>(r) * 100000 + k))
            << "round " << r << " lost batch " << k << " but kept a later one";
    for (const std::string& w : cache.warnings())
      EXPECT_NE(w.find("unfinished temporary"), std::string::npos) << w;
  }
  const TransferCache final_cache = TransferCache::open(file);
  EXPECT_GT(final_cache.size(), 0u);
}

// ---- robotour inspect ------------------------------------------------------------------------

namespace {

// Runs `robotour inspect <args>` in-process; returns the exit code and what it printed.
int run_inspect(const std::vector<std::string>& args, std::string& out) {
  CLI::App app;
  CommandAction action;
  add_inspect_command(app, action);
  std::vector<std::string> argv_storage{"robotour", "inspect"};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_storage) argv.push_back(a.data());
  app.parse(static_cast<int>(argv.size()), argv.data());
  ::testing::internal::CaptureStdout();
  int rc = -1;
  try {
    rc = action();
  } catch (const InputError&) {
    rc = kExitBadInput;  // what run_cli maps it to
  }
  out = ::testing::internal::GetCapturedStdout();
  return rc;
}

}  // namespace

TEST(InspectCommand, SummarisesEntriesStatusesFailuresAndTimes) {
  TempDir dir;
  const std::string file = (dir.path / "c.h5").string();
  const CacheContext ctx = make_cache_context("elbow3", "fp", {}, TransferSettings{});
  {
    TransferCache cache = TransferCache::open(file);
    cache.append_batch(synthetic_batch(0, 25), ctx);  // statuses cycle through all five
    cache.compact();
    cache.append_batch(synthetic_batch(1, 5));
  }
  std::string text;
  ASSERT_EQ(run_inspect({file}, text), kExitOk);
  EXPECT_NE(text.find("entries    30 (main file 25, segments 5 in 1 files)"), std::string::npos) << text;
  EXPECT_NE(text.find(ctx.description), std::string::npos) << text;
  EXPECT_NE(text.find("failures   12"), std::string::npos) << text;   // 6 fallback + 6 infeasible
  EXPECT_NE(text.find("batch 0 item 2"), std::string::npos) << text;  // a failure message

  std::string json_text;
  ASSERT_EQ(run_inspect({file, "--json"}, json_text), kExitOk);
  const nlohmann::json j = nlohmann::json::parse(json_text);
  EXPECT_EQ(j["entries"], 30);
  EXPECT_EQ(j["main_entries"], 25);
  EXPECT_EQ(j["segments"], 1);
  EXPECT_EQ(j["schema"], kCacheSchema);
  EXPECT_EQ(j["status"]["optimal"], 6);
  EXPECT_EQ(j["status"]["infeasible"], 6);
  EXPECT_EQ(j["failures_total"], 12);
  EXPECT_EQ(j["failures"].size(), 12u);
  EXPECT_EQ(j["fingerprints"].size(), 2u);      // ctx and the context-less batch
  EXPECT_EQ(j["time_s"]["count"], 30 - 6 - 6);  // infeasible (inf) and degenerate are not timed
  EXPECT_DOUBLE_EQ(j["time_s"]["min"].get<double>(), 1.0);
  EXPECT_GT(j["gain_vs_straight"]["mean"].get<double>(), 0.04);
}

TEST(InspectCommand, BadFilesExitTwoAndAreNotCreated) {
  TempDir dir;
  std::string out;
  EXPECT_EQ(run_inspect({(dir.path / "none.h5").string()}, out), kExitBadInput);
  EXPECT_FALSE(fs::exists(dir.path / "none.h5"));
  std::ofstream(dir.path / "text.h5") << "hello\n";
  EXPECT_EQ(run_inspect({(dir.path / "text.h5").string()}, out), kExitBadInput);
}
