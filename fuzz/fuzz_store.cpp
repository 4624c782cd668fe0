// libFuzzer harness: a study's results store (an SQLite file) opened and read back, as
// `dermadyn report` and a resumed study do. A store that is not one is a runtime_error.
#include "fuzz/fuzz_input.hpp"
#include "study/results_store.hpp"

#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = dermadyn::fuzz::as_file(data, size, ".sqlite");
  std::filesystem::remove(path + "-wal");
  std::filesystem::remove(path + "-shm");
  try {
    const dermadyn::study::ResultsStore store(path);
    (void)store.cases();
    (void)store.study();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
