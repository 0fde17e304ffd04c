// Tests of the task point CSV reader: accepted layouts, and errors that name file and line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/input_error.hpp"
#include "io/points_csv.hpp"

namespace fs = std::filesystem;
using namespace robotour;

namespace {

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path p =
      fs::temp_directory_path() / ("robotour-test-points-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// Reading must fail with an InputError that names the file, the line and the problem.
void expect_error(const std::string& text, const std::string& where, const std::string& fragment) {
  const fs::path p = write_file("bad.csv", text);
  try {
    read_points_csv(p.string());
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file, p.string());
    EXPECT_EQ(e.where, where) << e.what();
    EXPECT_NE(e.detail.find(fragment), std::string::npos) << e.what();
  }
  fs::remove(p);
}

}  // namespace

TEST(PointsCsv, ReadsPointsWithCommentsBlankLinesAndWhitespace) {
  const fs::path p = write_file("ok.csv",
                                "# drilling holes\r\n\r\n x , y,z \r\n1.0,-0.55,0.20\r\n"
                                "  1e0 , +0.5 , 25e-2   # trailing comment\n\n#last\n-1,0,.5");
  const std::vector<Vec3> pts = read_points_csv(p.string());
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_EQ(pts[0], Vec3(1.0, -0.55, 0.20));
  EXPECT_EQ(pts[1], Vec3(1.0, 0.5, 0.25));
  EXPECT_EQ(pts[2], Vec3(-1.0, 0.0, 0.5));
  fs::remove(p);
}

TEST(PointsCsv, ReadsTheBundledPointSets) {
  const fs::path dir = fs::path(ROBOTOUR_SOURCE_DIR) / "jobs" / "points";
  const std::vector<Vec3> paper8 = read_points_csv((dir / "paper8.csv").string());
  ASSERT_EQ(paper8.size(), 8u);
  EXPECT_EQ(paper8[0], Vec3(1.0, -0.55, 0.20));  // P1 of docs/problem.md
  EXPECT_EQ(paper8[7], Vec3(1.0, 0.35, 1.05));   // P8
  EXPECT_EQ(read_points_csv((dir / "task100.csv").string()).size(), 100u);
}

TEST(PointsCsv, HeaderOnlyGivesNoPoints) {
  const fs::path p = write_file("empty.csv", "x,y,z\n");
  EXPECT_TRUE(read_points_csv(p.string()).empty());
  fs::remove(p);
}

TEST(PointsCsv, ErrorsNameFileAndLine) {
  expect_error("", "line 1", "empty file");
  expect_error("# only a comment\n", "line 1", "empty file");
  expect_error("x,y\n1,2\n", "line 1", "header 'x,y,z'");
  expect_error("\n\nX,Y,Z\n", "line 3", "header 'x,y,z'");
  expect_error("1,2,3\n", "line 1", "header");
  expect_error("x,y,z\n1,2,3\n1,2\n", "line 3", "expected 3 columns");
  expect_error("x,y,z\n1,2,3,4\n", "line 2", "found 4");
  expect_error("x,y,z\n1,abc,3\n", "line 2", "column y: expected a number, found 'abc'");
  expect_error("x,y,z\n1,2,\n", "line 2", "column z");
  expect_error("x,y,z\n1,2,3m\n", "line 2", "'3m'");
  expect_error("x,y,z\nnan,2,3\n", "line 2", "column x: expected a finite number");
  expect_error("x,y,z\n1,inf,3\n", "line 2", "finite");
  expect_error("x,y,z\n1,2,1e999\n", "line 2", "column z");
}

TEST(PointsCsv, MissingFileIsAnInputError) {
  try {
    read_points_csv("/nonexistent/dir/points.csv");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file, "/nonexistent/dir/points.csv");
    EXPECT_NE(e.detail.find("cannot open"), std::string::npos);
  }
}

TEST(PointsCsv, ReadsNormalsAndNormalisesThem) {
  const fs::path p = write_file("normals.csv",
                                "x,y,z,nx,ny,nz\n1,0,0.5, 0,0,2\n0.5, 0.5, 0.2, 1e200,0,-1e200 # huge\n"
                                "0,1,0, 0,3e-300,4e-300\n");
  const TaskPointsCsv read = read_task_points_csv(p.string());
  ASSERT_EQ(read.points.size(), 3u);
  ASSERT_EQ(read.normals.size(), 3u);
  EXPECT_EQ(read.points[1], Vec3(0.5, 0.5, 0.2));
  EXPECT_EQ(read.normals[0], Vec3(0, 0, 1));
  EXPECT_NEAR((read.normals[1] - Vec3(1, 0, -1) / std::sqrt(2.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((read.normals[2] - Vec3(0, 0.6, 0.8)).norm(), 0.0, 1e-15);
  EXPECT_EQ(read_points_csv(p.string()).size(), 3u);  // the points alone
  fs::remove(p);
}

TEST(PointsCsv, WithoutNormalColumnsThereAreNoNormals) {
  const fs::path p = write_file("plain.csv", "x,y,z\n1,2,3\n");
  EXPECT_TRUE(read_task_points_csv(p.string()).normals.empty());
  fs::remove(p);
}

TEST(PointsCsv, NormalErrorsNameFileLineAndColumn) {
  expect_error("x,y,z,nx,ny,nz\n1,2,3,0,0,1\n1,2,3,0,0,0\n", "line 3", "nonzero surface normal");
  expect_error("x,y,z,nx,ny,nz\n1,2,3,0,0\n", "line 2", "expected 6 columns");
  expect_error("x,y,z,nx,ny,nz\n1,2,3,0,nan,1\n", "line 2", "column ny: expected a finite number");
  expect_error("x,y,z,nx,ny,nz\n1,2,3,0,0,1e999\n", "line 2", "column nz");
  expect_error("x,y,z,nx\n", "line 1", "'x,y,z,nx,ny,nz'");
}
