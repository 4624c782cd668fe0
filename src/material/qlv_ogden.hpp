#pragma once
/// @file qlv_ogden.hpp
/// The QLV Ogden core shared by the skin and sub-tissue laws: the Prony recurrence of
/// prony.hpp acting on the instantaneous compressible-Ogden Cauchy stress in the unrotated
/// frame R^T sigma R (F = R U). Objective by construction; in uniaxial tension along a fixed
/// axis R = I and each component follows the published one-dimensional recurrence exactly.

#include "material/kinematics.hpp"
#include "material/ogden_hill.hpp"
#include "material/prony.hpp"
#include "material/state.hpp"

#include <cmath>

namespace dermadyn::material {

/// Unrotated total stress with what the caller needs for the wave speed and status.
struct QlvOgdenStress {
  Voigt unrotated_cauchy_MPa;
  double longitudinal_modulus_MPa;
  bool drucker_stable;
};

class QlvOgden {
public:
  /// `viscoelastic` false: the instantaneous elastic stress alone (the QLV switch off).
  QlvOgden(OgdenHill elastic, PronySeries prony, bool viscoelastic);

  [[nodiscard]] const OgdenHill& elastic() const { return elastic_; }
  [[nodiscard]] const PronySeries& prony() const { return prony_; }
  [[nodiscard]] bool viscoelastic() const { return viscoelastic_; }
  /// Appends this core's internal variables to `layout`.
  void describe_state(StateLayout& layout) const;
  /// Number of doubles this core keeps per point (6 + 6 n_prony).
  [[nodiscard]] std::size_t state_size() const { return 6u * (1u + prony_.size()); }

  /// One step to the kinematics `k`. Reads `state_old`, writes `state_new` (both of
  /// state_size()); `factor_of(i)` gives the Prony factors of term i for this step.
  template <class FactorOf>
  [[nodiscard]] QlvOgdenStress stress(const PrincipalKinematics& k,
                                      std::span<const double> state_old,
                                      std::span<double> state_new, FactorOf&& factor_of) const {
    return stress(k, nullptr, state_old, state_new, factor_of);
  }

  /// The same with `extra` (unrotated Cauchy stress of a further elastic term, e.g. the skin's
  /// through-thickness term; nullptr: none) added to the instantaneous elastic stress before
  /// the Prony recurrence, so the QLV convolution acts on the whole elastic stress.
  template <class FactorOf>
  [[nodiscard]] QlvOgdenStress stress(const PrincipalKinematics& k, const Voigt* extra,
                                      std::span<const double> state_old,
                                      std::span<double> state_new, FactorOf&& factor_of) const {
    const OgdenPrincipal e = elastic_.principal(k.log_stretch, k.log_J);
    const tensor::Vec3 cauchy = e.kirchhoff_MPa / k.J;
    Voigt sigma_e;
    tensor::principal_to_voigt(cauchy, k.directions, std::span<double, 6>(sigma_e.data(), 6));
    if (extra != nullptr) {
      sigma_e += *extra;
    }
    Eigen::Map<const Voigt> sigma_e_old(state_old.data());
    Eigen::Map<Voigt>(state_new.data()) = sigma_e;
    const auto h_old = state_old.subspan(6);
    const auto h_new = state_new.subspan(6);
    if (!viscoelastic_) {
      std::copy(h_old.begin(), h_old.end(), h_new.begin());
      return {sigma_e, e.longitudinal_modulus_MPa, e.drucker_stable};
    }
    return {prony_.advance(sigma_e_old, sigma_e, h_old, h_new, factor_of),
            e.longitudinal_modulus_MPa, e.drucker_stable};
  }

private:
  OgdenHill elastic_;
  PronySeries prony_;
  bool viscoelastic_;
};

/// Cauchy stress R s R^T from unrotated Voigt components s.
[[nodiscard]] tensor::Mat3 rotate_to_current(const Voigt& unrotated, const tensor::Mat3& R);

/// Declared density of every law, g/mm^3 (water 1.0e-3).
namespace density_spec {
inline constexpr ParamSpec density{"density_g_per_mm3",
                                   "g/mm^3",
                                   0.0,
                                   Bound::open,
                                   0.1,
                                   Bound::closed,
                                   "mass density in the reference configuration"};
}

} // namespace dermadyn::material
