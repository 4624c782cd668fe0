// libFuzzer harness: a material file (any law).
#include "fuzz/fuzz_input.hpp"
#include "io/material_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dermadyn::fuzz::read_yaml(
      data, size, [](const std::string& path) { (void)dermadyn::io::read_material_file(path); });
}
