#include "mesh/mesh.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <stdexcept>

namespace dermadyn::mesh {
namespace {

/// Signed volume of a hex8 as the sum of five tetrahedra (exact for planar faces, and
/// positive for a correctly ordered element of any reasonable shape).
double hex_volume_estimate(const std::vector<tensor::Vec3>& x, const Hex8& n) {
  const auto tet = [&](int a, int b, int c, int d) {
    const tensor::Vec3 p = x[static_cast<std::size_t>(n[a])];
    return (x[static_cast<std::size_t>(n[b])] - p)
               .cross(x[static_cast<std::size_t>(n[c])] - p)
               .dot(x[static_cast<std::size_t>(n[d])] - p) /
           6.0;
  };
  return tet(0, 1, 3, 4) + tet(1, 2, 3, 6) + tet(1, 6, 4, 5) + tet(3, 4, 6, 7) + tet(1, 3, 4, 6);
}

} // namespace

int Mesh::element_count() const {
  int count = 0;
  for (const ElementBlock& b : blocks) {
    count += static_cast<int>(b.elements.size());
  }
  return count;
}

const NodeSet& Mesh::node_set(const std::string& name) const {
  for (const NodeSet& s : node_sets) {
    if (s.name == name) {
      return s;
    }
  }
  std::vector<std::string> names;
  for (const NodeSet& s : node_sets) {
    names.push_back(s.name);
  }
  throw std::out_of_range(
      fmt::format("no node set '{}': the mesh has {}", name, fmt::join(names, ", ")));
}

void Mesh::validate() const {
  for (const ElementBlock& b : blocks) {
    for (std::size_t e = 0; e < b.elements.size(); ++e) {
      Hex8 sorted = b.elements[e];
      std::sort(sorted.begin(), sorted.end());
      if (sorted.front() < 0 || sorted.back() >= node_count()) {
        throw std::invalid_argument(fmt::format(
            "block {}, element {}: node index out of range [0, {})", b.name, e, node_count()));
      }
      if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
        throw std::invalid_argument(
            fmt::format("block {}, element {}: a node appears twice", b.name, e));
      }
      if (!(hex_volume_estimate(coordinates_mm, b.elements[e]) > 0.0)) {
        throw std::invalid_argument(fmt::format(
            "block {}, element {}: non-positive volume (inverted node order?)", b.name, e));
      }
    }
  }
}

} // namespace dermadyn::mesh
