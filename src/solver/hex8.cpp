#include "solver/hex8.hpp"

#include "solver/element_physics.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace dermadyn::solver {
namespace {

/// Four times the squared area of a quadrilateral face: the squared norm of the cross product
/// of its diagonals.
double face_area_squared_times_4(const Nodes8& x, int a, int b, int c, int d) {
  const auto at = [&](int i) { return x[static_cast<std::size_t>(i)]; };
  return (at(c) - at(a)).cross(at(d) - at(b)).squaredNorm();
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

/// FB 1981 eq. 79 for node A: with the nodes renumbered by the reflection that carries node 1
/// (here 0) onto A, 12 b_x = y2((z6-z3)-(z4-z5)) + y3(z2-z4) + y4((z3-z8)-(z5-z2))
/// + y5((z8-z6)-(z2-z4)) + y6(z5-z2) + y8(z4-z5) (1-based), and cyclically for y and z. The
/// renumbering is a compile-time constant, so the nodes are read in place: `node(n, d)` is
/// coordinate d of node n, `out(a, d)` takes 12 b_a(d).
template <std::size_t A, class Node, class Out> void fb_gradient_times_12(Node&& node, Out&& out) {
  constexpr auto& o = kReflection[A];
  const auto at = [&](std::size_t k, int d) { return node(o[k], d); };
  const auto component = [&](int y, int z) {
    return at(1, y) * ((at(5, z) - at(2, z)) - (at(3, z) - at(4, z))) +
           at(2, y) * (at(1, z) - at(3, z)) +
           at(3, y) * ((at(2, z) - at(7, z)) - (at(4, z) - at(1, z))) +
           at(4, y) * ((at(7, z) - at(5, z)) - (at(1, z) - at(3, z))) +
           at(5, y) * (at(4, z) - at(1, z)) + at(7, y) * (at(3, z) - at(4, z));
  };
  out(A, 0, component(1, 2));
  out(A, 1, component(2, 0));
  out(A, 2, component(0, 1));
}

template <class Node, class Out, std::size_t... A>
void all_fb_gradients_times_12(Node&& node, Out&& out, std::index_sequence<A...>) {
  (fb_gradient_times_12<A>(node, out), ...);
}

/// An odd number of flipped axes reverses the orientation and the sign of V.
constexpr double reflection_sign(std::size_t a) {
  return kXi[a] * kEta[a] * kZeta[a] < 0 ? 1.0 : -1.0;
}

} // namespace

Hex8Gradient hex8_gradient(const Nodes8& x) {
  // The 24 sums first, then the divisions in one loop (packed) and the reflection's sign:
  // the same bits as dividing each sum in place.
  std::array<double, 24> raw;
  all_fb_gradients_times_12(
      [&](std::size_t n, int d) { return x[n](d); },
      [&](std::size_t a, int d, double value) { raw[3 * a + static_cast<std::size_t>(d)] = value; },
      std::make_index_sequence<8>{});
  for (double& r : raw) {
    r /= 12.0;
  }
  Hex8Gradient out;
  std::array<double, 8> third; // x_a . b_a / 3
  for (std::size_t a = 0; a < 8; ++a) {
    const double sign = reflection_sign(a);
    out.b[a] = tensor::Vec3(sign * raw[3 * a], sign * raw[3 * a + 1], sign * raw[3 * a + 2]);
    third[a] = x[a].dot(out.b[a]);
  }
  for (double& t : third) {
    t /= 3.0;
  }
  out.volume_mm3 = 0.0;
  for (const double t : third) {
    out.volume_mm3 += t;
  }
  return out;
}

void hex8_gradient_lanes(const LaneNodes& x, LaneNodes& b, tensor::Lanes& volume_mm3) {
  // hex8_gradient lane by lane, in the same order of operations: the same bits.
#pragma GCC ivdep
  for (std::size_t l = 0; l < tensor::kLanes; ++l) {
    all_fb_gradients_times_12(
        [&x, l](std::size_t n, int d) { return x[n][static_cast<std::size_t>(d)][l]; },
        [&b, l](std::size_t a, int d, double value) {
          b[a][static_cast<std::size_t>(d)][l] = reflection_sign(a) * (value / 12.0);
        },
        std::make_index_sequence<8>{});
    double volume = 0.0;
#pragma GCC unroll 24
    for (std::size_t a = 0; a < 8; ++a) {
      const double dot =
          x[a][0][l] * b[a][0][l] + x[a][1][l] * b[a][1][l] + x[a][2][l] * b[a][2][l];
      volume += dot / 3.0;
    }
    volume_mm3[l] = volume;
  }
}

Hex8Quadrature hex8_quadrature(const Nodes8& x0) {
  const double g = 1.0 / std::sqrt(3.0);
  Hex8Quadrature out;
  for (std::size_t p = 0; p < 8; ++p) {
    const double xi = g * kXi[p];
    const double eta = g * kEta[p];
    const double zeta = g * kZeta[p];
    std::array<tensor::Vec3, 8> dn; // dN_a / d(xi, eta, zeta)
    tensor::Mat3 J = tensor::Mat3::Zero();
    for (std::size_t a = 0; a < 8; ++a) {
      dn[a] = 0.125 * tensor::Vec3(kXi[a] * (1 + eta * kEta[a]) * (1 + zeta * kZeta[a]),
                                   kEta[a] * (1 + xi * kXi[a]) * (1 + zeta * kZeta[a]),
                                   kZeta[a] * (1 + xi * kXi[a]) * (1 + eta * kEta[a]));
      J += x0[a] * dn[a].transpose(); // J_ij = dX_i / dxi_j
    }
    const double det = J.determinant();
    out.volume_mm3[p] = det; // unit weights
    const tensor::Mat3 inverse_transpose = J.inverse().transpose();
    for (std::size_t a = 0; a < 8; ++a) {
      out.dN_dX[p][a] = inverse_transpose * dn[a];
    }
  }
  return out;
}

std::array<tensor::Mat3, 8> point_deformation_gradients(const Nodes8& x, const Hex8Quadrature& q) {
  // Plain accumulators (as in deformation_gradient): the compiler keeps them in registers.
  std::array<tensor::Mat3, 8> F;
  for (std::size_t p = 0; p < 8; ++p) {
    std::array<double, 9> f{};
    for (std::size_t a = 0; a < 8; ++a) {
      const tensor::Vec3& d = q.dN_dX[p][a];
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          f[static_cast<std::size_t>(3 * i + j)] += x[a](i) * d(j);
        }
      }
    }
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        F[p](i, j) = f[static_cast<std::size_t>(3 * i + j)];
      }
    }
  }
  return F;
}

