// STL reading (io/stl_reader.hpp). The format is two fixed layouts and no options, so it is read
// here directly rather than through a general mesh library (which would also repair or accept
// files that should be reported): binary = an 80-byte header, a little-endian uint32 triangle
// count and 50 bytes per triangle (normal, three vertices as float32, a 2-byte attribute);
// ASCII = "solid name", then "facet normal .. outer loop vertex ×3 endloop endfacet" blocks,
// then "endsolid".
#include "io/stl_reader.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "io/input_error.hpp"

namespace robotour {

namespace {

constexpr std::size_t kBinaryHeaderBytes = 80;
constexpr std::size_t kBinaryPreambleBytes = kBinaryHeaderBytes + 4;  // header + triangle count
constexpr std::size_t kBinaryTriangleBytes = 50;                       // 12 floats + 2 attribute bytes
// Indices are int (TriangleMesh): at most this many corners before welding.
constexpr std::size_t kMaxTriangles = static_cast<std::size_t>(INT_MAX) / 3;

std::string number_text(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::uint32_t little_u32(const char* p) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}
float little_float(const char* p) { return std::bit_cast<float>(little_u32(p)); }

// Triangles as read: three corners each, before welding.
struct Soup {
  std::vector<std::array<Vec3, 3>> triangles;
  std::vector<std::string> where;  // for each triangle, where it is in the file (for messages)
};

class StlParser {
 public:
  StlParser(std::string path, std::string bytes) : path_(std::move(path)), bytes_(std::move(bytes)) {}

  Soup parse() {
    const std::size_t size = bytes_.size();
    if (size >= kBinaryPreambleBytes) {
      const std::uint64_t count = little_u32(bytes_.data() + kBinaryHeaderBytes);
      if (kBinaryPreambleBytes + kBinaryTriangleBytes * count == size) return parse_binary(count);
    }
    const std::size_t first = bytes_.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && lower(bytes_.substr(first, 5)) == "solid") return parse_ascii();
    if (size < kBinaryPreambleBytes)
      fail("", "not an STL file: it does not start with 'solid' (ASCII STL) and has " + std::to_string(size) +
                   " bytes, fewer than the 84 of a binary STL's header and triangle count");
    const std::uint64_t count = little_u32(bytes_.data() + kBinaryHeaderBytes);
    fail("", "not an STL file: it does not start with 'solid' (ASCII STL), and as binary STL its count of " +
                 std::to_string(count) + " triangles needs 84 + 50 x " + std::to_string(count) + " = " +
                 std::to_string(kBinaryPreambleBytes + kBinaryTriangleBytes * count) + " bytes, the file has " +
                 std::to_string(size));
  }

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& what) const { throw InputError(path_, where, what); }

  Soup parse_binary(std::uint64_t count) const {
    if (count > kMaxTriangles) fail("", "binary STL of " + std::to_string(count) + " triangles: too many");
    Soup soup;
    soup.triangles.reserve(count);
    soup.where.reserve(count);
    for (std::uint64_t t = 0; t < count; ++t) {
      const char* record = bytes_.data() + kBinaryPreambleBytes + kBinaryTriangleBytes * t;
      const char* corners = record + 12;  // after the facet normal (unused: the corners' order is the orientation)
      std::array<Vec3, 3> tri;
      for (int c = 0; c < 3; ++c)
        for (int a = 0; a < 3; ++a) tri[c][a] = little_float(corners + 12 * c + 4 * a);
      soup.where.push_back("triangle " + std::to_string(t + 1) + " (binary STL)");
      soup.triangles.push_back(tri);
    }
    return soup;
  }

  struct Token {
    std::string text;
    int line;
  };

