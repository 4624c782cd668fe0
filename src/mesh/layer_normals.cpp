#include "mesh/layer_normals.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace dermadyn::mesh {

std::vector<tensor::Vec3> layer_normals(const Mesh& mesh) {
  // Natural-coordinate signs of the corners (mesh.hpp's node order).
  constexpr int kXi[8] = {-1, 1, 1, -1, -1, 1, 1, -1};
  constexpr int kEta[8] = {-1, -1, 1, 1, -1, -1, 1, 1};
  std::vector<tensor::Vec3> normals;
  normals.reserve(static_cast<std::size_t>(mesh.element_count()));
  for (const ElementBlock& block : mesh.blocks) {
    for (std::size_t e = 0; e < block.elements.size(); ++e) {
      tensor::Vec3 x_xi = tensor::Vec3::Zero();
      tensor::Vec3 x_eta = tensor::Vec3::Zero();
      for (int a = 0; a < 8; ++a) {
        const tensor::Vec3& x = mesh.coordinates_mm[static_cast<std::size_t>(block.elements[e][a])];
        x_xi += kXi[a] * x;
        x_eta += kEta[a] * x;
      }
      const tensor::Vec3 n = x_xi.cross(x_eta);
      if (!(n.norm() > 1.0e-12 * x_xi.norm() * x_eta.norm())) {
        throw std::invalid_argument(
            fmt::format("block {} element {}: expected a hex8 whose mid-surface has a normal, "
                        "found parallel tangents",
                        block.name, e + 1));
      }
      normals.push_back(n.normalized());
    }
  }
  return normals;
}

} // namespace dermadyn::mesh
