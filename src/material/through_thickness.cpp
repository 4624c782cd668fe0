#include "material/through_thickness.hpp"

#include <cmath>

namespace dermadyn::material {

ThroughThickness::ThroughThickness(ThroughThicknessParameters parameters) : p_(parameters) {
  through_thickness_spec::mu.check(p_.mu_MPa);
  through_thickness_spec::alpha.check(p_.alpha);
}

double ThroughThickness::energy_density(const tensor::Mat3& F, const tensor::Vec3& N) const {
  const double lam = (F * N).norm();
  if (!(lam < 1.0)) {
    return 0.0;
  }
  return p_.mu_MPa / p_.alpha * (std::pow(lam, p_.alpha) - 1.0) - p_.mu_MPa * std::log(lam);
}

ThroughThicknessStress ThroughThickness::stress(const tensor::Mat3& U, double J,
                                                const tensor::Vec3& N) const {
  ThroughThicknessStress s{Voigt::Zero(), 0.0};
  const tensor::Vec3 un = U * N; // R^T F N: the normal's image in the unrotated frame
  const double lam = un.norm();
  if (!(lam < 1.0)) {
    return s;
  }
  const double power = std::pow(lam, p_.alpha);
  const double c = p_.mu_MPa * (power - 1.0) / (lam * lam * J);
  s.unrotated_cauchy_MPa << c * un(0) * un(0), c * un(1) * un(1), c * un(2) * un(2),
      c * un(1) * un(2), c * un(0) * un(2), c * un(0) * un(1);
  s.normal_stiffness_MPa = p_.mu_MPa * p_.alpha * power / J;
  return s;
}

} // namespace dermadyn::material
