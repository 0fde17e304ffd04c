// libFuzzer harness: the job-file parser (io/job_file) on arbitrary bytes. The job sits in a folder
// with two points files (points.csv; normals.csv with surface normals, for six-axis jobs), a
// URDF robot and an STL part (part.stl), so relative references in the input can resolve. A job that parses must describe
// itself as YAML that parses again (robotour validate relies on it).
#include <fstream>

#include "io/job_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

void write_text(const std::string& name, const std::string& text) {
  std::ofstream(robotour::fuzz::scratch_dir() / name) << text;
}

void write_neighbours() {
  write_text("points.csv", "x,y,z\n1.0,0.2,0.3\n1.0,-0.2,0.3\n1.0,0.0,0.5\n");
  // With surface normals, for six-axis jobs (docs/six_axis.md).
  write_text("normals.csv", "x,y,z,nx,ny,nz\n0.5,0.2,0.1,-1,0,0\n0.5,-0.2,0.1,-1,0,0.2\n0.45,0.0,-0.1,-0.94,0,0.34\n");
  // A closed tetrahedron as ASCII STL, for mesh obstacles (file: part.stl).
  write_text("part.stl", "solid t\n"
                         "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
                         "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
                         "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
                         "facet normal 0 0 0\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
                         "endsolid t\n");
  std::ifstream urdf(ROBOTOUR_FUZZ_ROBOT_URDF);
  write_text("robot.urdf", std::string(std::istreambuf_iterator<char>(urdf), {}));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool ready = (write_neighbours(), true);
  (void)ready;
  const std::string path = robotour::fuzz::write_input("job.yaml", data, size);
  robotour::JobConfig job;
  try {
    job = robotour::parse_job_file(path);
  } catch (const robotour::InputError& e) {
    robotour::fuzz::check_names_a_file(e);
    return 0;
  }
  write_text("described.yaml", robotour::describe_job(job));
  (void)robotour::parse_job_file((robotour::fuzz::scratch_dir() / "described.yaml").string());
  return 0;
}
