#pragma once
/// @file input_error.hpp
/// The one error type for bad input files: it names the file, line, key, what was expected
/// and what was found.

#include <stdexcept>
#include <string>

namespace dermadyn::io {

class InputError : public std::runtime_error {
public:
  /// `line` is 1-based; 0 when the whole file is at fault (e.g. it cannot be opened).
  InputError(std::string file, int line, std::string key, std::string expected, std::string found);
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] const std::string& key() const { return key_; }
  [[nodiscard]] const std::string& expected() const { return expected_; }
  [[nodiscard]] const std::string& found() const { return found_; }

private:
  std::string file_;
  int line_;
  std::string key_;
  std::string expected_;
  std::string found_;
};

} // namespace dermadyn::io
