#pragma once
/// @file element_physics.hpp
/// The formulas both element paths use, the scalar one (element_force) and the packed one
/// (packed_forces, in lanes): the hexahedron's face table, the linear + quadratic bulk
/// viscosity, the Flanagan-Belytschko hourglass coefficient and the element's stable step.
/// Inline, so that the lane loops still vectorise; each written once.

#include <array>
#include <cmath>
#include <cstddef>

namespace dermadyn::solver {

/// The six faces of a hex8 (nodes 0-3 bottom, 4-7 top), each counter-clockwise seen from
/// outside: bottom, top, then the four sides.
inline constexpr std::array<std::array<std::size_t, 4>, 6> kHexFaces{
    {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};

/// Bulk viscosity of a compressing element: the pressure q (MPa) and the speed it adds to
/// the wave speed for the stable step (LS-DYNA theory manual, section 18), zero when not
/// compressing (compressing_beyond_rest).
struct BulkViscosity {
  double q;
  double speed;
};

[[gnu::always_inline]] inline BulkViscosity bulk_viscosity(bool compressing, double rho,
                                                           double length, double divergence,
                                                           double wave, double linear,
                                                           double quadratic) {
  if (!compressing) {
    return {0.0, 0.0};
  }
  return {rho * length *
              (quadratic * length * divergence * divergence - linear * wave * divergence),
          linear * wave + quadratic * length * std::abs(divergence)};
}

/// The FB hourglass coefficient: viscous c rho c_hg V^(2/3) / 4 (on the modal velocities), or
/// stiffness c rho c_hg^2 sum|b_a|^2 / (8 V) dt (on the modal displacement increments);
/// `volume_two_thirds` is V^(2/3) as the caller computes it, `hourglass_wave` the law's
/// hourglass wave speed (0: the dilatational one, `wave`).
[[gnu::always_inline]] inline double hourglass_coefficient(bool viscous, double coefficient,
                                                           double rho, double hourglass_wave,
                                                           double wave, double volume_two_thirds,
                                                           double bb, double volume, double dt_ms) {
  const double c = hourglass_wave > 0.0 ? hourglass_wave : wave;
  return viscous ? coefficient * rho * c * volume_two_thirds / 4.0
                 : coefficient * rho * c * c * bb / (8.0 * volume) * dt_ms;
}

/// The element's step length from its own eigenvalue bound (FB 1981 eq. 55:
/// omega_max^2 <= 8 c^2 sum|b_a|^2 / V^2): V / sqrt(2 sum|b_a|^2), 1/sqrt(3) of a cube's edge.
/// LS-DYNA's V / (largest face area) overestimates it by sqrt(3) and lets free corners of a
/// mesh go unstable (tests/solver_test.cpp, colliding blocks).
[[gnu::always_inline]] inline double step_length(double volume, double bb) {
  return volume / std::sqrt(2.0 * bb);
}

/// The stable step: the step length over the wave speed raised by the bulk viscosity.
[[gnu::always_inline]] inline double stable_step(double volume, double bb, double bulk_speed,
                                                 double wave) {
  return step_length(volume, bb) / (bulk_speed + std::sqrt(bulk_speed * bulk_speed + wave * wave));
}

} // namespace dermadyn::solver
