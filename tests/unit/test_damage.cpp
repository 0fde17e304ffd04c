// The cache rows of docs/damage.md: what opening a transfer cache does with a main file or a
// segment that was truncated, overwritten with garbage or bit-flipped. A damaged main file is an
// InputError naming it and is left byte for byte as it was; a damaged segment is ignored with a
// warning and never costs a record of the main file. A bit flip that lands in bytes HDF5 never
// reads may go unnoticed, and then every record must still be exactly as written. And the lowest
// layer of the full-disk rows: a failed write is an error naming the file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <system_error>
#include <vector>

#include "io/file_bytes.hpp"
#include "io/input_error.hpp"
#include "io/transfer_cache.hpp"
#include "tests/fuzz/cache_files.hpp"

namespace fs = std::filesystem;
using namespace robotour;

namespace {

struct Folder {
  fs::path path;
  explicit Folder(const std::string& tag) {
    path = fs::temp_directory_path() / ("robotour-test-damage-" + std::to_string(::getpid()) + "-" + tag);
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Folder() { fs::remove_all(path); }
};

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Every damaged variant of `bytes` the tests apply: truncations, garbage, bit flips spread over the file.
std::vector<std::pair<std::string, std::string>> damaged_variants(const std::string& bytes) {
  constexpr int kFlips = 97;  // flip positions spread evenly over the file (prime: no alignment)
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t keep : {std::size_t{0}, std::size_t{7}, std::size_t{800}, bytes.size() / 2, bytes.size() - 1})
    out.emplace_back("truncated to " + std::to_string(keep), bytes.substr(0, keep));
  std::mt19937 rng(11);
  std::string garbage = bytes.substr(0, 8);  // the HDF5 signature, then noise
  while (garbage.size() < bytes.size()) garbage.push_back(static_cast<char>(rng() & 0xFF));
  out.emplace_back("garbage after the signature", garbage);
  std::string overwritten = bytes;
  for (std::size_t i = bytes.size() / 3; i < bytes.size() / 3 + 256 && i < bytes.size(); ++i)
    overwritten[i] = static_cast<char>(rng() & 0xFF);
  out.emplace_back("256 bytes overwritten", overwritten);
  for (int f = 0; f < kFlips; ++f) {
    std::string flipped = bytes;
    const std::size_t at = bytes.size() * static_cast<std::size_t>(f) / kFlips;
    flipped[at] = static_cast<char>(flipped[at] ^ (1 << (f % 8)));
    out.emplace_back("bit " + std::to_string(f % 8) + " of byte " + std::to_string(at) + " flipped", flipped);
  }
  return out;
}

bool same_records(const std::vector<CacheRecord>& a, const std::vector<CacheRecord>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const TransferResult &x = a[i].result, &y = b[i].result;
    if (!(a[i].key == b[i].key) || x.time != y.time || x.status != y.status || x.message != y.message ||
        x.slopes != y.slopes || x.alpha != y.alpha)
      return false;
  }
  return true;
}

}  // namespace

TEST(Damage, MainFileTruncatedGarbageOrBitFlippedIsRefusedAndLeftAlone) {
  Folder folder("main");
  const fuzz::ValidCacheFiles valid = fuzz::make_valid_cache_files(folder.path / "template");
  const fs::path intact = folder.path / "intact" / "transfers.h5";
  fs::create_directories(intact.parent_path());
  write_bytes(intact, valid.main);
  const std::vector<CacheRecord> expected = TransferCache::open_read_only(intact.string()).records();
  ASSERT_EQ(expected.size(), 3u);
  int refused = 0;
  for (const auto& [what, bytes] : damaged_variants(valid.main)) {
    const fs::path dir = folder.path / "case";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path main = dir / "transfers.h5";
    write_bytes(main, bytes);
    try {
      const TransferCache cache = TransferCache::open(main.string());
      EXPECT_TRUE(same_records(cache.records(), expected)) << what << ": opened with different records";
    } catch (const InputError& e) {
      ++refused;
      EXPECT_NE(std::string(e.what()).find(main.string()), std::string::npos) << what << ": " << e.what();
      EXPECT_EQ(fuzz::file_bytes(main), bytes) << what << ": the refused main file was modified";
    }
  }
  EXPECT_GE(refused, 10) << "too few variants were detected as damaged";
}

TEST(Damage, SegmentTruncatedGarbageOrBitFlippedIsIgnoredWithAWarning) {
  Folder folder("segment");
  const fuzz::ValidCacheFiles valid = fuzz::make_valid_cache_files(folder.path / "template");
  const std::size_t main_records = 3, segment_records = 2;
  int ignored = 0;
  for (const auto& [what, bytes] : damaged_variants(valid.segment)) {
    const fs::path dir = folder.path / "case";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path main = dir / "transfers.h5";
    write_bytes(main, valid.main);
    write_bytes(dir / "transfers.h5.seg-00000000000000000001-1-0.h5", bytes);
    for (const bool read_only : {true, false}) {
      const TransferCache cache =
          read_only ? TransferCache::open_read_only(main.string()) : TransferCache::open(main.string());
      if (cache.size() == main_records + segment_records) continue;  // the flip hit unused bytes
      EXPECT_EQ(cache.size(), main_records) << what;
      ASSERT_EQ(cache.warnings().size(), 1u) << what;
      EXPECT_NE(cache.warnings()[0].find("unreadable segment ignored"), std::string::npos) << cache.warnings()[0];
      if (!read_only) ++ignored;
    }
    EXPECT_EQ(fuzz::file_bytes(main), valid.main) << what << ": the main file changed";
  }
  EXPECT_GE(ignored, 10) << "too few variants were detected as damaged";
}

// The full-disk rows without a small disk: Linux's /dev/full fails every write with ENOSPC, so the
// one function that writes every cache file and results.h5 (io/file_bytes.hpp) must report it as
// an error naming the file and the reason, never as a short file written without complaint.
TEST(Damage, WriteToAFullDeviceIsAnErrorNamingTheFileAndTheReason) {
  const std::string full = "/dev/full";
  if (::access(full.c_str(), W_OK) != 0) GTEST_SKIP() << full << " is not writable here";
  const std::string bytes(64 * 1024, 'x');  // more than one write call's worth of a pipe or page
  try {
    write_file_bytes(full, bytes);
    ADD_FAILURE() << "writing to " << full << " did not fail";
  } catch (const std::system_error& e) {
    EXPECT_EQ(e.code().value(), ENOSPC) << e.what();
    EXPECT_NE(std::string(e.what()).find(full), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
  }
}
