// libFuzzer harness: a case file (setup, keys, materials), read and checked without building.
#include "fuzz/fuzz_input.hpp"
#include "io/case_file.hpp"
#include "io/input_error.hpp"
#include "material/parameter.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)dermadyn::io::load_case(dermadyn::fuzz::as_file(data, size, ".yaml"),
                                  dermadyn::io::CaseStage::values);
  } catch (const dermadyn::io::InputError&) {
  } catch (const dermadyn::material::InvalidParameter&) {
  }
  return 0;
}
