#pragma once
/// Shared helpers of the unit tests: parameter sets with switches and closed forms.

#include "material/material.hpp"

#include <cmath>
#include <cstdio>
#include <string>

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

/// The largest error a verification test saw, printed as "measured: <what>: <value>" when the
/// test ends, for the README's verification table.
class Worst {
public:
  explicit Worst(std::string what) : what_(std::move(what)) {}
  Worst(const Worst&) = delete;
  Worst& operator=(const Worst&) = delete;
  ~Worst() { std::printf("measured: %s: %.3g\n", what_.c_str(), worst_); }
  void add(double error) { worst_ = std::max(worst_, error); }
  /// Relative error |value - reference| / |reference|.
  void relative(double value, double reference) {
    add(std::abs(value - reference) / std::abs(reference));
  }

private:
  std::string what_;
  double worst_ = 0.0;
};

} // namespace dermadyn::test
