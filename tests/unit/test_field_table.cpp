// The TransferResult field table (solvers/transfer/transfer_fields.hpp) and everything built on it:
// a result with every field set to a distinct value survives the cache, results.h5 and JSON
// unchanged, and the table cannot silently miss a member of the struct. Likewise the GaSettings
// table (solvers/tour/ga/ga_fields.hpp) names every member, each of its job keys is a key of the
// library's PlanSettings::ga and reaches the plan of a job, and the run's timings and pair counts
// (engine/output/run_stats_fields.hpp) reach summary.json and results.h5 under the same names.
#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "api/pipeline.hpp"
#include "api/plan_settings.hpp"
#include "engine/output/outputs.hpp"
#include "engine/output/run_stats_fields.hpp"
#include "io/hdf5_util.hpp"
#include "io/input_error.hpp"
#include "io/transfer_cache.hpp"
#include "io/transfer_columns.hpp"
#include "io/transfer_json.hpp"
#include "solvers/robot/presets.hpp"
#include "solvers/tour/ga/ga_fields.hpp"
#include "solvers/transfer/transfer_fields.hpp"
#include "tests/support/transfer_result_testing.hpp"

namespace fs = std::filesystem;
using namespace robotour;
using robotour::test_support::distinct_result;
using robotour::test_support::first_difference;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("robotour-test-fields-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

}  // namespace

// ---- the table itself --------------------------------------------------------------------------

TEST(FieldTable, AggregateArityCatchesAMemberInPadding) {
  struct Before {
    int count;
    double value;
  };
  struct After {  // one member added where Before had padding: sizeof cannot tell
    int count;
    int added;
    double value;
  };
  static_assert(sizeof(Before) == sizeof(After));
  static_assert(aggregate_arity<Before>() == 2);
  static_assert(aggregate_arity<After>() == 3);
  // Class-type members (std::array, std::string, Eigen) count once each.
  static_assert(aggregate_arity<PlaneObstacle>() == 3);
  static_assert(aggregate_arity<TransferResult>() == kTransferResultFieldCount);
  static_assert(aggregate_arity<TransferSettings>() == kTransferSettingFieldCount);
  SUCCEED();
}

TEST(FieldTable, NamesAndMembersAreUnique) {
  // Together with the arity check this makes the table a bijection onto the struct's members:
  // a duplicated entry cannot stand in for a forgotten one.
  std::set<std::string> names;
  std::set<std::size_t> offsets;
  const TransferResult probe;
  for_each_transfer_field([&](const auto& field) {
    EXPECT_TRUE(names.insert(field.name).second) << field.name;
    const auto offset = static_cast<std::size_t>(reinterpret_cast<const char*>(&(probe.*field.member)) -
                                                 reinterpret_cast<const char*>(&probe));
    EXPECT_TRUE(offsets.insert(offset).second) << field.name;
    EXPECT_NE(std::string(field.description), "") << field.name;
  });
  EXPECT_EQ(names.size(), kTransferResultFieldCount);
  std::set<std::string> setting_names;
  for_each_setting_field([&](const auto& field) { EXPECT_TRUE(setting_names.insert(field.name).second); });
  EXPECT_EQ(setting_names.size(), kTransferSettingFieldCount);
}

// GaSettings: its field table and the process-local members together name every member once.
TEST(FieldTable, GaSettingsTableAndProcessLocalMembersCoverEveryMemberOnce) {
  static_assert(aggregate_arity<GaSettings>() ==
                kGaSettingFieldCount + std::tuple_size_v<decltype(kGaProcessLocalMembers)>);
  const GaSettings probe;
  auto offset_of = [&](const auto& member) {
    return static_cast<std::size_t>(reinterpret_cast<const char*>(&(probe.*member)) -
                                    reinterpret_cast<const char*>(&probe));
  };
  std::set<std::string> names;
  std::set<std::size_t> offsets;
  for_each_ga_setting_field([&](const auto& field) {
    EXPECT_TRUE(names.insert(field.name).second) << field.name;
    EXPECT_TRUE(offsets.insert(offset_of(field.member)).second) << field.name;
    EXPECT_NE(std::string(field.description), "") << field.name;
  });
  std::apply([&](const auto&... member) { (offsets.insert(offset_of(member)), ...); }, kGaProcessLocalMembers);
  EXPECT_EQ(offsets.size(), aggregate_arity<GaSettings>());  // no member named twice
}

