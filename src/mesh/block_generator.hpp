#pragma once
/// @file block_generator.hpp
/// A structured block of hex8 elements with named node sets on its six faces.

#include "mesh/mesh.hpp"

namespace dermadyn::mesh {

struct BlockSpec {
  tensor::Vec3 origin_mm = tensor::Vec3::Zero();
  tensor::Vec3 size_mm = tensor::Vec3::Ones();
  std::array<int, 3> divisions{1, 1, 1};
  int material = 0;
  std::string name = "block";
};

/// Nodes on a regular grid, node (i, j, k) at index i + (nx+1) (j + (ny+1) k); elements in the
/// same order. Node sets: x_min, x_max, y_min, y_max, z_min, z_max and all. Throws
/// std::invalid_argument for a non-positive size or fewer than one division.
[[nodiscard]] Mesh block_mesh(const BlockSpec& spec);

} // namespace dermadyn::mesh
