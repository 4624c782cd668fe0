#pragma once
/// @file mesh.hpp
/// Nodes, hex8 element blocks (one material each) and named node sets. Coordinates in mm in the
/// reference configuration. Node order of a hex8 (LS-DYNA, Abaqus): 0-1-2-3 the bottom face
/// counter-clockwise seen from above, 4-7 the top face above them.

#include "tensor/tensor.hpp"

#include <array>
#include <string>
#include <vector>

namespace dermadyn::mesh {

using Hex8 = std::array<int, 8>;

/// Elements of one material.
struct ElementBlock {
  std::string name;
  int material; ///< index into the model's material list
  std::vector<Hex8> elements;
};

/// A named set of node indices (sorted, unique).
struct NodeSet {
  std::string name;
  std::vector<int> nodes;
};

class Mesh {
public:
  std::vector<tensor::Vec3> coordinates_mm;
  std::vector<ElementBlock> blocks;
  std::vector<NodeSet> node_sets;

  [[nodiscard]] int node_count() const { return static_cast<int>(coordinates_mm.size()); }
  [[nodiscard]] int element_count() const;
  /// A node set by name; throws std::out_of_range listing the names there are.
  [[nodiscard]] const NodeSet& node_set(const std::string& name) const;
  /// Throws std::invalid_argument for a node index out of range, a repeated node in an element
  /// or an element with non-positive volume (inverted node order).
  void validate() const;
};

} // namespace dermadyn::mesh