// Every default a job file can set lies in the range the job file accepts, so the echo of
// `validate` (which writes every job key) parses back.
TEST(FieldTable, GaSettingDefaultsAreAcceptedJobValues) {
  const GaSettings d;
  for_each_ga_setting_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    if (field.scope != GaSettingScope::job) return;
    const T v = d.*field.member;
    if constexpr (std::is_same_v<T, double>) {
      EXPECT_TRUE(field.min_inclusive ? v >= field.min : v > field.min) << field.name;
      EXPECT_LE(v, field.max) << field.name;
    } else if constexpr (std::is_same_v<T, int>) {
      EXPECT_GE(v, field.min) << field.name;
      EXPECT_LE(v, field.max) << field.name;
    }
  });
  EXPECT_LT(d.migrants, d.population);  // the job file's cross-field rule
}

namespace {

// A value of a job-scope GA field other than its default that the job file accepts: one above it
// (every such field's maximum lies further up; the tests below fail loudly if one does not).
template <class Field>
typename Field::type other_than_default(const Field& field) {
  using T = typename Field::type;
  return static_cast<T>(GaSettings{}.*field.member + 1);
}

}  // namespace

// Every job-scope row of the table is a key of the library's PlanSettings::ga (in the table's
// order), reaches its own GaSettings member and is refused out of its range in the job file's
// way, naming the key: a row the library could not set fails here.
TEST(FieldTable, EveryJobGaSettingIsAPlanSettingsKey) {
  std::vector<std::string> job_names;
  for_each_ga_setting_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    if (field.scope != GaSettingScope::job) return;
    job_names.emplace_back(field.name);
    api::PlanSettings s;
    const T v = other_than_default(field);
    s.ga[field.name] = v;
    const GaSettings got = api::ga_settings(s);
    EXPECT_EQ(got.*field.member, v) << field.name;
    GaSettings expected;
    expected.*field.member = v;
    bool others_default = true;
    for_each_ga_setting_field([&](const auto& other) {
      if (!(got.*other.member == expected.*other.member)) others_default = false;
    });
    EXPECT_TRUE(others_default) << field.name << " changed another setting";
    // Below every field's minimum (the seed's: 0).
    if constexpr (std::is_same_v<T, std::uint64_t>)
      s.ga[field.name] = -1LL;
    else
      s.ga[field.name] = field.min - 1;
    try {
      api::ga_settings(s);
      ADD_FAILURE() << field.name << " = its minimum - 1 was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where, field.name);
    }
  });
  EXPECT_EQ(api::PlanSettings::ga_keys(), job_names);
  api::PlanSettings unknown;
  unknown.ga["generation"] = 5;
  EXPECT_THROW(api::ga_settings(unknown), InputError);
}

// A job file's every GA key reaches the plan the job pipeline builds from it (api/pipeline.cpp,
// through PlanSettings::ga) with its value.
TEST(FieldTable, EveryJobGaKeyReachesTheJobsPlan) {
  TempDir dir;
  std::string sequence;
  for_each_ga_setting_field([&](const auto& field) {
    if (field.scope == GaSettingScope::job) sequence += fmt::format("  {}: {}\n", field.name, other_than_default(field));
  });
  const fs::path job = dir.path / "job.yaml";
  std::ofstream(job) << "name: t\nrobot: {model: elbow3}\n"
                     << "task: {points: [[1.0, 0.0, 0.5], [1.0, 0.2, 0.5], [1.0, -0.2, 0.4]]}\n"
                     << "sequence:\n" << sequence;
  const JobPlan plan = load_job_plan(job.string());
  for_each_ga_setting_field([&](const auto& field) {
    if (field.scope == GaSettingScope::job) {
      EXPECT_EQ(plan.ga.*field.member, other_than_default(field)) << field.name;
    }
  });
}

