#include "io/lsdyna_units.hpp"

#include <array>
#include <fmt/format.h>
#include <stdexcept>

namespace dermadyn::io {
namespace {

const std::array<DeckUnits, 4>& systems() {
  static const std::array<DeckUnits, 4> kSystems{{
      {"mm-ms-g-N-MPa", 1.0, 1.0, 1.0},
      {"mm-ms-kg-kN-GPa", 1.0, 1.0, 1.0e3},
      {"mm-s-t-N-MPa", 1.0, 1.0e3, 1.0e6},
      {"m-s-kg-N-Pa", 1.0e3, 1.0e3, 1.0e3},
  }};
  return kSystems;
}

} // namespace

const DeckUnits& deck_units(std::string_view name) {
  for (const DeckUnits& u : systems()) {
    if (u.name == name) {
      return u;
    }
  }
  throw std::invalid_argument(
      fmt::format("--units: expected one of {}, found '{}'", deck_unit_names(), name));
}

std::string deck_unit_names() {
  std::string names;
  for (const DeckUnits& u : systems()) {
    names += (names.empty() ? "" : ", ") + u.name;
  }
  return names;
}

} // namespace dermadyn::io
