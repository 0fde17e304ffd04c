// The robot presets (solvers/robot/presets.hpp): every listed name builds a valid model, an
// unknown name is a ModelError.
#include <gtest/gtest.h>

#include <string>

#include "solvers/robot/presets.hpp"

using namespace robotour;

TEST(Presets, ValidAndListed) {
  for (const std::string& name : preset_names()) EXPECT_NO_THROW(make_preset(name).validate()) << name;
  EXPECT_THROW(make_preset("no-such-robot"), ModelError);
  EXPECT_EQ(make_preset("puma560").fingerprint(), make_puma560().fingerprint());
}
