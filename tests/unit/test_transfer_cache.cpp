// The crash-safe transfer cache (io/transfer_cache.hpp, docs/cache.md): every field round trips,
// the first record wins, segments and their compaction, two writers and concurrent finds,
// read-only opening, damaged and foreign files refused, and a writer killed at random instants. The keys are test_cache_key.cpp's, the HDF5 helpers test_hdf5_util.cpp's and
// `robotour inspect` test_inspect_command.cpp's.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <thread>

#include "io/cache_key.hpp"
#include "io/file_seal.hpp"
#include "io/hdf5_util.hpp"
#include "io/input_error.hpp"
#include "io/transfer_cache.hpp"
#include "tests/support/synthetic_cache.hpp"
#include "tests/support/transfer_result_testing.hpp"

namespace fs = std::filesystem;
using namespace robotour;
using robotour::test_support::synthetic_batch;
using robotour::test_support::synthetic_result;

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

namespace {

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
