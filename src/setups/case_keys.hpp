#pragma once
/// @file case_keys.hpp
/// The keys of a case file, each declared once with its unit, default, valid range and meaning:
/// `dermadyn new` writes them with their comments, the case reader checks against them.

#include "material/material.hpp"

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace dermadyn::setups {

/// `material`: a built-in set or a material file (relative to the case file), which the case
/// reader resolves and stores with CaseValues::set_material.
enum class KeyKind { number, integer, text, boolean, choice, material };

struct CaseKey {
  std::string_view key;
  KeyKind kind;
  std::string_view default_value; ///< as written in YAML
  std::string_view unit;          ///< "-" when dimensionless
  std::string_view meaning;
  double lo = 0.0; ///< numbers and integers: inclusive range
  double hi = 0.0;
  std::string_view choices = {}; ///< choice: "a|b|c"
};

using CaseValue = std::variant<double, long, bool, std::string>;

/// Parses `text` for `key`; on failure returns "expected ..." (the caller adds file and line).
[[nodiscard]] std::variant<CaseValue, std::string> parse_value(const CaseKey& key,
                                                               const std::string& text);

/// "a number in [0, 1] 1/s" style description of what a key accepts.
[[nodiscard]] std::string expected_text(const CaseKey& key);

/// Checked values of one case.
class CaseValues {
public:
  void set(std::string key, CaseValue value) { values_[std::move(key)] = std::move(value); }
  [[nodiscard]] double number(const std::string& key) const;
  [[nodiscard]] long integer(const std::string& key) const;
  [[nodiscard]] bool boolean(const std::string& key) const;
  [[nodiscard]] const std::string& text(const std::string& key) const;
  /// Materials of the `material`-kind keys, resolved by the case reader.
  void set_material(std::string key, material::Material m) {
    materials_.insert_or_assign(std::move(key), std::move(m));
  }
  [[nodiscard]] const material::Material& material(const std::string& key) const;

private:
  [[nodiscard]] const CaseValue& at(const std::string& key) const;
  std::map<std::string, CaseValue, std::less<>> values_;
  std::map<std::string, material::Material, std::less<>> materials_;
};

} // namespace dermadyn::setups
