// The HDF5 helpers (io/hdf5_util.hpp): datasets and attributes of every type round trip, and a
// shape mismatch or a file that is not HDF5 throws.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/hdf5_util.hpp"
#include "tests/support/cli_run.hpp"

using namespace robotour;

TEST(Hdf5Util, DatasetsAndAttributesRoundTrip) {
  const test_support::TempDir dir("robotour-test-hdf5");
  const std::string file = (dir.path / "t.h5").string();
  {
    h5::File f = h5::File::create(file);
    f.set_attribute("schema", "test/1");
    f.set_attribute("seed", 42);
    f.set_attribute("rate", 500.0);
    f.set_attribute("big_seed", std::uint64_t{18446744073709551615ull});
    f.set_attribute("limits", std::vector<double>{140, 140, 50});
    {
      h5::Group g = f.create_group("matrix");
      g.write("time", std::vector<double>{1, 2, 3, 4, 5, 6}, {2, 3}).set_attribute("unit", "s");
      g.write("slopes", std::vector<double>(2 * 2 * 6, 0.5), {2, 2, 6});
      g.write("iterations", std::vector<std::int32_t>{-1, 7});
      g.write("from_cache", std::vector<std::int8_t>{0, 1, 1, 0}, {2, 2});
      g.write("keys", std::vector<std::uint64_t>{0xFFFFFFFFFFFFFFFFull, 3});
      g.write("status", std::vector<std::string>{"optimal", "", "fallback", "ü"}, {2, 2});
      g.write("empty", std::vector<double>{});
      EXPECT_THROW(f.close(), h5::Error);  // g is still open
    }
    f.close();
  }
  const h5::File f = h5::File::open_read(file);
  EXPECT_EQ(f.string_attribute("schema"), "test/1");
  EXPECT_EQ(f.int_attribute("seed"), 42);
  EXPECT_EQ(f.double_attribute("rate"), 500.0);
  EXPECT_EQ(f.uint64_attribute("big_seed"), 18446744073709551615ull);
  EXPECT_EQ(f.uint64_attribute("seed"), 42u);
  EXPECT_EQ(f.double_array_attribute("limits"), (std::vector<double>{140, 140, 50}));
  EXPECT_FALSE(f.has_attribute("missing"));
  EXPECT_THROW(f.string_attribute("missing"), h5::Error);
  EXPECT_THROW(f.string_attribute("seed"), h5::Error);
  const h5::Group g = f.open_group("matrix");
  EXPECT_TRUE(g.has("time"));
  EXPECT_FALSE(g.has("nothing"));
  const auto time = g.read_double("time");
  EXPECT_EQ(time.shape, (h5::Shape{2, 3}));
  EXPECT_EQ(time.data, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(g.open_dataset("time").string_attribute("unit"), "s");
  EXPECT_EQ(g.read_double("slopes").shape, (h5::Shape{2, 2, 6}));
  EXPECT_EQ(g.read_int("iterations").data, (std::vector<std::int32_t>{-1, 7}));
  EXPECT_EQ(g.read_int8("from_cache").data, (std::vector<std::int8_t>{0, 1, 1, 0}));
  EXPECT_EQ(g.read_uint64("keys").data[0], 0xFFFFFFFFFFFFFFFFull);
  const auto status = g.read_string("status");
  EXPECT_EQ(status.shape, (h5::Shape{2, 2}));
  EXPECT_EQ(status.data, (std::vector<std::string>{"optimal", "", "fallback", "ü"}));
  EXPECT_TRUE(g.read_double("empty").data.empty());
  EXPECT_THROW(g.read_string("time"), h5::Error);
  EXPECT_THROW(g.read_double("status"), h5::Error);
  EXPECT_THROW(g.read_double("nothing"), h5::Error);
  EXPECT_EQ(g.children().size(), 7u);
}

TEST(Hdf5Util, ShapeMismatchAndBadFilesThrow) {
  const test_support::TempDir dir("robotour-test-hdf5");
  h5::File f = h5::File::create((dir.path / "s.h5").string());
  EXPECT_THROW(f.write("x", std::vector<double>{1, 2, 3}, {2, 2}), h5::Error);
  const std::string text = (dir.path / "text.h5").string();
  std::ofstream(text) << "not hdf5\n";
  EXPECT_FALSE(h5::File::is_hdf5(text));
  EXPECT_FALSE(h5::File::is_hdf5((dir.path / "missing.h5").string()));
  EXPECT_THROW(h5::File::open_read(text), h5::Error);
  EXPECT_THROW(h5::File::open_read((dir.path / "missing.h5").string()), h5::Error);
}
