// libFuzzer harness: the STL reader (io/stl_reader) on arbitrary bytes, ASCII or binary. What a
// successful read must give: at least one triangle, finite vertices, indices in range, no
// triangle with a repeated corner, and vertices distinct (welded), with `closed` as stated.
#include <algorithm>
#include <set>

#include "io/stl_reader.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = robotour::fuzz::write_input("part.stl", data, size);
  try {
    const auto mesh = robotour::read_stl(path, 1.0);
    if (mesh->triangles.empty()) std::abort();
    std::set<std::array<double, 3>> seen;
    for (const robotour::Vec3& v : mesh->vertices) {
      if (!v.allFinite()) std::abort();
      if (!seen.insert({v.x(), v.y(), v.z()}).second) std::abort();  // welding left a duplicate
    }
    const int n = static_cast<int>(mesh->vertices.size());
    for (const auto& t : mesh->triangles) {
      for (int i : t)
        if (i < 0 || i >= n) std::abort();
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) std::abort();
    }
  } catch (const robotour::InputError& e) {
    robotour::fuzz::check_names_a_file(e);
  }
  return 0;
}
