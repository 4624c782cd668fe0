// libFuzzer harness: a case file (setup, keys, materials), read and checked without building.
#include "fuzz/fuzz_input.hpp"
#include "io/case_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dermadyn::fuzz::read_yaml(data, size, [](const std::string& path) {
    (void)dermadyn::io::load_case(path, dermadyn::io::CaseStage::values);
  });
}
