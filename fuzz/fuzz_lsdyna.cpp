// libFuzzer harness: an LS-DYNA keyword deck, read and assembled into a model (not run).
#include "cases/lsdyna_import.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)dermadyn::cases::import_lsdyna(dermadyn::fuzz::as_file(data, size, ".k"),
                                         dermadyn::io::deck_units("mm-ms-g-N-MPa"));
  } catch (const dermadyn::io::InputError&) {
  }
  return 0;
}
