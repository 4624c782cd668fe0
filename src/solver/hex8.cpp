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

/// Node of the cube reached from node k by flipping the natural axes on which node a is +1.
constexpr int reflected(int a, int k) {
  const auto flip = [&](const Nodal8& s) {
    return s[static_cast<std::size_t>(a)] > 0 ? -s[static_cast<std::size_t>(k)]
                                              : s[static_cast<std::size_t>(k)];
  };
  const double xi = flip(kXi);
  const double eta = flip(kEta);
  const double zeta = flip(kZeta);
  for (int n = 0; n < 8; ++n) {
    if (kXi[static_cast<std::size_t>(n)] == xi && kEta[static_cast<std::size_t>(n)] == eta &&
        kZeta[static_cast<std::size_t>(n)] == zeta) {
      return n;
    }
  }
  return -1;
}

constexpr std::array<std::array<int, 8>, 8> make_reflections() {
  std::array<std::array<int, 8>, 8> table{};
  for (int a = 0; a < 8; ++a) {
    for (int k = 0; k < 8; ++k) {
      table[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)] = reflected(a, k);
    }
  }
  return table;
}

/// kReflection[a][k]: the node that plays node k's part when node a plays node 0's.
constexpr std::array<std::array<int, 8>, 8> kReflection = make_reflections();

/// FB 1981 eq. 79: the x component of b for node 1 (here 0) from the y and z coordinates of
/// the nodes in the order 1..8 (here 0..7).
double fb_component(const Nodal8& y, const Nodal8& z) {
  return (y[1] * ((z[5] - z[2]) - (z[3] - z[4])) + y[2] * (z[1] - z[3]) +
          y[3] * ((z[2] - z[7]) - (z[4] - z[1])) + y[4] * ((z[7] - z[5]) - (z[1] - z[3])) +
          y[5] * (z[4] - z[1]) + y[7] * (z[3] - z[4])) /
         12.0;
}

} // namespace

Hex8Gradient hex8_gradient(const Nodes8& x) {
  Hex8Gradient out{0.0, {}};
  for (std::size_t a = 0; a < 8; ++a) {
    const auto& order = kReflection[a];
    Nodal8 px;
    Nodal8 py;
    Nodal8 pz;
    for (std::size_t k = 0; k < 8; ++k) {
      const tensor::Vec3& p = x[static_cast<std::size_t>(order[k])];
      px[k] = p(0);
      py[k] = p(1);
      pz[k] = p(2);
    }
    // An odd number of flipped axes reverses the orientation and the sign of V.
    const double sign = kXi[a] * kEta[a] * kZeta[a] < 0 ? 1.0 : -1.0;
    out.b[a] =
        sign * tensor::Vec3(fb_component(py, pz), fb_component(pz, px), fb_component(px, py));
    out.volume_mm3 += x[a].dot(out.b[a]) / 3.0;
  }
  return out;
}

Hex8Gradient hex8_gradient_by_quadrature(const Nodes8& x) {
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
