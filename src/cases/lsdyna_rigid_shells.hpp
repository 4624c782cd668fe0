#pragma once
/// @file lsdyna_rigid_shells.hpp
/// Shell meshes of dermadyn's analytic rigid surfaces, for a keyword deck: LS-DYNA contact
/// needs a meshed master surface where dermadyn uses the exact distance function. Spheres,
/// cylinders (with their rounded edges), clamp plates with their rounded hole and tubes are
/// meshes of revolution; a plane is a square patch. Surfaces without an end (plane, plate,
/// tube) are cut to the deformable mesh's extent plus a margin. Every node is moved half the
/// shell thickness into the solid (along the distance function's gradient; a sharp rim's node
/// along both faces' normals), so the shell's contact surface, half a thickness out from its
/// mid-surface, is dermadyn's surface.

#include "solver/rigid_surface.hpp"

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace dermadyn::cases {

/// Nodes (mm) and four-node shells of one rigid surface; a triangle repeats its third node
/// (LS-DYNA's degenerate quadrilateral, n3 = n4).
struct ShellMesh {
  std::vector<tensor::Vec3> nodes_mm;
  std::vector<std::array<int, 4>> shells;
};

/// Elements around a surface of revolution.
inline constexpr int kShellSegments = 48;

/// The shell mesh of `shape` (at its t = 0 position) for shells of `thickness_mm`, covering
/// the nodes `extent_mm` (the deformable mesh) with a margin of a tenth of its size plus 2 mm.
[[nodiscard]] ShellMesh rigid_shell_mesh(const solver::Shape& shape,
                                         std::span<const tensor::Vec3> extent_mm,
                                         double thickness_mm);

/// The comment lines (their text after the '$', each under 80 characters) that carry `shape`
/// exactly, every number to 17 digits, lengths in mm; the importer reads them back instead of
/// fitting a shape to the shells: " dermadyn-shape: sphere", then " dermadyn-shape+ X Y Z"
/// lines of up to three numbers: sphere centre, radius; cylinder face centre, axis, radius,
/// length, edge radius; plane point, normal; hole-plate point, normal, hole radius, edge
/// radius; tube point, axis, inner radius.
[[nodiscard]] std::vector<std::string> shape_tag(const solver::Shape& shape);
/// The shape the comments of a keyword carry (shape_tag's lines among them), lengths times
/// `length_mm`; nullopt when none is a tag. Throws std::invalid_argument for a tag that does
/// not read.
[[nodiscard]] std::optional<solver::Shape>
parse_shape_tag(std::span<const std::string_view> comments, double length_mm);

} // namespace dermadyn::cases
