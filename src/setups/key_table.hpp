#pragma once
/// @file key_table.hpp
/// A set-up's case keys bound to the members of its typed values: each key is declared once
/// (name, kind, default, unit, range, meaning and the member its value lands in). `keys()` is
/// the list `dermadyn new` writes and the case reader checks against; `read()` fills the typed
/// values from the checked case, so a set-up never looks a value up by its name.

#include "setups/case_keys.hpp"

#include <fmt/format.h>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace dermadyn::setups {

/// What a key of `kind` holds: a number a double, an integer a long, a boolean a bool, a text
/// or choice a std::string, a material a pointer to the case's resolved material (the case
/// values outlive the set-up's build).
template <class T> constexpr bool holds(KeyKind kind) {
  switch (kind) {
  case KeyKind::number:
    return std::is_same_v<T, double>;
  case KeyKind::integer:
    return std::is_same_v<T, long>;
  case KeyKind::boolean:
    return std::is_same_v<T, bool>;
  case KeyKind::material:
    return std::is_same_v<T, const material::Material*>;
  default: // text, choice
    return std::is_same_v<T, std::string>;
  }
}

/// The checked value of `key` in `v`, as a T.
template <class T> T value_of(const CaseValues& v, const std::string& key) {
  if constexpr (std::is_same_v<T, double>) {
    return v.number(key);
  } else if constexpr (std::is_same_v<T, long>) {
    return v.integer(key);
  } else if constexpr (std::is_same_v<T, bool>) {
    return v.boolean(key);
  } else if constexpr (std::is_same_v<T, std::string>) {
    return v.text(key);
  } else {
    static_assert(std::is_same_v<T, const material::Material*>,
                  "a key holds one of holds()'s types");
    return &v.material(key);
  }
}

/// One key and the member of `Values` that holds its value.
template <class Values> struct BoundKey {
  /// Throws std::logic_error (a programming error, caught by any test that builds the
  /// set-ups) for a key whose kind does not fit the member's type.
  template <class T>
  BoundKey(CaseKey k, T Values::*member)
      : key(k), read([member, name = std::string(k.key)](const CaseValues& v, Values& out) {
          out.*member = value_of<T>(v, name);
        }) {
    if (!holds<T>(k.kind)) {
      throw std::logic_error(
          fmt::format("case key '{}': its kind does not fit its member's type", k.key));
    }
  }
  CaseKey key;
  std::function<void(const CaseValues&, Values&)> read;
};

/// The keys of one set of typed values.
template <class Values> class KeyTable {
public:
  explicit KeyTable(std::vector<BoundKey<Values>> keys) : keys_(std::move(keys)) {}

  /// The keys in declaration order.
  [[nodiscard]] std::vector<CaseKey> keys() const {
    std::vector<CaseKey> out;
    out.reserve(keys_.size());
    for (const BoundKey<Values>& b : keys_) {
      out.push_back(b.key);
    }
    return out;
  }

  /// Every key's checked value of `v` into its member of `out` (the other members keep theirs).
  void read(const CaseValues& v, Values& out) const {
    for (const BoundKey<Values>& b : keys_) {
      b.read(v, out);
    }
  }

  /// The typed values of `v`.
  [[nodiscard]] Values read(const CaseValues& v) const {
    Values out{};
    read(v, out);
    return out;
  }

private:
  std::vector<BoundKey<Values>> keys_;
};

} // namespace dermadyn::setups