std::array<tensor::Vec3, 8> selective_forces(const std::array<tensor::Mat3, 8>& F,
                                             const std::array<tensor::Mat3, 8>& cauchy_MPa,
                                             const Hex8Quadrature& q, const Hex8Gradient& current,
                                             double j_bar) {
  std::array<tensor::Vec3, 8> force;
  force.fill(tensor::Vec3::Zero());
  double pressure_volume = 0.0;
  for (std::size_t p = 0; p < 8; ++p) {
    const double volume = j_bar * q.volume_mm3[p];
    const double pressure = cauchy_MPa[p].trace() / 3.0;
    const tensor::Mat3 deviatoric = cauchy_MPa[p] - pressure * tensor::Mat3::Identity();
    // dev(sigma) F^-T, scaled by the point's volume: one matrix for the eight nodes.
    const tensor::Mat3 weighted = volume * deviatoric * F[p].inverse().transpose();
    for (std::size_t a = 0; a < 8; ++a) {
      force[a] += weighted * q.dN_dX[p][a];
    }
    pressure_volume += pressure * volume;
  }
  const double mean_pressure = pressure_volume / current.volume_mm3;
  for (std::size_t a = 0; a < 8; ++a) {
    force[a] += mean_pressure * current.b[a];
  }
  return force;
}

Hex8Gradient hex8_gradient_by_quadrature(const Nodes8& x) {
  // b_a = int dN_a/dx dV = sum_p dN_a/dx(p) det J(p): the 2x2x2 rule at the current nodes.
  const Hex8Quadrature q = hex8_quadrature(x);
  Hex8Gradient out{0.0, {}};
  out.b.fill(tensor::Vec3::Zero());
  for (std::size_t p = 0; p < 8; ++p) {
    out.volume_mm3 += q.volume_mm3[p];
    for (std::size_t a = 0; a < 8; ++a) {
      out.b[a] += q.volume_mm3[p] * q.dN_dX[p][a];
    }
  }
  return out;
}

tensor::Mat3 deformation_gradient(const Nodes8& x, const Hex8Gradient& reference) {
  // Accumulated in registers entry by entry, a = 0..7, then divided: the order of
  // F += x_a b_a^T, F / V0.
  std::array<double, 9> f{};
  for (std::size_t a = 0; a < 8; ++a) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        f[static_cast<std::size_t>(3 * i + j)] += x[a](i) * reference.b[a](j);
      }
    }
  }
  tensor::Mat3 F;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      F(i, j) = f[static_cast<std::size_t>(3 * i + j)] / reference.volume_mm3;
    }
  }
  return F;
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
  const double inverse_volume = 1.0 / g.volume_mm3;
  for (std::size_t m = 0; m < 4; ++m) {
    tensor::Vec3 gx = tensor::Vec3::Zero(); // sum_b Gamma_mb x_b
    for (std::size_t b = 0; b < 8; ++b) {
      gx += kGamma[m][b] * x[b];
    }
    for (std::size_t a = 0; a < 8; ++a) {
      gamma[m][a] = kGamma[m][a] - gx.dot(g.b[a]) * inverse_volume;
    }
  }
  return gamma;
}

tensor::Vec3 layer_normal(const Nodes8& x) {
  tensor::Vec3 x_xi = tensor::Vec3::Zero();
  tensor::Vec3 x_eta = tensor::Vec3::Zero();
  for (std::size_t a = 0; a < 8; ++a) {
    x_xi += kXi[a] * x[a];
    x_eta += kEta[a] * x[a];
  }
  const tensor::Vec3 n = x_xi.cross(x_eta);
  return n.norm() > 1.0e-12 * x_xi.norm() * x_eta.norm() ? n : tensor::Vec3::Zero();
}

double characteristic_length(const Nodes8& x, double volume_mm3) {
  // One square root, of the largest: sqrt is monotone and correctly rounded, so this is the
  // largest of the six areas to the bit.
  double largest_squared = 0.0;
  for (const auto& f : kHexFaces) {
    largest_squared =
        std::max(largest_squared,
                 face_area_squared_times_4(x, static_cast<int>(f[0]), static_cast<int>(f[1]),
                                           static_cast<int>(f[2]), static_cast<int>(f[3])));
  }
  const double largest = 0.5 * std::sqrt(largest_squared);
  return volume_mm3 / largest;
}

} // namespace dermadyn::solver
