#pragma once
// Random points in the plane (with ties, a tight group and duplicates) and their TSPLIB file, for
// the planar sequencer's tests (test_planar_tsp, test_candidates, test_tsp_cli).
#include <gtest/gtest.h>

#include <cstddef>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace robotour::test_support {

struct Points {
  std::vector<double> x, y;
};

// Uniform integer points, plus a tight group and exact duplicates (ties, empty and crowded cells).
inline Points random_points(std::mt19937& rng, int n) {
  std::uniform_int_distribution<int> c(0, 100000);
  Points p;
  for (int i = 0; i < n; ++i) {
    if (i % 17 == 3 && i > 0) {  // a duplicate of an earlier point
      p.x.push_back(p.x[static_cast<std::size_t>(i / 2)]);
      p.y.push_back(p.y[static_cast<std::size_t>(i / 2)]);
    } else if (i % 5 == 0) {     // a tight group near (500, 500)
      p.x.push_back(500 + c(rng) % 7);
      p.y.push_back(500 + c(rng) % 7);
    } else {
      p.x.push_back(c(rng));
      p.y.push_back(c(rng));
    }
  }
  return p;
}

// An EUC_2D TSPLIB file of the points in the test's temporary folder; returns its path.
inline std::string write_tsp(const std::string& name, const Points& p) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream f(path);
  f << "NAME : " << name << "\nTYPE : TSP\nDIMENSION : " << p.x.size() << "\nEDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n";
  for (std::size_t i = 0; i < p.x.size(); ++i) f << i + 1 << ' ' << p.x[i] << ' ' << p.y[i] << '\n';
  f << "EOF\n";
  return path;
}

}  // namespace robotour::test_support
