#pragma once
/// @file dogbone_generator.hpp
/// A quarter dogbone (tension specimen) of hex8 elements, x along the length, y across the
/// width, z through the thickness, symmetric about y = 0 and z = 0. Planform after the ASTM D412
/// die: a straight gauge section, a circular fillet of radius R tangent to it, then a straight
/// grip tab. D412 die C has two radii (14 and 25 mm) for a tangent entry into the tab; one
/// radius is used here, so the fillet meets the tab at an angle.

#include "mesh/mesh.hpp"

namespace dermadyn::mesh {

struct DogboneSpec {
  double gauge_width_mm = 6.35;
  double gauge_length_mm = 33.0;
  double grip_width_mm = 25.0;
  double grip_length_mm = 25.0;
  double fillet_radius_mm = 14.0;
  double thickness_mm = 3.669;
  double mesh_size_mm = 1.0;
  int material = 0;
};

/// Node sets: fixed_grip and moving_grip (the tab nodes at x < 0 and x > 0 ends), symmetry_y
/// (y = 0), symmetry_z (z = 0), gauge_a and gauge_b (the centre-line nodes at x = -+ gauge/2,
/// y = z = 0), centre_width (x = 0, outer edge, z = 0) and centre_thickness (x = 0, y = 0, top).
/// At least 2 elements through the half thickness. Throws std::invalid_argument for
/// inconsistent dimensions (grip narrower than gauge, fillet too small to reach the grip).
[[nodiscard]] Mesh dogbone_mesh(const DogboneSpec& spec);

/// Distance between the grips: the gauge and both fillets, mm.
[[nodiscard]] double grip_separation_mm(const DogboneSpec& spec);

} // namespace dermadyn::mesh
