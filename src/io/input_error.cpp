#include "io/input_error.hpp"

#include <fmt/format.h>

namespace dermadyn::io {
namespace {

/// The most characters of one part of a message: a value pasted by mistake (a whole file in
/// one key) must not flood the terminal.
constexpr std::size_t kMaxPart = 200;

std::string shortened(const std::string& text) {
  if (text.size() <= kMaxPart) {
    return text;
  }
  return fmt::format("{}... ({} characters)", text.substr(0, kMaxPart), text.size());
}

std::string message(const std::string& file, int line, const std::string& key,
                    const std::string& expected, const std::string& found) {
  const std::string where = line > 0 ? fmt::format("{}:{}", file, line) : file;
  const std::string what = key.empty() ? std::string() : fmt::format(" key '{}':", shortened(key));
  return fmt::format("{}:{} expected {}, found {}", where, what, expected, shortened(found));
}

} // namespace

InputError::InputError(std::string file, int line, std::string key, std::string expected,
                       std::string found)
    : std::runtime_error(message(file, line, key, expected, found)), file_(std::move(file)),
      line_(line), key_(std::move(key)), expected_(std::move(expected)), found_(std::move(found)) {}

} // namespace dermadyn::io
