// libFuzzer harness: the points CSV reader (io/points_csv) on arbitrary bytes.
#include <cmath>

#include "io/points_csv.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = robotour::fuzz::write_input("points.csv", data, size);
  try {
    for (const robotour::Vec3& p : robotour::read_points_csv(path))
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) std::abort();
  } catch (const robotour::InputError& e) {
    robotour::fuzz::check_names_a_file(e);
  }
  return 0;
}
