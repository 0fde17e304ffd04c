// libFuzzer harness: the TSPLIB instance and tour readers (io/tsplib) on arbitrary bytes.
#include "io/tsplib.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = robotour::fuzz::write_input("instance.tsp", data, size);
  try {
    const robotour::TsplibInstance inst = robotour::read_tsplib_instance(path);
    inst.problem.validate();  // a successful read is a problem every solver accepts
  } catch (const robotour::InputError& e) {
    robotour::fuzz::check_names_a_file(e);
  }
  try {
    (void)robotour::read_tsplib_tour(path);
  } catch (const robotour::InputError& e) {
    robotour::fuzz::check_names_a_file(e);
  }
  return 0;
}
