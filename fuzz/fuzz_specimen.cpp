// libFuzzer harness: a specimen file (`dermadyn data reduce`) read and checked, and its record
// (tests/data/specimen_record.csv when the file names it) reduced.
#include "fuzz/fuzz_input.hpp"
#include "io/specimen_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dermadyn::fuzz::read_yaml(data, size, [](const std::string& path) {
    const dermadyn::io::Specimen s = dermadyn::io::read_specimen(path);
    (void)dermadyn::io::reduce_specimen(s);
  });
}
