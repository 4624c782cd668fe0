// libFuzzer harness: a study file (masses, velocities, configurations and their case keys).
#include "fuzz/fuzz_input.hpp"
#include "study/study_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dermadyn::fuzz::read_yaml(
      data, size, [](const std::string& path) { (void)dermadyn::study::read_study(path); });
}
