// `robotour inspect CACHE` in process: the summary of a cache's entries, statuses, failures and
// times as text and JSON, and exit 2 for a file that is missing or not a cache.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/cli/commands.hpp"
#include "io/input_error.hpp"
#include "io/transfer_cache.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/synthetic_cache.hpp"

namespace fs = std::filesystem;
using namespace robotour;
using robotour::test_support::synthetic_batch;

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
  const test_support::TempDir dir("robotour-test-inspect");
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
  const test_support::TempDir dir("robotour-test-inspect");
  std::string out;
  EXPECT_EQ(run_inspect({(dir.path / "none.h5").string()}, out), kExitBadInput);
  EXPECT_FALSE(fs::exists(dir.path / "none.h5"));
  std::ofstream(dir.path / "text.h5") << "hello\n";
  EXPECT_EQ(run_inspect({(dir.path / "text.h5").string()}, out), kExitBadInput);
}
