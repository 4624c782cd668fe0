// libFuzzer harness: a material file (any law).
#include "fuzz/fuzz_input.hpp"
#include "io/input_error.hpp"
#include "io/material_file.hpp"
#include "material/parameter.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)dermadyn::io::read_material_file(dermadyn::fuzz::as_file(data, size, ".yaml"));
  } catch (const dermadyn::io::InputError&) {
  } catch (const dermadyn::material::InvalidParameter&) {
  }
  return 0;
}
