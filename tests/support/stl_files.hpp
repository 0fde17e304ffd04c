#pragma once
// STL files written by tests: a binary or ASCII STL of given triangles, the way CAD tools export
// them (every triangle with its own three corners), so that the reader's welding is exercised.
#include <array>
#include <bit>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace robotour::testing {

using StlTriangle = std::array<std::array<float, 3>, 3>;

// A regular-ish tetrahedron, outward-facing: closed.
inline std::vector<StlTriangle> tetrahedron() {
  const std::array<float, 3> a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0}, d{0, 0, 1};
  return {StlTriangle{a, c, b}, StlTriangle{a, b, d}, StlTriangle{a, d, c}, StlTriangle{b, c, d}};
}

// The binary layout; `header` fills the 80-byte header (e.g. "solid ..." as some exporters write).
inline std::string binary_stl(const std::vector<StlTriangle>& triangles, const std::string& header = "robotour test") {
  std::string out(80, '\0');
  out.replace(0, std::min<std::size_t>(header.size(), 80), header.substr(0, 80));
  auto put_u32 = [&](std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xffu));
  };
  auto put_float = [&](float f) { put_u32(std::bit_cast<std::uint32_t>(f)); };
  put_u32(static_cast<std::uint32_t>(triangles.size()));
  for (const StlTriangle& t : triangles) {
    for (int k = 0; k < 3; ++k) put_float(0.0f);  // normal: readers take the corner order
    for (const auto& v : t)
      for (float x : v) put_float(x);
    out.push_back('\0');
    out.push_back('\0');
  }
  return out;
}

inline std::string ascii_stl(const std::vector<StlTriangle>& triangles, const std::string& name = "part") {
  std::ostringstream out;
  out.precision(9);
  out << "solid " << name << "\n";
  for (const StlTriangle& t : triangles) {
    out << "  facet normal 0 0 0\n    outer loop\n";
    for (const auto& v : t) out << "      vertex " << v[0] << " " << v[1] << " " << v[2] << "\n";
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << name << "\n";
  return out.str();
}

inline void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

}  // namespace robotour::testing