TEST(FieldTable, DistinctResultsReallyDifferInEveryField) {
  // The round trips below are only as strong as their data: every field must differ from the
  // default and between the two results, or a dropped field could go unnoticed.
  const TransferResult a = distinct_result(1), b = distinct_result(2), d;
  auto equal = [](const auto& x, const auto& y) {  // Eigen's == does not compare sizes
    if constexpr (requires { x.size(); }) return x.size() == y.size() && x == y;
    else return x == y;
  };
  for_each_transfer_field([&](const auto& field) {
    EXPECT_FALSE(equal(a.*field.member, d.*field.member)) << field.name;
    EXPECT_FALSE(equal(a.*field.member, b.*field.member)) << field.name;
  });
}

// ---- round trips -------------------------------------------------------------------------------

TEST(FieldTable, CacheRoundTripKeepsEveryField) {
  TempDir dir;
  const std::string file = (dir.path / "c.h5").string();
  std::vector<std::pair<CacheKey, TransferResult>> batch;
  for (int i = 1; i <= 3; ++i) batch.emplace_back(CacheKey{7, static_cast<std::uint64_t>(i)}, distinct_result(i));
  batch[2].second.time = std::numeric_limits<double>::infinity();  // infeasible pairs are cached too
  batch[2].second.alpha = -0.0;
  TransferCache::open(file).append_batch(batch);
  {
    TransferCache cache = TransferCache::open(file);
    cache.compact();  // the main file, not only the segment
  }
  const TransferCache cache = TransferCache::open_read_only(file);
  ASSERT_EQ(cache.size(), batch.size());
  EXPECT_EQ(cache.segment_count(), 0u);
  for (const auto& [key, result] : batch) {
    const auto found = cache.find(key);
    ASSERT_TRUE(found);
    EXPECT_EQ(first_difference(*found, result), "");
  }
}

TEST(FieldTable, ColumnsRoundTripInAnyShapeAndStatusEncoding) {
  TempDir dir;
  const std::string file = (dir.path / "cols.h5").string();
  std::vector<TransferResult> results;
  for (int i = 1; i <= 6; ++i) results.push_back(distinct_result(i));
  {
    h5::File f = h5::File::create(file);
    {
      h5::Group codes = f.create_group("codes");
      write_transfer_columns(codes, results, ColumnOptions{{6}, StatusEncoding::codes, {}, false});
      h5::Group names = f.create_group("names");
      write_transfer_columns(names, results, ColumnOptions{{2, 3}, StatusEncoding::names, {}, true});
    }
    f.close();
  }
  const h5::File f = h5::File::open_read(file);
  for (const auto& [group, encoding] :
       {std::pair{"codes", StatusEncoding::codes}, std::pair{"names", StatusEncoding::names}}) {
    const std::vector<TransferResult> back = read_transfer_columns(f.open_group(group), results.size(), encoding);
    ASSERT_EQ(back.size(), results.size());
    for (std::size_t i = 0; i < results.size(); ++i) EXPECT_EQ(first_difference(back[i], results[i]), "") << group << i;
  }
  EXPECT_EQ(f.open_group("names").read_double("slopes").shape, (h5::Shape{2, 3, 6}));
  EXPECT_EQ(f.open_group("names").open_dataset("path_length").string_attribute("unit"), "m");
  EXPECT_THROW(read_transfer_columns(f.open_group("codes"), 5, StatusEncoding::codes), std::runtime_error);
}

