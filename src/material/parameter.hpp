#pragma once
/// @file parameter.hpp
/// One declaration per material parameter: name (the key it has in a material file), unit,
/// valid range and a one-line meaning. Laws check their values against these declarations when
/// they are built; the YAML reader and writer use the same declarations for keys and comments.

#include <stdexcept>
#include <string>
#include <string_view>

namespace dermadyn::material {

/// How an end of a valid range is treated.
enum class Bound { open, closed };

/// A parameter value outside its declared range, or an inconsistent set of values.
/// `key` is the material-file key (with `[i]` for the i-th entry of a list).
class InvalidParameter : public std::invalid_argument {
public:
  InvalidParameter(std::string key, std::string expected, std::string found);
  [[nodiscard]] const std::string& key() const { return key_; }
  [[nodiscard]] const std::string& expected() const { return expected_; }
  [[nodiscard]] const std::string& found() const { return found_; }

private:
  std::string key_;
  std::string expected_;
  std::string found_;
};

/// Declaration of one scalar parameter (or of each entry of a list parameter).
struct ParamSpec {
  std::string_view key;
  std::string_view unit;
  double lo;
  Bound lo_bound;
  double hi;
  Bound hi_bound;
  std::string_view meaning;
  bool nonzero = false;

  /// The last part of the dotted key: the name inside its YAML map ("mu_MPa" of "ogden.mu_MPa").
  [[nodiscard]] constexpr std::string_view leaf() const {
    const auto dot = key.rfind('.');
    return dot == std::string_view::npos ? key : key.substr(dot + 1);
  }
  /// "(0, 0.5) -" style text of the valid range with the unit.
  [[nodiscard]] std::string range_text() const;
  /// Throws InvalidParameter unless `value` is finite and in range. `index` >= 0 names a list
  /// entry in the message.
  void check(double value, int index = -1) const;
};

/// Formats a double the way messages and files show it (shortest round-trip form).
[[nodiscard]] std::string format_number(double value);

/// `key` or `key[index]`.
[[nodiscard]] std::string indexed_key(std::string_view key, int index);

} // namespace dermadyn::material