  // Whitespace-separated words with their line numbers; the rest of a "solid" or "endsolid" line is
  // the solid's name, which may contain anything, and is skipped.
  std::vector<Token> tokenize() const {
    std::vector<Token> out;
    int line = 1;
    std::size_t k = 0;
    const std::size_t n = bytes_.size();
    while (k < n) {
      const char c = bytes_[k];
      if (c == '\n') ++line;
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v') {
        ++k;
        continue;
      }
      const std::size_t start = k;
      while (k < n && !std::isspace(static_cast<unsigned char>(bytes_[k]))) ++k;
      out.push_back({bytes_.substr(start, k - start), line});
      const std::string word = lower(out.back().text);
      if (word == "solid" || word == "endsolid")
        while (k < n && bytes_[k] != '\n') ++k;
    }
    return out;
  }

  Soup parse_ascii() const {
    const std::vector<Token> tokens = tokenize();
    std::size_t k = 0;
    const auto at_line = [&](std::size_t i) {
      return "line " + std::to_string(i < tokens.size() ? tokens[i].line : tokens.back().line);
    };
    const auto expect = [&](const char* word) {
      if (k >= tokens.size()) fail(at_line(k), std::string("ASCII STL ends early: expected '") + word + "'");
      if (lower(tokens[k].text) != word)
        fail(at_line(k), std::string("ASCII STL: expected '") + word + "', found '" + tokens[k].text + "'");
      ++k;
    };
    const auto number = [&](const char* what) {
      if (k >= tokens.size()) fail(at_line(k), std::string("ASCII STL ends early: expected ") + what);
      const std::string& s = tokens[k].text;
      const char* first = s.data() + (!s.empty() && s.front() == '+' ? 1 : 0);
      double v = 0;
      const auto [end, ec] = std::from_chars(first, s.data() + s.size(), v);
      if (ec != std::errc() || end != s.data() + s.size())
        fail(at_line(k), std::string("ASCII STL: expected ") + what + ", found '" + s + "'");
      ++k;
      return v;
    };
    Soup soup;
    while (k < tokens.size()) {
      expect("solid");
      while (k < tokens.size() && lower(tokens[k].text) == "facet") {
        const std::size_t facet = k;
        ++k;
        expect("normal");
        for (int a = 0; a < 3; ++a) number("a normal component");
        expect("outer");
        expect("loop");
        std::array<Vec3, 3> tri;
        for (int c = 0; c < 3; ++c) {
          expect("vertex");
          for (int a = 0; a < 3; ++a) tri[c][a] = number("a vertex coordinate");
        }
        expect("endloop");
        expect("endfacet");
        if (soup.triangles.size() >= kMaxTriangles) fail(at_line(facet), "ASCII STL: too many triangles");
        soup.where.push_back(at_line(facet) + " (facet " + std::to_string(soup.triangles.size() + 1) + ")");
        soup.triangles.push_back(tri);
      }
      expect("endsolid");
    }
    return soup;
  }

  std::string path_;
  std::string bytes_;
};

std::string read_bytes(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "", "STL file not found");
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, "", "not a regular file (an STL file expected)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "STL file cannot be read");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "STL file cannot be read");
  return std::move(buffer).str();
}

// Each edge (lower index first) of every triangle, sorted: the mesh is closed when each occurs
// exactly twice.
bool every_edge_twice(const std::vector<std::array<int, 3>>& triangles) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * triangles.size());
  for (const auto& t : triangles)
    for (int e = 0; e < 3; ++e) edges.emplace_back(std::minmax(t[e], t[(e + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i != 2) return false;
    i = j;
  }
  return true;
}

}  // namespace

std::shared_ptr<const TriangleMesh> read_stl(const std::string& path, double scale) {
  if (!std::isfinite(scale) || !(scale > 0))
    throw InputError(path, "scale", "expected a finite scale > 0, found " + number_text(scale));
  const Soup soup = StlParser(path, read_bytes(path)).parse();
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = path;
  std::map<std::array<double, 3>, int> index_of;  // exact coordinates → vertex index (welding)
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
    std::array<int, 3> tri{};
    for (int c = 0; c < 3; ++c) {
      const Vec3& read = soup.triangles[t][c];
      if (!read.allFinite())
        throw InputError(path, soup.where[t], "vertex " + std::to_string(c + 1) + " is not finite (" + number_text(read.x()) +
                                                  ", " + number_text(read.y()) + ", " + number_text(read.z()) + ")");
      // + 0.0 turns −0 into +0, so that both spellings of a coordinate weld into one vertex.
      const Vec3 v = read * scale + Vec3::Zero();
      if (!v.allFinite())
        throw InputError(path, soup.where[t], "vertex " + std::to_string(c + 1) + " times the scale " + number_text(scale) +
                                                  " is not finite");
      const auto [it, added] = index_of.emplace(std::array<double, 3>{v.x(), v.y(), v.z()}, static_cast<int>(mesh->vertices.size()));
      if (added) mesh->vertices.push_back(v);
      tri[c] = it->second;
    }
    if (tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2]) mesh->triangles.push_back(tri);
  }
  if (mesh->triangles.empty())
    throw InputError(path, "", soup.triangles.empty() ? "empty mesh: the STL file has no triangles"
                                                      : "empty mesh: every triangle has two corners at the same point");
  mesh->closed = every_edge_twice(mesh->triangles);
  return mesh;
}

}  // namespace robotour
