#pragma once
// Reading a TSPLIB/GTSPLIB text from a test: write it to a file, read it, and report the line the
// reader's InputError names. Header-only, for test_tsplib and test_gtsplib.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "io/input_error.hpp"
#include "io/tsplib.hpp"

namespace robotour::test_support {

inline std::string write_temp_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// Line of the InputError raised by reading `text` (or -1 when none is raised).
inline int tsplib_error_line(const std::string& name, const std::string& text) {
  try {
    read_tsplib(write_temp_file(name, text));
  } catch (const InputError& e) {
    EXPECT_EQ(e.where.rfind("line ", 0), 0U) << e.what();
    return std::stoi(e.where.substr(5));
  }
  return -1;
}

}  // namespace robotour::test_support
