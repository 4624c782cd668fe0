#include "material/ogden_prony.hpp"

#include <algorithm>
#include <cmath>

namespace dermadyn::material {

OgdenProny::OgdenProny(OgdenPronyParameters parameters)
    : p_(std::move(parameters)), core_(OgdenHill(p_.ogden), PronySeries(p_.prony), true) {
  density_spec::density.check(p_.density_g_per_mm3);
  core_.describe_state(layout_);
  max_stretch_at_ = layout_.add("max_stretch", 1, 1.0, true);
}

template <class FactorOf>
Response OgdenProny::step(const tensor::Mat3& F, std::span<const double> state_old,
                          std::span<double> state_new, FactorOf&& factor_of) const {
  const PrincipalKinematics k = principal_kinematics(F);
  const QlvOgdenStress s = core_.stress(k, state_old, state_new, factor_of);
  const double max_stretch = std::max(state_old[max_stretch_at_], k.max_stretch);
  state_new[max_stretch_at_] = max_stretch;

  Response r;
  r.cauchy_MPa = rotate_to_current(s.unrotated_cauchy_MPa, k.rotation);
  r.wave_speed_mm_per_ms = std::sqrt(s.longitudinal_modulus_MPa / p_.density_g_per_mm3);
  r.max_stretch = max_stretch;
  r.drucker_stable = s.drucker_stable;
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