// The optional detour columns: rows without a detour read back empty beside rows with one (NaN
// padding, also in results.h5's zero-padded layout), and a set without any detour writes no
// such dataset at all, which reads back as empty too (the files written before detours existed).
TEST(FieldTable, OptionalColumnsAreNaNWhereEmptyAndAbsentWhenNoRecordHasOne) {
  TempDir dir;
  const std::string file = (dir.path / "optional.h5").string();
  std::vector<TransferResult> mixed;
  for (int i = 1; i <= 4; ++i) mixed.push_back(distinct_result(i));
  mixed[1].via.resize(0);
  mixed[1].via_slopes.resize(0);
  mixed[3].via.resize(0);
  mixed[3].via_slopes.resize(0);
  std::vector<TransferResult> none = mixed;
  for (TransferResult& r : none) {
    r.via.resize(0);
    r.via_slopes.resize(0);
  }
  {
    h5::File f = h5::File::create(file);
    {
      h5::Group a = f.create_group("mixed");
      write_transfer_columns(a, mixed, ColumnOptions{{4}, StatusEncoding::names, {}, false});
      h5::Group b = f.create_group("none");
      write_transfer_columns(b, none, ColumnOptions{{4}, StatusEncoding::names, {}, false});
    }
    f.close();
  }
  const h5::File f = h5::File::open_read(file);
  const std::vector<TransferResult> back = read_transfer_columns(f.open_group("mixed"), 4, StatusEncoding::names);
  for (std::size_t i = 0; i < mixed.size(); ++i) EXPECT_EQ(first_difference(back[i], mixed[i]), "") << i;
  EXPECT_FALSE(back[1].has_detour());
  EXPECT_TRUE(back[0].has_detour());
  EXPECT_FALSE(f.open_group("none").has("via"));
  EXPECT_FALSE(f.open_group("none").has("via_slopes"));
  const std::vector<TransferResult> plain = read_transfer_columns(f.open_group("none"), 4, StatusEncoding::names);
  for (std::size_t i = 0; i < none.size(); ++i) EXPECT_EQ(first_difference(plain[i], none[i]), "") << i;
}

TEST(FieldTable, ResultsH5MatrixHoldsEveryFieldOfEveryPair) {
  TempDir dir;
  constexpr int k = 3;
  RunRecord run;
  run.job = "fields";
  run.model = make_elbow3();
  run.robot = run.model.name;
  for (int i = 0; i < k; ++i) {
    run.points.emplace_back(1.0, 0.1 * i, 0.5);
    run.configs.push_back({i, "front_up", Vec3(0.1 * i, 0.2, 0.3)});
  }
  run.matrix = TransferMatrix(k);
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b)
      if (a != b) {
        run.matrix.at(a, b) = distinct_result(10 * a + b + 1);
        run.matrix.solved[run.matrix.index(a, b)] = 1;
      }
  write_outputs((dir.path / "out").string(), run, false, Caller::command);

  const h5::File f = h5::File::open_read((dir.path / "out" / "results.h5").string());
  const h5::Group mat = f.open_group("matrix");
  const std::vector<TransferResult> back = read_transfer_columns(mat, k * k, StatusEncoding::names);
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b) {
      const TransferResult& got = back[run.matrix.index(a, b)];
      if (a == b) {
        EXPECT_EQ(got.time, 0.0);
        EXPECT_EQ(got.status, TransferStatus::degenerate);
      } else {
        EXPECT_EQ(first_difference(got, run.matrix.at(a, b)), "") << a << "→" << b;
      }
    }
  for_each_transfer_field([&](const auto& field) {
    EXPECT_TRUE(mat.has(field.name)) << field.name;
    EXPECT_EQ(mat.open_dataset(field.name).string_attribute("unit"), field.unit) << field.name;
  });
  EXPECT_TRUE(mat.has("from_cache"));
}

namespace {
// A run of elbow3 over two points with one configuration each, its matrix unsolved.
RunRecord two_point_run() {
  RunRecord run;
  run.model = make_elbow3();
  run.points = {Vec3(1, 0, 0.5), Vec3(1, 0.2, 0.5)};
  run.configs = {{0, "front_up", Vec3::Zero()}, {1, "front_up", Vec3(0.1, 0, 0)}};
  run.matrix = TransferMatrix(2);
  return run;
}

}  // namespace

TEST(FieldTable, UnsolvedMatrixCellsAreMarkedMissing) {
  TempDir dir;
  RunRecord run = two_point_run();
  run.matrix.at(0, 1) = distinct_result(2);  // status fallback
  run.matrix.solved[run.matrix.index(0, 1)] = 1;
  write_outputs((dir.path / "out").string(), run, false, Caller::command);
  const h5::File f = h5::File::open_read((dir.path / "out" / "results.h5").string());
  const auto status = f.open_group("matrix").read_string("status").data;
  EXPECT_EQ(status, (std::vector<std::string>{"degenerate", "fallback", "missing", "degenerate"}));
  EXPECT_TRUE(std::isinf(f.open_group("matrix").read_double("time").data[2]));
}

