#include "material/ogden_hill.hpp"

#include "tensor/fast_math.hpp"

#include <cmath>
#include <fmt/format.h>

namespace dermadyn::material {
namespace {

/// Drucker stability in principal space: the tangent d tau / d ln(lambda) is
/// diag(d) + w 1 1^T for coaxial increments (positive definite by its leading minors) and
/// (tau_k - tau_l) / (ln l_k - ln l_l) for shear between principal axes (Abaqus' check).
bool drucker_stable(const tensor::Vec3& d, double w, const tensor::Vec3& tau,
                    const tensor::Vec3& log_stretch) {
  const double minor1 = d(0) + w;
  const double minor2 = d(0) * d(1) + w * (d(0) + d(1));
  const double minor3 = d(0) * d(1) * d(2) + w * (d(0) * d(1) + d(0) * d(2) + d(1) * d(2));
  if (!(minor1 > 0.0 && minor2 > 0.0 && minor3 > 0.0)) {
    return false;
  }
  constexpr double kCoincident = 1.0e-8;
  for (int k = 0; k < 3; ++k) {
    const int l = (k + 1) % 3;
    const double gap = log_stretch(k) - log_stretch(l);
    const double shear =
        std::abs(gap) > kCoincident ? (tau(k) - tau(l)) / gap : 0.5 * (d(k) + d(l));
    if (!(shear > 0.0)) {
      return false;
    }
  }
  return true;
}

} // namespace

OgdenHill::OgdenHill(OgdenHillParameters parameters) : p_(std::move(parameters)) {
  const auto count = static_cast<int>(p_.terms.size());
  if (count < 1 || count > ogden_spec::max_terms) {
    throw InvalidParameter(std::string(ogden_spec::mu.key),
                           fmt::format("1 to {} Ogden terms", ogden_spec::max_terms),
                           fmt::format("{} terms", count));
  }
  double mu_alpha = 0.0;
  for (int j = 0; j < count; ++j) {
    ogden_spec::mu.check(p_.terms[j].mu_MPa, j);
    ogden_spec::alpha.check(p_.terms[j].alpha, j);
    mu_alpha += p_.terms[j].mu_MPa * p_.terms[j].alpha;
  }
  if (!(mu_alpha > 0.0)) {
    throw InvalidParameter(std::string(ogden_spec::mu.key),
                           "sum mu_j a_j > 0 (a positive shear modulus)",
                           fmt::format("sum mu_j a_j = {}", format_number(mu_alpha)));
  }
  ogden_spec::poisson.check(p_.poisson_ratio);
  m_ = p_.poisson_ratio / (1.0 - 2.0 * p_.poisson_ratio);
}

double OgdenHill::shear_modulus_MPa() const {
  double mu_alpha = 0.0;
  for (const OgdenTerm& t : p_.terms) {
    mu_alpha += t.mu_MPa * t.alpha;
  }
  return 0.5 * mu_alpha;
}

double OgdenHill::bulk_modulus_MPa() const {
  const double nu = p_.poisson_ratio;
  return 2.0 * shear_modulus_MPa() * (1.0 + nu) / (3.0 * (1.0 - 2.0 * nu));
}

OgdenPrincipal OgdenHill::principal(const tensor::Vec3& log_stretch, double log_J) const {
  // Per term j and axis k: p = l_k^a, q = J^(-m a).
  //   tau_k        = sum mu (p - q)
  //   d tau_k / d ln l_l = sum mu a p delta_kl + sum mu m a q  =: d_k delta_kl + w
  //   rho0 c_k^2   = d tau_k / d ln l_k - tau_k = sum mu ((a - 1) p + (m a + 1) q)
  tensor::Vec3 tau = tensor::Vec3::Zero();
  tensor::Vec3 d = tensor::Vec3::Zero();
  tensor::Vec3 wave = tensor::Vec3::Zero();
  double w = 0.0;
  for (const OgdenTerm& t : p_.terms) {
    const double ma = m_ * t.alpha;
    const double q = tensor::fast_exp(-ma * log_J);
    w += t.mu_MPa * ma * q;
    for (int k = 0; k < 3; ++k) {
      const double p = tensor::fast_exp(t.alpha * log_stretch(k));
      tau(k) += t.mu_MPa * (p - q);
      d(k) += t.mu_MPa * t.alpha * p;
      wave(k) += t.mu_MPa * ((t.alpha - 1.0) * p + (ma + 1.0) * q);
    }
  }
  const double modulus = wave.maxCoeff();
  return {tau, modulus > 0.0 ? modulus : wave_modulus_bound(log_stretch, log_J),
          drucker_stable(d, w, tau, log_stretch)};
}

double OgdenHill::wave_modulus_bound(const tensor::Vec3& log_stretch, double log_J) const {
  tensor::Vec3 bound = tensor::Vec3::Zero();
  for (const OgdenTerm& t : p_.terms) {
    const double ma = m_ * t.alpha;
    const double q = tensor::fast_exp(-ma * log_J);
    for (int k = 0; k < 3; ++k) {
      const double p = tensor::fast_exp(t.alpha * log_stretch(k));
      bound(k) += std::abs(t.mu_MPa) * (std::abs(t.alpha - 1.0) * p + std::abs(ma + 1.0) * q);
    }
  }
  return bound.maxCoeff();
}

double OgdenHill::energy_density(const tensor::Vec3& log_stretch, double log_J) const {
  double energy = 0.0;
  for (const OgdenTerm& t : p_.terms) {
    double sum = -3.0;
    for (int k = 0; k < 3; ++k) {
      sum += std::exp(t.alpha * log_stretch(k));
    }
    energy += t.mu_MPa / t.alpha * (sum + (std::exp(-m_ * t.alpha * log_J) - 1.0) / m_);
  }
  return energy;
}

} // namespace dermadyn::material
