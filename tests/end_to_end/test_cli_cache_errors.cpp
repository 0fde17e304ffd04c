// Caches that are HDF5 but not usable, given to `robotour run`: another schema and a real cache
// cut short are refused with exit 2, named, and left byte for byte as they were.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "io/hdf5_util.hpp"
#include "io/transfer_cache.hpp"
#include "tests/support/bad_input.hpp"
#include "tests/support/cli_run.hpp"

namespace fs = std::filesystem;
using namespace robotour;
using test_support::kBadInputTimeoutSeconds;
using test_support::kGood;
using test_support::read_file;

namespace {

int run_status(const std::string& args, std::string& out) {
  const test_support::CliRun r = test_support::run_robotour(args, kBadInputTimeoutSeconds);
  out += r.output;
  return r.exit_code;
}

// Caches that are HDF5 but not usable: another schema, and a real cache cut short.
TEST(CliCacheErrors, OtherSchemaAndTruncatedCacheAreRefusedAndLeftAlone) {
  const fs::path dir = fs::temp_directory_path() / ("robotour-cache-err-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "job.yaml") << kGood;
  {
    robotour::h5::File f = robotour::h5::File::create((dir / "other.h5").string());
    f.set_attribute("schema", "somebody.else/7");
    f.close();
  }
  {
    robotour::TransferCache cache = robotour::TransferCache::open((dir / "full.h5").string());
    std::vector<std::pair<robotour::CacheKey, robotour::TransferResult>> batch;
    for (int i = 0; i < 200; ++i) {
      robotour::TransferResult r;
      r.time = 0.5 + i;
      r.status = robotour::TransferStatus::optimal;
      batch.push_back({{static_cast<std::uint64_t>(i), 7}, r});
    }
    cache.append_batch(batch);
    cache.compact();
  }
  const std::string full = read_file(dir / "full.h5");
  std::ofstream(dir / "truncated.h5", std::ios::binary) << full.substr(0, full.size() / 2);
  for (const char* name : {"other.h5", "truncated.h5"}) {
    const std::string before = read_file(dir / name);
    std::string out;
    const int rc = run_status("run " + (dir / "job.yaml").string() + " --cache " + (dir / name).string() + " --out " +
                                  (dir / "out").string() + " --progress never",
                              out);
    EXPECT_EQ(rc, 2) << name << ": " << out;
    EXPECT_NE(out.find(name), std::string::npos) << out;
    EXPECT_EQ(read_file(dir / name), before) << name << " was modified";
  }
  fs::remove_all(dir);
}

}  // namespace
