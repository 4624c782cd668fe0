#include "mesh/block_generator.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace dermadyn::mesh {

Mesh block_mesh(const BlockSpec& spec) {
  for (int d = 0; d < 3; ++d) {
    if (!(spec.size_mm(d) > 0.0) || spec.divisions[static_cast<std::size_t>(d)] < 1) {
      throw std::invalid_argument(fmt::format(
          "block: expected a positive size and at least one division along axis {}, found "
          "{} mm and {}",
          d, spec.size_mm(d), spec.divisions[static_cast<std::size_t>(d)]));
    }
  }
  const int nx = spec.divisions[0];
  const int ny = spec.divisions[1];
  const int nz = spec.divisions[2];
  const auto node = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };

  Mesh m;
  m.coordinates_mm.resize(static_cast<std::size_t>((nx + 1) * (ny + 1) * (nz + 1)));
  for (int k = 0; k <= nz; ++k) {
    for (int j = 0; j <= ny; ++j) {
      for (int i = 0; i <= nx; ++i) {
        const tensor::Vec3 t(double(i) / nx, double(j) / ny, double(k) / nz);
        m.coordinates_mm[static_cast<std::size_t>(node(i, j, k))] =
            spec.origin_mm + spec.size_mm.cwiseProduct(t);
      }
    }
  }
  ElementBlock block{spec.name, spec.material, {}};
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        block.elements.push_back({node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k),
                                  node(i, j + 1, k), node(i, j, k + 1), node(i + 1, j, k + 1),
                                  node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1)});
      }
    }
  }
  m.blocks.push_back(std::move(block));

  const std::array<int, 3> n{nx, ny, nz};
  const char* axes = "xyz";
  for (int d = 0; d < 3; ++d) {
    for (const bool high : {false, true}) {
      NodeSet set{fmt::format("{}_{}", axes[d], high ? "max" : "min"), {}};
      for (int id = 0; id < m.node_count(); ++id) {
        const int i = id % (nx + 1);
        const int j = (id / (nx + 1)) % (ny + 1);
        const int k = id / ((nx + 1) * (ny + 1));
        const std::array<int, 3> ijk{i, j, k};
        if (ijk[static_cast<std::size_t>(d)] == (high ? n[static_cast<std::size_t>(d)] : 0)) {
          set.nodes.push_back(id);
        }
      }
      m.node_sets.push_back(std::move(set));
    }
  }
  NodeSet all{"all", {}};
  for (int id = 0; id < m.node_count(); ++id) {
    all.nodes.push_back(id);
  }
  m.node_sets.push_back(std::move(all));
  return m;
}

} // namespace dermadyn::mesh
