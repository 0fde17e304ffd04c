// libFuzzer harness: the URDF loader (io/urdf_loader, urdfdom underneath) on arbitrary bytes,
// with the default chain choice (root link, the only leaf, the first three revolute joints).
#include "io/urdf_loader.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  robotour::UrdfChainSpec spec;
  spec.file = robotour::fuzz::write_input("robot.urdf", data, size);
  try {
    const robotour::RobotModel model = robotour::load_urdf_model(spec);
    (void)model;
  } catch (const robotour::InputError& e) {
    robotour::fuzz::check_names_a_file(e);
  }
  return 0;
}
