#include "material/ogden_decoupled.hpp"

#include "tensor/fast_math.hpp"

#include <cmath>

namespace dermadyn::material {

OgdenDecoupled::OgdenDecoupled(OgdenHillParameters parameters)
    : hill_(std::move(parameters)), bulk_MPa_(hill_.bulk_modulus_MPa()) {}

OgdenDecoupledPrincipal OgdenDecoupled::principal(const tensor::Vec3& log_stretch,
                                                  double log_J) const {
  const tensor::Vec3 isochoric = log_stretch - tensor::Vec3::Constant(log_J / 3.0);
  tensor::Vec3 dev = tensor::Vec3::Zero();
  tensor::Vec3 modulus = tensor::Vec3::Constant(bulk_MPa_);
  tensor::Vec3 bound = tensor::Vec3::Constant(bulk_MPa_);
  for (const OgdenTerm& t : hill_.parameters().terms) {
    tensor::Vec3 p;
    for (int k = 0; k < 3; ++k) {
      p(k) = tensor::fast_exp(t.alpha * isochoric(k));
    }
    const double s = p.sum();
    dev += t.mu_MPa * (p - tensor::Vec3::Constant(s / 3.0));
    const tensor::Vec3 tangent = p / 3.0 + tensor::Vec3::Constant(s / 9.0);
    modulus += t.mu_MPa * t.alpha * tangent;
    bound += std::abs(t.mu_MPa * t.alpha) * tangent;
  }
  modulus -= dev;
  const double J = tensor::fast_exp(log_J);
  // A state where a term with mu a < 0 wins (far out) falls back to an upper bound (sum of
  // magnitudes), so the time step stays safe.
  const double m =
      modulus.maxCoeff() > 0.0 ? modulus.maxCoeff() : bound.maxCoeff() + dev.cwiseAbs().maxCoeff();
  const double shear = std::max(m - bulk_MPa_, (bound.maxCoeff() - bulk_MPa_) / 3.0);
  return {dev, bulk_MPa_ * (J - 1.0), m, shear};
}

} // namespace dermadyn::material
