#pragma once
/// @file layer_normals.hpp
/// The normal of each hex8's layer: the unit vector x_xi x x_eta at the element's centre, with
/// x_xi, x_eta the tangents of the mid-surface between its bottom face (nodes 0-3) and its top
/// face (4-7). For the meshes the set-ups build (layers stacked along zeta: skin, adipose,
/// muscle, the dogbone's thickness) it is the skin surface's normal, on a flat sample (0, 0, 1)
/// and on a domed one the dome's, whatever the columns' shear.

#include "mesh/mesh.hpp"

#include <vector>

namespace dermadyn::mesh {

/// One unit normal per element, in block order then element order (the solver's element
/// order). Throws std::invalid_argument for an element whose mid-surface tangents are parallel.
[[nodiscard]] std::vector<tensor::Vec3> layer_normals(const Mesh& mesh);

} // namespace dermadyn::mesh
