#pragma once
/// @file lsdyna_units.hpp
/// The consistent unit systems an LS-DYNA deck may be written in, as factors to dermadyn's
/// (mm, ms, g, N, MPa). A consistent system is fixed by its length, time and mass units; force,
/// stress, density, velocity and the rest follow from them.

#include <string>
#include <string_view>

namespace dermadyn::io {

struct DeckUnits {
  std::string name;
  double length_mm; ///< one deck length unit in mm
  double time_ms;   ///< one deck time unit in ms
  double mass_g;    ///< one deck mass unit in g

  [[nodiscard]] double velocity() const { return length_mm / time_ms; }
  [[nodiscard]] double acceleration() const { return length_mm / (time_ms * time_ms); }
  [[nodiscard]] double force() const { return mass_g * acceleration(); }            ///< to N
  [[nodiscard]] double stress() const { return force() / (length_mm * length_mm); } ///< to MPa
  [[nodiscard]] double density() const { return mass_g / (length_mm * length_mm * length_mm); }
  [[nodiscard]] double rate() const { return 1.0 / time_ms; } ///< 1/time to 1/ms
  [[nodiscard]] double inertia() const { return mass_g * length_mm * length_mm; }
};

/// The systems `--units` takes: mm-ms-g-N-MPa (dermadyn's, the exporter's), mm-ms-kg-kN-GPa,
/// mm-s-t-N-MPa, m-s-kg-N-Pa.
[[nodiscard]] const DeckUnits& deck_units(std::string_view name);
/// The names deck_units takes, comma-separated.
[[nodiscard]] std::string deck_unit_names();

} // namespace dermadyn::io
