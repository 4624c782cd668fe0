#pragma once
/// @file ogden_decoupled.hpp
/// Ogden's law on the isochoric stretches with a separate volumetric term, the form of
/// LS-DYNA's *MAT_OGDEN_RUBBER (MAT_077_O) used for nearly incompressible tissue:
///   W = sum_j mu_j / a_j (lb_1^a_j + lb_2^a_j + lb_3^a_j - 3) + K (J - 1 - ln J),
///   lb_k = J^(-1/3) lambda_k,  K = 2 G0 (1 + nu) / (3 (1 - 2 nu)),  G0 = sum mu_j a_j / 2.
/// Principal Kirchhoff stresses: tau_k = dev_k + K (J - 1) with
///   dev_k = sum_j mu_j (lb_k^a_j - S_j / 3),  S_j = sum_l lb_l^a_j.
/// Unlike the Hill form (ogden_hill.hpp, exponent J^(-m a) with m = nu / (1 - 2 nu): 25 000 at
/// nu = 0.49999), the volumetric stiffness stays K J at any J, so nu -> 0.5 costs only the
/// time step sqrt(rho / K), not a stiffness that explodes with a small volume change.

#include "material/ogden_hill.hpp"

namespace dermadyn::material {

struct OgdenDecoupledPrincipal {
  tensor::Vec3 deviatoric_kirchhoff_MPa;
  double volumetric_kirchhoff_MPa; ///< K (J - 1), the same on every axis
  /// max_k (d tau_k / d ln lambda_k - tau_k) = sum mu a (lb_k^a / 3 + S / 9) + K - dev_k,
  /// rho0 c^2 for the largest longitudinal wave speed (> 0).
  double longitudinal_modulus_MPa;
  /// The same without the bulk modulus K: the deviatoric (shear) stiffness, > 0.
  double deviatoric_modulus_MPa;
};

/// Parameters as for OgdenHill (terms, Poisson ratio -> K); validated there.
class OgdenDecoupled {
public:
  explicit OgdenDecoupled(OgdenHillParameters parameters);

  [[nodiscard]] const OgdenHillParameters& parameters() const { return hill_.parameters(); }
  [[nodiscard]] double shear_modulus_MPa() const { return hill_.shear_modulus_MPa(); }
  [[nodiscard]] double bulk_modulus_MPa() const { return bulk_MPa_; }

  [[nodiscard]] OgdenDecoupledPrincipal principal(const tensor::Vec3& log_stretch,
                                                  double log_J) const;

private:
  OgdenHill hill_; ///< validation and the moduli
  double bulk_MPa_;
};

} // namespace dermadyn::material
