#pragma once
// Shared by the libFuzzer harnesses: each input is written to a file (the readers under test take
// paths, as the CLI does) in one scratch folder per process, removed at exit. What a harness may
// see: success or robotour::InputError (exit 2 with the file named). Anything else escaping,
// a crash, a sanitizer report, a hang or unbounded memory is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/input_error.hpp"

namespace robotour::fuzz {

inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("robotour-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] { std::error_code ignored; std::filesystem::remove_all(scratch_dir(), ignored); });
    return d;
  }();
  return dir;
}

inline std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = (scratch_dir() / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// An InputError must name the file it is about, or the user cannot act on it.
inline void check_names_a_file(const InputError& e) {
  if (e.file.empty()) std::abort();
}

}  // namespace robotour::fuzz
