#pragma once
/// @file hex8.hpp
/// The one-point hex8 of Flanagan & Belytschko (1981, Int. J. Numer. Meth. Eng. 17:679): the
/// mean (uniform) gradient operator, the deformation gradient, nodal internal forces, the
/// hourglass shape vectors gamma and the characteristic length for the time step.
/// Node order as in mesh/mesh.hpp; natural coordinates of node a are (XI[a], ETA[a], ZETA[a]).

#include "tensor/lanes.hpp"
#include "tensor/tensor.hpp"

#include <array>

namespace dermadyn::solver {

using Nodes8 = std::array<tensor::Vec3, 8>;
/// Eight nodal values of one component.
using Nodal8 = std::array<double, 8>;

inline constexpr Nodal8 kXi{-1, 1, 1, -1, -1, 1, 1, -1};
inline constexpr Nodal8 kEta{-1, -1, 1, 1, -1, -1, 1, 1};
inline constexpr Nodal8 kZeta{-1, -1, -1, -1, 1, 1, 1, 1};

/// Hourglass base vectors Gamma (FB 1981 table 1): eta zeta, zeta xi, xi eta, xi eta zeta.
inline constexpr std::array<Nodal8, 4> kGamma{{{1, 1, -1, -1, -1, -1, 1, 1},
                                               {1, -1, -1, 1, -1, 1, 1, -1},
                                               {1, -1, 1, -1, 1, -1, 1, -1},
                                               {-1, 1, -1, 1, 1, -1, 1, -1}}};

/// Volume and b_a = int dN_a/dx dV = dV/dx_a (FB eq. 15-16); B_a = b_a / V.
struct Hex8Gradient {
  double volume_mm3;
  std::array<tensor::Vec3, 8> b;
};

/// Closed form of FB 1981 (eq. 79 for node 1, the other nodes by the reflections of the cube
/// that carry node 1 onto them, with the sign of the reflection); V = (1/3) sum_a x_a . b_a
/// (V is homogeneous of degree 3). Volume <= 0 means an inverted element.
[[nodiscard]] Hex8Gradient hex8_gradient(const Nodes8& x);

/// Coordinates of the eight nodes of tensor::kLanes elements: x[a][d][lane].
using LaneNodes = std::array<std::array<tensor::Lanes, 3>, 8>;

/// hex8_gradient of kLanes elements at once, lane by lane the same bits.
void hex8_gradient_lanes(const LaneNodes& x, LaneNodes& b, tensor::Lanes& volume_mm3);

/// The same by the 2x2x2 rule of hex8_quadrature at these nodes, sum_p dN_a/dx(p) det J(p)
/// (cof(J) dN/dxi has degree <= 3 in each natural coordinate, so the rule is exact): the
/// independent check of the closed form, and of the quadrature the selective element uses.
[[nodiscard]] Hex8Gradient hex8_gradient_by_quadrature(const Nodes8& x);

/// Reference shape-function gradients dN_a/dX and volume weights det(J0) w at the 2x2x2 Gauss
/// points (points in the node order of the natural signs): what the fully integrated,
/// selectively reduced element (LS-DYNA ELFORM 2) evaluates its laws at.
struct Hex8Quadrature {
  std::array<std::array<tensor::Vec3, 8>, 8> dN_dX; ///< [point][node], 1/mm
  std::array<double, 8> volume_mm3;                 ///< per point; they sum to V0
};

/// Throws nothing; a weight <= 0 means the reference element is inverted at that point.
[[nodiscard]] Hex8Quadrature hex8_quadrature(const Nodes8& x0);

/// F at each Gauss point, sum_a x_a (x) dN_a/dX(p).
[[nodiscard]] std::array<tensor::Mat3, 8> point_deformation_gradients(const Nodes8& x,
                                                                      const Hex8Quadrature& q);

/// Nodal forces of the selectively reduced element (F-bar: the laws saw
/// (J_bar / det F_p)^(1/3) F_p, J_bar = V / V0): f_a = sum_p dev(sigma_p) grad N_a(p) J_bar dV0_p
/// + p_bar b_a, with grad N_a(p) = F_p^-T dN_a/dX(p) and p_bar the volume-weighted mean
/// pressure. Their power is sum_p sigma_p : D_bar_p J_bar dV0_p, the deviatoric rate of each
/// point plus the element's mean dilatation rate. For a uniform F they equal sigma b_a.
[[nodiscard]] std::array<tensor::Vec3, 8>
selective_forces(const std::array<tensor::Mat3, 8>& F,
                 const std::array<tensor::Mat3, 8>& cauchy_MPa, const Hex8Quadrature& q,
                 const Hex8Gradient& current, double j_bar);

/// F = sum_a x_a (x) B0_a with B0 the reference mean gradient: exact for linear fields.
[[nodiscard]] tensor::Mat3 deformation_gradient(const Nodes8& x, const Hex8Gradient& reference);

/// Internal nodal forces f_a = sigma b_a (b in the current configuration), N.
[[nodiscard]] std::array<tensor::Vec3, 8> internal_forces(const tensor::Mat3& cauchy_MPa,
                                                          const Hex8Gradient& current);

/// FB hourglass shape vectors gamma_alpha = Gamma_alpha - (sum_b Gamma_alpha,b x_b) . B_a:
/// orthogonal to every linear field, so they leave uniform strain and rigid motion alone.
[[nodiscard]] std::array<Nodal8, 4> hourglass_shapes(const Nodes8& x, const Hex8Gradient& g);

/// Volume over the largest face area (LS-DYNA's default length for solids), mm.
[[nodiscard]] double characteristic_length(const Nodes8& x, double volume_mm3);

/// The normal of the element's layer, x_xi x x_eta at its centre (x_xi, x_eta the tangents of
/// the mid-surface between the bottom face, nodes 0-3, and the top face, 4-7), not normalised;
/// zero when those tangents are parallel. For the set-ups' meshes (layers stacked along zeta:
/// skin, adipose, muscle, the dogbone's thickness) it is the skin surface's normal: (0, 0, 1) on
/// a flat sample, the dome's on a domed one, whatever the columns' shear.
[[nodiscard]] tensor::Vec3 layer_normal(const Nodes8& x);

/// Whether an element's volume shrinks fast enough for the bulk viscosity (and its share of
/// the stable step) to act: div v below -1e-12 of its wave speed over its step length
/// V / sqrt(2 sum |b_a|^2) (bb = sum |b_a|^2). Slower rates are round-off of an element at
/// rest, whose sign would otherwise switch the linear term's 6 % of the step on and off.
[[gnu::always_inline]] inline bool compressing_beyond_rest(double divergence, double wave,
                                                           double volume_mm3, double bb) {
  constexpr double kRestRate = 1.0e-12;
  const double shrink = divergence * volume_mm3; // compared squared: no root in the hot loop
  return shrink < 0.0 && shrink * shrink > kRestRate * kRestRate * wave * wave * 2.0 * bb;
}

} // namespace dermadyn::solver
