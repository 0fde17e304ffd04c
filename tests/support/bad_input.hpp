#pragma once
// What the bad-input tests of the command line share (test_cli_errors, test_cli_cache_errors): a
// good job to break, how long a refusal may take, and a file's bytes to check it was left alone.
#include <filesystem>
#include <fstream>
#include <string>

namespace robotour::test_support {

// Bad input must be refused at once; a case still running after this long has hung.
inline constexpr int kBadInputTimeoutSeconds = 120;

inline const std::string kPoints = "task:\n  points: [[1.0, -0.55, 0.20], [1.0, -0.05, 0.15], [1.0, 0.50, 0.25]]\n";
inline const std::string kGood = "name: bad\nrobot:\n  model: elbow3\n" + kPoints;

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

}  // namespace robotour::test_support
