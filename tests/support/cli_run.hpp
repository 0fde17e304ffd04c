#pragma once
// Running the robotour binary from a test, and a per-test scratch folder. Header-only; needs
// ROBOTOUR_BINARY (set for every test executable in tests/CMakeLists.txt).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace robotour::test_support {

struct CliRun {
  int exit_code;       // -1 when robotour did not exit by itself (crash, signal, timeout kill)
  std::string output;  // stdout and stderr, interleaved as written
};

// `command` is a shell command line; stderr is merged into the output. A run is bounded so that a
// hang fails the test instead of stalling the suite (timeout(1) exits 124, which no robotour exit
// code uses).
inline CliRun run_command(const std::string& command, int timeout_seconds = 600) {
  const std::string cmd = "timeout " + std::to_string(timeout_seconds) + " " + command + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {-1, "popen failed: " + cmd};
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// `args` are shell words after the robotour binary.
inline CliRun run_robotour(const std::string& args, int timeout_seconds = 600) {
  return run_command(std::string(ROBOTOUR_BINARY) + " " + args, timeout_seconds);
}

// A fresh, empty folder named after the prefix, the process and the running test; removed with
// everything in it when the object goes.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& prefix) {
    path = std::filesystem::temp_directory_path() /
           (prefix + "-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

}  // namespace robotour::test_support
