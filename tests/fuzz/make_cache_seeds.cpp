// Writes the seed corpus of fuzz_cache: a role byte (0 main, 1 segment) followed by a valid file.
// Usage: make_cache_seeds OUTDIR
#include <iostream>

#include "tests/fuzz/cache_files.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_cache_seeds OUTDIR\n";
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::create_directories(out);
  const auto files = robotour::fuzz::make_valid_cache_files(out / "work");
  std::ofstream(out / "main.bin", std::ios::binary) << '\0' << files.main;
  std::ofstream(out / "segment.bin", std::ios::binary) << '\1' << files.segment;
  std::filesystem::remove_all(out / "work");
  return 0;
}
