#include "material/ogden_prony.hpp"

#include <algorithm>
#include <cmath>

namespace dermadyn::material {

OgdenProny::OgdenProny(OgdenPronyParameters parameters)
    : p_(std::move(parameters)), core_(OgdenHill(p_.ogden), PronySeries(p_.prony), true) {
  density_spec::density.check(p_.density_g_per_mm3);
  if (p_.volumetric == Volumetric::decoupled) {
    decoupled_.emplace(p_.ogden);
  }
  core_.describe_state(layout_);
  max_stretch_at_ = layout_.add("max_stretch", 1, 1.0, true);
}

template <class FactorOf>
Response OgdenProny::step(const tensor::Mat3& F, std::span<const double> state_old,
                          std::span<double> state_new, FactorOf&& factor_of) const {
  const PrincipalKinematics k = principal_kinematics(F);
  const double max_stretch = std::max(state_old[max_stretch_at_], k.max_stretch);
  Response r;
  r.max_stretch = max_stretch;
  if (decoupled_) {
    const OgdenDecoupledPrincipal e = decoupled_->principal(k.log_stretch, k.log_J);
    Voigt deviatoric;
    tensor::principal_to_voigt(e.deviatoric_kirchhoff_MPa / k.J, k.directions,
                               std::span<double, 6>(deviatoric.data(), 6));
    Eigen::Map<const Voigt> deviatoric_old(state_old.data());
    Eigen::Map<Voigt>(state_new.data()) = deviatoric;
    Voigt total = core_.prony().advance(deviatoric_old, deviatoric,
                                        state_old.subspan(6, 6 * core_.prony().size()),
                                        state_new.subspan(6, 6 * core_.prony().size()), factor_of);
    total.head<3>().array() += e.volumetric_kirchhoff_MPa / k.J;
    r.cauchy_MPa = rotate_to_current(total, k.rotation);
    r.wave_speed_mm_per_ms = std::sqrt(e.longitudinal_modulus_MPa / p_.density_g_per_mm3);
    r.hourglass_wave_speed_mm_per_ms = std::sqrt(e.deviatoric_modulus_MPa / p_.density_g_per_mm3);
    // Ogden's (1972) sufficient condition: every term with mu_j a_j > 0.
    const auto& terms = p_.ogden.terms;
    r.drucker_stable = std::all_of(terms.begin(), terms.end(),
                                   [](const OgdenTerm& t) { return t.mu_MPa * t.alpha > 0.0; });
  } else {
    const QlvOgdenStress s = core_.stress(k, state_old, state_new, factor_of);
    r.cauchy_MPa = rotate_to_current(s.unrotated_cauchy_MPa, k.rotation);
    r.wave_speed_mm_per_ms = std::sqrt(s.longitudinal_modulus_MPa / p_.density_g_per_mm3);
    r.drucker_stable = s.drucker_stable;
  }
  state_new[max_stretch_at_] = max_stretch;
  return r;
}

Response OgdenProny::update(const tensor::Mat3& F, double dt_ms, std::span<const double> state_old,
                            std::span<double> state_new) const {
  const PronySeries& prony = core_.prony();
  return step(F, state_old, state_new, [&](int i) { return prony.factors(i, dt_ms); });
}

Response OgdenProny::update(const tensor::Mat3& F, std::span<const PronyFactors> factors,
                            std::span<const double> state_old, std::span<double> state_new) const {
  return step(F, state_old, state_new, [&](int i) { return factors[static_cast<std::size_t>(i)]; });
}

} // namespace dermadyn::material
