// libFuzzer harness: a case file (setup, keys, materials), read and checked without building.
#include "cases/case_file.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dermadyn::fuzz::read_yaml(data, size, [](const std::string& path) {
    (void)dermadyn::cases::load_case(path, dermadyn::cases::CaseStage::values);
  });
}
