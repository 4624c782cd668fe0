#pragma once
/// @file linear_viscoelastic.hpp
/// The simple viscoelastic skin of today's human body models (LS-DYNA *MAT_VISCOELASTIC,
/// MAT_006): shear relaxation G(t) = G_inf + (G0 - G_inf) exp(-beta t) on the deviatoric
/// strain, elastic bulk response p = -K ln J. Written here in the unrotated frame on the
/// logarithmic (Hencky) strain E = ln U, whose increments equal the integrated rate of
/// deformation for coaxial paths:
///   s = 2 G_inf e' + h,  h(n+1) = exp(-beta dt) h(n) + 2 (G0 - G_inf) (1 - exp(-beta dt))
///       / (beta dt) (e'(n+1) - e'(n)),   sigma = R (s + K ln J I) R^T.

#include "material/kinematics.hpp"
#include "material/parameter.hpp"
#include "material/response.hpp"
#include "material/state.hpp"

#include <limits>
#include <string>

namespace dermadyn::material {

struct LinearViscoelasticParameters {
  std::string name;
  std::string source;
  double density_g_per_mm3;
  double bulk_modulus_MPa;
  double short_time_shear_modulus_MPa;
  double long_time_shear_modulus_MPa;
  double decay_per_ms;
};

namespace lve_spec {
inline constexpr double inf = std::numeric_limits<double>::infinity();
inline constexpr ParamSpec bulk{"bulk_modulus_MPa",      "MPa", 0.0, Bound::open, inf, Bound::open,
                                "elastic bulk modulus K"};
inline constexpr ParamSpec g0{
    "short_time_shear_modulus_MPa", "MPa", 0.0, Bound::open, inf, Bound::open,
    "short-time shear modulus G0"};
inline constexpr ParamSpec ginf{
    "long_time_shear_modulus_MPa",          "MPa", 0.0, Bound::closed, inf, Bound::open,
    "long-time shear modulus G_inf (<= G0)"};
/// Declared in 1/s; stored in 1/ms.
inline constexpr ParamSpec beta{
    "decay_per_s", "1/s", 0.0, Bound::open, inf, Bound::open, "shear decay constant beta"};
} // namespace lve_spec

class LinearViscoelastic {
public:
  /// Validates every parameter; throws InvalidParameter naming the key.
  explicit LinearViscoelastic(LinearViscoelasticParameters parameters);

  [[nodiscard]] const LinearViscoelasticParameters& parameters() const { return p_; }
  /// deviatoric_log_strain (6), shear_history_MPa (6), max_stretch (1).
  [[nodiscard]] const StateLayout& state_layout() const { return layout_; }

  /// One step to F over dt (ms); same contract as QlvOgdenDamage::update.
  [[nodiscard]] Response update(const tensor::Mat3& F, double dt_ms,
                                std::span<const double> state_old,
                                std::span<double> state_new) const;

private:
  LinearViscoelasticParameters p_;
  StateLayout layout_;
  std::size_t max_stretch_at_;
};

} // namespace dermadyn::material
