#pragma once
/// @file fuzz_input.hpp
/// What every harness shares: the fuzzer's bytes as a file (the readers take paths), and the
/// errors a reader may throw for bad input. Anything else that escapes a reader (another
/// exception, a crash, a leak, a sanitizer report) is a finding.

#include "io/input_error.hpp"
#include "material/parameter.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace dermadyn::fuzz {

/// Writes the input to one file per process (named with `extension`) and returns its path.
inline std::string as_file(const std::uint8_t* data, std::size_t size, const char* extension) {
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("dermadyn-fuzz-" + std::to_string(::getpid()) + extension);
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

/// Runs a YAML reader on the input: its refusals (InputError, InvalidParameter) are the
/// expected outcome of bad input; anything else escapes to libFuzzer as a finding.
template <class Read> int read_yaml(const std::uint8_t* data, std::size_t size, Read read) {
  try {
    read(as_file(data, size, ".yaml"));
  } catch (const io::InputError&) {
  } catch (const material::InvalidParameter&) {
  }
  return 0;
}

} // namespace dermadyn::fuzz
