// Tests of the STL reader: both layouts give the same welded mesh, closedness, scale, and every
// bad input is an InputError naming the file (and the line or triangle).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "io/input_error.hpp"
#include "io/stl_reader.hpp"
#include "tests/support/stl_files.hpp"

namespace fs = std::filesystem;
using namespace robotour;
using namespace robotour::testing;

namespace {

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("robotour-test-stl-" + std::to_string(::getpid()) + "-" + name)).string();
}

std::string write_temp(const std::string& name, const std::string& bytes) {
  const std::string p = temp_path(name);
  write_bytes(p, bytes);
  return p;
}

// A unit cube as 12 triangles, outward-facing.
std::vector<StlTriangle> cube() {
  std::vector<StlTriangle> out;
  auto corner = [](int i) { return std::array<float, 3>{float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)}; };
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    out.push_back({corner(f[0]), corner(f[1]), corner(f[2])});
    out.push_back({corner(f[0]), corner(f[2]), corner(f[3])});
  }
  return out;
}

void expect_error(const std::string& path, double scale, const std::string& where, const std::string& fragment) {
  try {
    read_stl(path, scale);
    ADD_FAILURE() << "accepted " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file, path);
    EXPECT_EQ(e.where, where) << e.what();
    EXPECT_NE(e.detail.find(fragment), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(StlReader, WeldsTheCubeAndFindsItClosed) {
  const std::string p = write_temp("cube.stl", binary_stl(cube()));
  const auto mesh = read_stl(p, 1.0);
  EXPECT_EQ(mesh->vertices.size(), 8u);  // 36 corners as written, 8 distinct points
  EXPECT_EQ(mesh->triangles.size(), 12u);
  EXPECT_TRUE(mesh->closed);
  EXPECT_EQ(mesh->source, p);
  fs::remove(p);
}

TEST(StlReader, AsciiAndBinaryGiveTheSameMeshAndScaleIsApplied) {
  const std::string a = write_temp("tet_ascii.stl", ascii_stl(tetrahedron()));
  // A binary header that starts with "solid", as several exporters write: the size decides.
  const std::string b = write_temp("tet_binary.stl", binary_stl(tetrahedron(), "solid exported by a CAD tool"));
  const auto ma = read_stl(a, 0.001);
  const auto mb = read_stl(b, 0.001);
  ASSERT_EQ(ma->vertices.size(), 4u);
  EXPECT_EQ(ma->vertices, mb->vertices);
  EXPECT_EQ(ma->triangles, mb->triangles);
  EXPECT_TRUE(ma->closed);
  // Vertices in order of first appearance: a, c, b of the first triangle, then d.
  EXPECT_EQ(ma->vertices[1], Vec3(0, 0.001, 0));
  EXPECT_EQ(ma->vertices[2], Vec3(0.001, 0, 0));
  EXPECT_EQ(ma->triangles[0], (std::array<int, 3>{0, 1, 2}));
  fs::remove(a);
  fs::remove(b);
}

TEST(StlReader, ReadsUpperCaseKeywordsAndSeveralSolids) {
  const std::string p = write_temp("two.stl", ascii_stl({tetrahedron()[0], tetrahedron()[1]}, "A") +
                                                  "SOLID B\nFACET NORMAL 0 0 0\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 0 0 1\n"
                                                  "VERTEX 0 1 0\nENDLOOP\nENDFACET\n" +
                                                  "facet normal 0 0 0 outer loop vertex 1 0 0 vertex 0 1 0 vertex 0 0 1 "
                                                  "endloop endfacet endsolid B\n");
  const auto mesh = read_stl(p, 1.0);
  EXPECT_EQ(mesh->triangles.size(), 4u);
  EXPECT_TRUE(mesh->closed);
  fs::remove(p);
}

TEST(StlReader, AnOpenMeshIsAcceptedAsNotClosed) {
  std::vector<StlTriangle> open = cube();
  open.pop_back();  // one missing triangle leaves three edges with one neighbour
  const std::string p = write_temp("open.stl", binary_stl(open));
  const auto mesh = read_stl(p, 1.0);
  EXPECT_EQ(mesh->triangles.size(), 11u);
  EXPECT_FALSE(mesh->closed);
  // Three triangles on one edge (a fin) is not closed either.
  std::vector<StlTriangle> fin = tetrahedron();
  fin.push_back({std::array<float, 3>{0, 0, 0}, {1, 0, 0}, {0, -1, 0}});
  write_bytes(p, binary_stl(fin));
  EXPECT_FALSE(read_stl(p, 1.0)->closed);
  fs::remove(p);
}

TEST(StlReader, DropsTrianglesThatWeldingCollapses) {
  std::vector<StlTriangle> tris = tetrahedron();
  tris.push_back({std::array<float, 3>{0, 0, 0}, {0, 0, 0}, {1, 0, 0}});
  const std::string p = write_temp("degenerate.stl", ascii_stl(tris));
  const auto mesh = read_stl(p, 1.0);
  EXPECT_EQ(mesh->triangles.size(), 4u);
  EXPECT_TRUE(mesh->closed);
  fs::remove(p);
}

TEST(StlReader, MissingFileNamesIt) { expect_error(temp_path("absent.stl"), 1.0, "", "STL file not found"); }

TEST(StlReader, TextThatIsNotStl) {
  const std::string p = write_temp("text.stl", "x,y,z\n1,2,3\n");
  expect_error(p, 1.0, "", "not an STL file");
  // Long enough for a binary header, but the count does not match the size.
  write_bytes(p, std::string(200, 'x'));
  expect_error(p, 1.0, "", "the file has 200");
  fs::remove(p);
}

TEST(StlReader, BrokenAsciiNamesTheLine) {
  const std::string p = write_temp("broken.stl", "solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0 zero\n");
  expect_error(p, 1.0, "line 4", "expected a vertex coordinate, found 'zero'");
  write_bytes(p, "solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\n");
  expect_error(p, 1.0, "line 4", "ends early: expected 'vertex'");
  fs::remove(p);
}

TEST(StlReader, EmptyMeshIsAnError) {
  const std::string p = write_temp("empty.stl", "solid nothing\nendsolid nothing\n");
  expect_error(p, 1.0, "", "empty mesh");
  write_bytes(p, binary_stl({}));
  expect_error(p, 1.0, "", "empty mesh");
  write_bytes(p, "");
  expect_error(p, 1.0, "", "not an STL file");
  fs::remove(p);
}

TEST(StlReader, NonFiniteVerticesAreErrors) {
  std::vector<StlTriangle> tris = tetrahedron();
  tris[2][1][0] = std::numeric_limits<float>::quiet_NaN();
  const std::string p = write_temp("nan.stl", binary_stl(tris));
  expect_error(p, 1.0, "triangle 3 (binary STL)", "vertex 2 is not finite");
  write_bytes(p, "solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex inf 0 0\nvertex 0 1 0\n"
                 "endloop\nendfacet\nendsolid\n");
  expect_error(p, 1.0, "line 2 (facet 1)", "vertex 2 is not finite");
  // Finite as read, infinite once scaled.
  write_bytes(p, binary_stl({{std::array<float, 3>{0, 0, 0}, {3e38f, 0, 0}, {0, 1, 0}}}));
  expect_error(p, 1e300, "triangle 1 (binary STL)", "times the scale");
  fs::remove(p);
}

TEST(StlReader, ScaleMustBePositiveAndFinite) {
  const std::string p = write_temp("tet.stl", binary_stl(tetrahedron()));
  for (double s : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()})
    expect_error(p, s, "scale", "expected a finite scale > 0");
  fs::remove(p);
}
