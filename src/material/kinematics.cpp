#include "material/kinematics.hpp"

#include "tensor/fast_math.hpp"

#include <cmath>
#include <stdexcept>

namespace dermadyn::material {

PrincipalKinematics principal_kinematics(const tensor::Mat3& F) {
  const double det = F.determinant();
  if (!(det > 0.0) || !std::isfinite(det)) {
    throw std::domain_error("deformation gradient with det F = " + std::to_string(det) +
                            " (inverted or non-finite element)");
  }
  // C = F^T F = sum lambda_k^2 N_k N_k^T.
  const tensor::Spectral c = tensor::eigen_symmetric(F.transpose() * F);
  PrincipalKinematics k;
  k.directions = c.vectors;
  tensor::Vec3 inverse_stretch;
  for (int i = 0; i < 3; ++i) {
    k.log_stretch(i) = 0.5 * tensor::fast_log(c.values(i));
    inverse_stretch(i) = 1.0 / std::sqrt(c.values(i));
  }
  k.log_J = k.log_stretch.sum();
  k.J = det;
  k.max_stretch = std::sqrt(c.values(2));
  // R = F U^-1 with U^-1 = sum (1 / lambda_k) N_k N_k^T.
  k.rotation = F * tensor::from_principal(inverse_stretch, c.vectors);
  return k;
}

} // namespace dermadyn::material
