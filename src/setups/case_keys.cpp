#include "setups/case_keys.hpp"

#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace dermadyn::setups {
namespace {

std::optional<double> to_number(const std::string& text) {
  double v = 0.0;
  const char* first = text.data() + (text.starts_with('+') ? 1 : 0);
  const auto [ptr, ec] = std::from_chars(first, text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

std::vector<std::string_view> split_choices(std::string_view choices) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (start <= choices.size()) {
    const std::size_t bar = std::min(choices.find('|', start), choices.size());
    out.push_back(choices.substr(start, bar - start));
    start = bar + 1;
  }
  return out;
}

} // namespace

std::string expected_text(const CaseKey& key) {
  const std::string unit = key.unit == "-" ? "" : fmt::format(" {}", key.unit);
  switch (key.kind) {
  case KeyKind::number:
    return fmt::format("a number in [{:g}, {:g}]{}", key.lo, key.hi, unit);
  case KeyKind::integer:
    return fmt::format("an integer in [{:g}, {:g}]", key.lo, key.hi);
  case KeyKind::boolean:
    return "true or false";
  case KeyKind::choice:
    return fmt::format("one of {}", fmt::join(split_choices(key.choices), ", "));
  case KeyKind::material:
    return "a built-in set (dermadyn material list) or a .yaml material file";
  default:
    return "a text value";
  }
}

std::variant<CaseValue, std::string> parse_value(const CaseKey& key, const std::string& text) {
  switch (key.kind) {
  case KeyKind::number:
  case KeyKind::integer: {
    const std::optional<double> v = to_number(text);
    const bool whole = v && std::floor(*v) == *v;
    if (!v || *v < key.lo || *v > key.hi || (key.kind == KeyKind::integer && !whole)) {
      return expected_text(key);
    }
    if (key.kind == KeyKind::integer) {
      return CaseValue(static_cast<long>(*v));
    }
    return CaseValue(*v);
  }
  case KeyKind::boolean:
    if (text == "true" || text == "false") {
      return CaseValue(text == "true");
    }
    return expected_text(key);
  case KeyKind::choice:
    for (const std::string_view c : split_choices(key.choices)) {
      if (c == text) {
        return CaseValue(text);
      }
    }
    return expected_text(key);
  default:
    if (text.empty()) {
      return expected_text(key);
    }
    return CaseValue(text);
  }
}

const CaseValue& CaseValues::at(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) {
    throw std::out_of_range("case value '" + key + "' was not read");
  }
  return it->second;
}

double CaseValues::number(const std::string& key) const {
  return std::get<double>(at(key));
}
long CaseValues::integer(const std::string& key) const {
  return std::get<long>(at(key));
}
bool CaseValues::boolean(const std::string& key) const {
  return std::get<bool>(at(key));
}
const std::string& CaseValues::text(const std::string& key) const {
  return std::get<std::string>(at(key));
}
const material::Material& CaseValues::material(const std::string& key) const {
  const auto it = materials_.find(key);
  if (it == materials_.end()) {
    throw std::out_of_range("material '" + key + "' was not resolved");
  }
  return it->second;
}

} // namespace dermadyn::setups
