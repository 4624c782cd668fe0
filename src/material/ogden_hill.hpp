#pragma once
/// @file ogden_hill.hpp
/// Compressible Ogden hyperelasticity with the Hill/Storakers volumetric term (the "hyperfoam"
/// form of the reference data, ch. 6):
///   W = sum_j mu_j/a_j (l1^a_j + l2^a_j + l3^a_j - 3) + sum_j mu_j/a_j (1/m)(J^(-m a_j) - 1),
///   m = nu / (1 - 2 nu),
///   Kirchhoff tau_k = sum_j mu_j (l_k^a_j - J^(-m a_j)),  Cauchy sigma_k = tau_k / J.
/// Small-strain moduli: G = 1/2 sum mu_j a_j, K = 2G(1+nu) / (3(1-2nu)).

#include "material/parameter.hpp"
#include "tensor/tensor.hpp"

#include <vector>

namespace dermadyn::material {

/// One Ogden term mu_j (lambda^a_j ...) of the strain energy.
struct OgdenTerm {
  double mu_MPa;
  double alpha;
};

struct OgdenHillParameters {
  std::vector<OgdenTerm> terms;
  double poisson_ratio;
};

namespace ogden_spec {
inline constexpr ParamSpec mu{"ogden.mu_MPa",
                              "MPa",
                              -1.0e4,
                              Bound::open,
                              1.0e4,
                              Bound::open,
                              "Ogden modulus mu_j of each term (any sign)",
                              true};
inline constexpr ParamSpec alpha{"ogden.alpha",
                                 "-",
                                 -100.0,
                                 Bound::closed,
                                 100.0,
                                 Bound::closed,
                                 "Ogden exponent a_j of each term (any sign)",
                                 true};
inline constexpr ParamSpec poisson{"poisson_ratio",
                                   "-",
                                   0.0,
                                   Bound::open,
                                   0.5,
                                   Bound::open,
                                   "small-strain Poisson ratio nu of the Hill volumetric term"};
inline constexpr int max_terms = 4;
} // namespace ogden_spec

/// Instantaneous elastic answer in principal axes.
struct OgdenPrincipal {
  tensor::Vec3 kirchhoff_MPa;
  /// rho0 c^2 of the fastest longitudinal wave along a principal direction, MPa (an upper
  /// bound from absolute values where the tangent has lost ellipticity).
  double longitudinal_modulus_MPa;
  bool drucker_stable;
};

/// A validated compressible Ogden law. Immutable after construction.
class OgdenHill {
public:
  /// Throws InvalidParameter for 0 or more than 4 terms, a zero mu or alpha,
  /// sum mu_j a_j <= 0, or nu outside (0, 0.5).
  explicit OgdenHill(OgdenHillParameters parameters);

  [[nodiscard]] const OgdenHillParameters& parameters() const { return p_; }
  /// Volumetric exponent m = nu / (1 - 2 nu).
  [[nodiscard]] double volumetric_exponent() const { return m_; }
  /// G = 1/2 sum mu_j a_j, MPa.
  [[nodiscard]] double shear_modulus_MPa() const;
  /// K = 2G(1+nu) / (3(1-2nu)), MPa.
  [[nodiscard]] double bulk_modulus_MPa() const;

  /// Kirchhoff principal stresses, wave modulus and Drucker stability at principal log
  /// stretches `log_stretch` with ln J = `log_J` (the sum of the log stretches).
  [[nodiscard]] OgdenPrincipal principal(const tensor::Vec3& log_stretch, double log_J) const;
  /// Strain energy per unit reference volume, MPa (= mJ/mm^3).
  [[nodiscard]] double energy_density(const tensor::Vec3& log_stretch, double log_J) const;

private:
  /// Sum of the absolute values of the wave-modulus terms: used where the tangent has lost
  /// ellipticity, so that the time step stays bounded.
  [[nodiscard]] double wave_modulus_bound(const tensor::Vec3& log_stretch, double log_J) const;

  OgdenHillParameters p_;
  double m_;
};

} // namespace dermadyn::material
