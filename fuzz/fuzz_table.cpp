// libFuzzer harness: a CSV table as `dermadyn data` and `dermadyn fit` read them (a time column
// that must rise, the stress and stretch columns of a tension test).
#include "fuzz/fuzz_input.hpp"
#include "io/input_error.hpp"
#include "io/table_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = dermadyn::fuzz::as_file(data, size, ".csv");
  for (const dermadyn::io::TableRules& rules :
       {dermadyn::io::TableRules{{"time_ms"}, "time_ms", 2},
        dermadyn::io::TableRules{{"stretch", "eng_stress_MPa"}, "stretch", 2}}) {
    try {
      (void)dermadyn::io::read_table(path, rules);
    } catch (const dermadyn::io::InputError&) {
    }
  }
  return 0;
}
