#include "material/qlv_ogden_damage.hpp"

#include <algorithm>
#include <cmath>

namespace dermadyn::material {

QlvOgdenDamage::QlvOgdenDamage(QlvOgdenDamageParameters parameters)
    : p_(std::move(parameters)),
      core_(OgdenHill(p_.ogden), PronySeries(p_.prony), p_.switches.viscoelastic),
      damage_(p_.damage) {
  density_spec::density.check(p_.density_g_per_mm3);
  if (p_.through_thickness) {
    through_thickness_.emplace(*p_.through_thickness);
  }
  core_.describe_state(layout_);
  max_stretch_at_ = layout_.add("max_stretch", 1, 1.0, true);
  if (through_thickness_) {
    normal_at_ = layout_.add(std::string(kNormalState), {0.0, 0.0, 1.0}, true);
  }
}

template <class FactorOf>
Response QlvOgdenDamage::step(const tensor::Mat3& F, std::span<const double> state_old,
                              std::span<double> state_new, FactorOf&& factor_of) const {
  const PrincipalKinematics k = principal_kinematics(F);
  std::optional<ThroughThicknessStress> normal_term;
  if (through_thickness_) {
    // The normal is a material direction: carried unchanged from step to step.
    const tensor::Vec3 N(state_old[normal_at_], state_old[normal_at_ + 1],
                         state_old[normal_at_ + 2]);
    std::copy_n(state_old.begin() + static_cast<std::ptrdiff_t>(normal_at_), 3,
                state_new.begin() + static_cast<std::ptrdiff_t>(normal_at_));
    const tensor::Mat3 U =
        tensor::from_principal(k.log_stretch.array().exp().matrix(), k.directions);
    normal_term = through_thickness_->stress(U, k.J, N);
  }
  const QlvOgdenStress s =
      core_.stress(k, normal_term ? &normal_term->unrotated_cauchy_MPa : nullptr, state_old,
                   state_new, factor_of);

  // Damage acts on the largest principal stretch reached so far (never heals).
  const double max_stretch = std::max(state_old[max_stretch_at_], k.max_stretch);
  state_new[max_stretch_at_] = max_stretch;
  const double d = p_.switches.damage ? damage_.damage(max_stretch) : 0.0;

  Response r;
  r.cauchy_MPa = rotate_to_current((1.0 - d) * s.unrotated_cauchy_MPa, k.rotation);
  // Undamaged instantaneous tangent: an upper bound of the wave speed, safe for the time step.
  // A stiffening normal term adds its stiffness (a softening one leaves the bound as is).
  const double normal_stiffness = normal_term ? normal_term->normal_stiffness_MPa : 0.0;
  r.wave_speed_mm_per_ms = std::sqrt(
      (s.longitudinal_modulus_MPa + std::max(0.0, normal_stiffness)) / p_.density_g_per_mm3);
  r.damage = d;
  r.max_stretch = max_stretch;
  r.failed = damage_.failed(max_stretch);
  // A softening normal term must not exceed the fastest longitudinal stiffness (a necessary
  // condition of stability along N; the isotropic part's check is the law's own).
  r.drucker_stable = s.drucker_stable && s.longitudinal_modulus_MPa + normal_stiffness > 0.0;
  return r;
}

Response QlvOgdenDamage::update(const tensor::Mat3& F, double dt_ms,
                                std::span<const double> state_old,
                                std::span<double> state_new) const {
  const PronySeries& prony = core_.prony();
  return step(F, state_old, state_new, [&](int i) { return prony.factors(i, dt_ms); });
}

Response QlvOgdenDamage::update(const tensor::Mat3& F, std::span<const PronyFactors> factors,
                                std::span<const double> state_old,
                                std::span<double> state_new) const {
  return step(F, state_old, state_new, [&](int i) { return factors[static_cast<std::size_t>(i)]; });
}

} // namespace dermadyn::material
