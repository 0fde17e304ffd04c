#pragma once
// Reading a numeric CSV written by robotour (trajectory.csv, the csv export) in a test: the header
// line, then every row as numbers. Header-only.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace robotour::test_support {

struct CsvRows {
  std::string header;
  std::vector<std::vector<double>> rows;
};

inline CsvRows read_csv_rows(const std::filesystem::path& path) {
  CsvRows out;
  std::ifstream csv(path);
  std::getline(csv, out.header);
  for (std::string line; std::getline(csv, line);) {
    std::stringstream ss(line);
    std::vector<double>& row = out.rows.emplace_back();
    for (std::string cell; std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
  }
  return out;
}

}  // namespace robotour::test_support
