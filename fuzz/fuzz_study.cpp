// libFuzzer harness: a study file (masses, velocities, configurations and their case keys).
#include "fuzz/fuzz_input.hpp"
#include "io/input_error.hpp"
#include "material/parameter.hpp"
#include "study/study_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)dermadyn::study::read_study(dermadyn::fuzz::as_file(data, size, ".yaml"));
  } catch (const dermadyn::io::InputError&) {
  } catch (const dermadyn::material::InvalidParameter&) {
  }
  return 0;
}