// Every timing and pair count, set to a value of its own, is in summary.json and in results.h5,
// in the group of the same name and with the same value (counts: int32 in results.h5).
TEST(FieldTable, TimingsAndPairCountsAreWrittenToBothFilesAlike) {
  TempDir dir;
  RunRecord run = two_point_run();
  double next_time = 0.25;
  for_each_timing_field([&](const auto& f) { (run.*f.part).*f.member = next_time += 1.0; });
  std::size_t next_count = 3;
  for_each_pair_count_field([&](const auto& f) { (run.*f.part).*f.member = next_count += 7; });
  write_outputs((dir.path / "out").string(), run, false, Caller::command);

  std::ifstream json_file(dir.path / "out" / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(json_file);
  const h5::File f = h5::File::open_read((dir.path / "out" / "results.h5").string());
  const h5::Group timing = f.open_group("timing"), pairs = f.open_group("pairs");
  std::set<std::string> names;
  for_each_timing_field([&](const auto& field) {
    EXPECT_TRUE(names.insert(field.name).second) << field.name;
    EXPECT_EQ(summary["timing"][field.name].template get<double>(), run_stat(run, field)) << field.name;
    EXPECT_EQ(timing.double_attribute(field.name), run_stat(run, field)) << field.name;
  });
  for_each_pair_count_field([&](const auto& field) {
    EXPECT_TRUE(names.insert(field.name).second) << field.name;
    EXPECT_EQ(summary["pairs"][field.name].template get<std::size_t>(), run_stat(run, field)) << field.name;
    EXPECT_EQ(static_cast<std::size_t>(pairs.int_attribute(field.name)), run_stat(run, field)) << field.name;
  });
  EXPECT_EQ(summary["timing"].size(), std::tuple_size_v<decltype(kTimingFields)>);
  EXPECT_EQ(summary["pairs"].size(), std::tuple_size_v<decltype(kPairCountFields)>);
  EXPECT_FALSE(summary["matrix"].contains("on_demand"));  // a pair count: summary.json's "pairs", as in results.h5
}

TEST(FieldTable, JsonHasEveryFieldOnceWithNullForInfinity) {
  TransferResult r = distinct_result(3);
  r.straight_time = std::numeric_limits<double>::infinity();
  const nlohmann::json j = transfer_result_json(r);
  EXPECT_EQ(j.size(), kTransferResultFieldCount);
  EXPECT_TRUE(j["straight_time"].is_null());
  EXPECT_EQ(j["time"].get<double>(), r.time);
  EXPECT_EQ(j["slopes"].get<std::vector<double>>(), std::vector<double>(r.slopes.begin(), r.slopes.end()));
  EXPECT_EQ(j["status"], to_string(r.status));
  EXPECT_EQ(j["evaluations"].get<int>(), r.evaluations);
  EXPECT_EQ(j["message"], r.message);
  const nlohmann::json s = transfer_settings_json(TransferSettings{});
  EXPECT_EQ(s.size(), kTransferSettingFieldCount);
  EXPECT_EQ(s["grid"], TransferSettings{}.grid);
  EXPECT_EQ(s["optimizer"], to_string(TransferSettings{}.optimizer));
}

TEST(FieldTable, RefusesACacheFileWrittenBeforeTheSeal) {
  // tests/data/cache_v1_before_field_table.h5: a robotour.cache/1 file written by the hand-written
  // encoder (commit 086e3ef). Schema robotour.cache/2 seals every file with a whole-file checksum
  // checked before HDF5 parses it, so such a file is refused with a message that names it and
  // says what to do, and it is left untouched.
  TempDir dir;
  const fs::path main = dir.path / "old.h5";
  fs::copy_file(fs::path(ROBOTOUR_SOURCE_DIR) / "tests" / "data" / "cache_v1_before_field_table.h5", main);
  const auto size = fs::file_size(main);
  try {
    (void)TransferCache::open_read_only(main.string());
    ADD_FAILURE() << "an unsealed cache file was accepted";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(main.string()), std::string::npos) << what;
    EXPECT_NE(what.find("robotour.cache/2"), std::string::npos) << what;
  }
  EXPECT_EQ(fs::file_size(main), size);
}
