#pragma once
/// Shared helpers of the unit tests: parameter sets with switches and closed forms.

#include "material/material.hpp"

#include <cmath>

namespace dermadyn::test {

/// A built-in skin set with the given switches and, optionally, another Poisson ratio.
inline material::QlvOgdenDamage skin(const char* name, material::QlvSwitches switches,
                                     double nu = 0.0) {
  auto p = std::get<material::QlvOgdenDamage>(material::builtin(name)).parameters();
  p.switches = switches;
  if (nu > 0.0) {
    p.ogden.poisson_ratio = nu;
  }
  return material::QlvOgdenDamage(std::move(p));
}

inline constexpr material::QlvSwitches kElastic{false, false, false};
inline constexpr material::QlvSwitches kViscoelastic{true, false, false};
inline constexpr material::QlvSwitches kAllOn{true, true, true};

/// Incompressible uniaxial Ogden true stress sum mu (l^a - l^(-a/2)) (reference data, table 9).
inline double incompressible_uniaxial(const material::OgdenHillParameters& p, double lambda) {
  double s = 0.0;
  for (const auto& t : p.terms) {
    s += t.mu_MPa * (std::pow(lambda, t.alpha) - std::pow(lambda, -0.5 * t.alpha));
  }
  return s;
}

} // namespace dermadyn::test
