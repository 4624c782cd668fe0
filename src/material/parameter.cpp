#include "material/parameter.hpp"

#include <charconv>
#include <cmath>
#include <fmt/format.h>

namespace dermadyn::material {

InvalidParameter::InvalidParameter(std::string key, std::string expected, std::string found)
    : std::invalid_argument(
          fmt::format("parameter '{}': expected {}, found {}", key, expected, found)),
      key_(std::move(key)), expected_(std::move(expected)), found_(std::move(found)) {}

std::string format_number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string indexed_key(std::string_view key, int index) {
  if (index < 0) {
    return std::string(key);
  }
  return fmt::format("{}[{}]", key, index);
}

std::string ParamSpec::range_text() const {
  const auto end = [](double v) {
    if (std::isinf(v)) {
      return std::string(v < 0 ? "-inf" : "inf");
    }
    return format_number(v);
  };
  std::string text = fmt::format("{}{}, {}{}", lo_bound == Bound::open ? '(' : '[', end(lo),
                                 end(hi), hi_bound == Bound::open ? ')' : ']');
  if (unit != "-") {
    text += fmt::format(" {}", unit);
  }
  if (nonzero) {
    text += ", nonzero";
  }
  return text;
}

void ParamSpec::check(double value, int index) const {
  const bool above = lo_bound == Bound::open ? value > lo : value >= lo;
  const bool below = hi_bound == Bound::open ? value < hi : value <= hi;
  const bool ok = std::isfinite(value) && above && below && !(nonzero && value == 0.0);
  if (!ok) {
    throw InvalidParameter(indexed_key(key, index), fmt::format("a value in {}", range_text()),
                           format_number(value));
  }
}

} // namespace dermadyn::material
