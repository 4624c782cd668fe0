#include "material/linear_viscoelastic.hpp"

#include "material/qlv_ogden.hpp"

#include <algorithm>
#include <cmath>

namespace dermadyn::material {

LinearViscoelastic::LinearViscoelastic(LinearViscoelasticParameters parameters)
    : p_(std::move(parameters)) {
  density_spec::density.check(p_.density_g_per_mm3);
  lve_spec::bulk.check(p_.bulk_modulus_MPa);
  lve_spec::g0.check(p_.short_time_shear_modulus_MPa);
  lve_spec::ginf.check(p_.long_time_shear_modulus_MPa);
  lve_spec::beta.check(p_.decay_per_ms * 1.0e3);
  if (p_.long_time_shear_modulus_MPa > p_.short_time_shear_modulus_MPa) {
    throw InvalidParameter(std::string(lve_spec::ginf.key),
                           "G_inf <= G0 = " + format_number(p_.short_time_shear_modulus_MPa),
                           format_number(p_.long_time_shear_modulus_MPa));
  }
  layout_.add("deviatoric_log_strain", 6, 0.0, false);
  layout_.add("shear_history_MPa", 6, 0.0, false);
  max_stretch_at_ = layout_.add("max_stretch", 1, 1.0, true);
}

Response LinearViscoelastic::update(const tensor::Mat3& F, double dt_ms,
                                    std::span<const double> state_old,
                                    std::span<double> state_new) const {
  const PrincipalKinematics k = principal_kinematics(F);
  const tensor::Vec3 deviatoric_log = k.log_stretch.array() - k.log_J / 3.0;
  Voigt e_new;
  tensor::principal_to_voigt(deviatoric_log, k.directions, std::span<double, 6>(e_new.data(), 6));
  Eigen::Map<const Voigt> e_old(state_old.data());
  Eigen::Map<const Voigt> h_old(state_old.data() + 6);
  const double x = p_.decay_per_ms * dt_ms;
  const double ramp = x > 1.0e-8 ? -std::expm1(-x) / x : 1.0 - 0.5 * x;
  const double g_drop = p_.short_time_shear_modulus_MPa - p_.long_time_shear_modulus_MPa;
  const Voigt h_new = std::exp(-x) * h_old + 2.0 * g_drop * ramp * (e_new - e_old);
  Eigen::Map<Voigt>(state_new.data()) = e_new;
  Eigen::Map<Voigt>(state_new.data() + 6) = h_new;

  Voigt s = 2.0 * p_.long_time_shear_modulus_MPa * e_new + h_new;
  s.head<3>().array() += p_.bulk_modulus_MPa * k.log_J;
  const double max_stretch = std::max(state_old[max_stretch_at_], k.max_stretch);
  state_new[max_stretch_at_] = max_stretch;

  Response r;
  r.cauchy_MPa = rotate_to_current(s, k.rotation);
  r.wave_speed_mm_per_ms = std::sqrt(
      (p_.bulk_modulus_MPa + 4.0 / 3.0 * p_.short_time_shear_modulus_MPa) / p_.density_g_per_mm3);
  r.max_stretch = max_stretch;
  return r;
}

} // namespace dermadyn::material
