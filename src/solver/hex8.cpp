#include "solver/hex8.hpp"

#include <algorithm>
#include <cmath>

namespace dermadyn::solver {
namespace {

/// Area of a quadrilateral face: half the norm of the cross product of its diagonals.
double face_area(const Nodes8& x, int a, int b, int c, int d) {
  const auto at = [&](int i) { return x[static_cast<std::size_t>(i)]; };
  return 0.5 * (at(c) - at(a)).cross(at(d) - at(b)).norm();
}

} // namespace

Hex8Gradient hex8_gradient(const Nodes8& x) {
  const double g = 1.0 / std::sqrt(3.0);
  Hex8Gradient out{0.0, {}};
  out.b.fill(tensor::Vec3::Zero());
  for (int p = 0; p < 8; ++p) {
    const double xi = g * kXi[static_cast<std::size_t>(p)];
    const double eta = g * kEta[static_cast<std::size_t>(p)];
    const double zeta = g * kZeta[static_cast<std::size_t>(p)];
    std::array<tensor::Vec3, 8> dn; // dN_a / d(xi, eta, zeta)
    tensor::Mat3 J = tensor::Mat3::Zero();
    for (std::size_t a = 0; a < 8; ++a) {
      dn[a] = 0.125 * tensor::Vec3(kXi[a] * (1 + eta * kEta[a]) * (1 + zeta * kZeta[a]),
                                   kEta[a] * (1 + xi * kXi[a]) * (1 + zeta * kZeta[a]),
                                   kZeta[a] * (1 + xi * kXi[a]) * (1 + eta * kEta[a]));
      J += x[a] * dn[a].transpose(); // J_ij = dx_i / dxi_j
    }
    const double det = J.determinant();
    const tensor::Mat3 cofactor = det * J.inverse().transpose();
    out.volume_mm3 += det;
    for (std::size_t a = 0; a < 8; ++a) {
      out.b[a] += cofactor * dn[a];
    }
  }
  return out;
}

tensor::Mat3 deformation_gradient(const Nodes8& x, const Hex8Gradient& reference) {
  tensor::Mat3 F = tensor::Mat3::Zero();
  for (std::size_t a = 0; a < 8; ++a) {
    F += x[a] * reference.b[a].transpose();
  }
  return F / reference.volume_mm3;
}

std::array<tensor::Vec3, 8> internal_forces(const tensor::Mat3& cauchy_MPa,
                                            const Hex8Gradient& current) {
  std::array<tensor::Vec3, 8> f;
  for (std::size_t a = 0; a < 8; ++a) {
    f[a] = cauchy_MPa * current.b[a];
  }
  return f;
}

std::array<Nodal8, 4> hourglass_shapes(const Nodes8& x, const Hex8Gradient& g) {
  std::array<Nodal8, 4> gamma;
  for (std::size_t m = 0; m < 4; ++m) {
    tensor::Vec3 gx = tensor::Vec3::Zero(); // sum_b Gamma_mb x_b
    for (std::size_t b = 0; b < 8; ++b) {
      gx += kGamma[m][b] * x[b];
    }
    for (std::size_t a = 0; a < 8; ++a) {
      gamma[m][a] = kGamma[m][a] - gx.dot(g.b[a]) / g.volume_mm3;
    }
  }
  return gamma;
}

double characteristic_length(const Nodes8& x, double volume_mm3) {
  const double largest =
      std::max({face_area(x, 0, 1, 2, 3), face_area(x, 4, 5, 6, 7), face_area(x, 0, 1, 5, 4),
                face_area(x, 1, 2, 6, 5), face_area(x, 2, 3, 7, 6), face_area(x, 3, 0, 4, 7)});
  return volume_mm3 / largest;
}

} // namespace dermadyn::solver
