#include "mesh/structured_grid.hpp"

#include "mesh/size_limit.hpp"

#include <cmath>

namespace dermadyn::mesh {

double graded_fraction(int i, int n, double grading) {
  if (n == 1 || grading == 1.0) {
    return double(i) / n;
  }
  const double q = std::pow(grading, 1.0 / (n - 1));
  return (std::pow(q, i) - 1.0) / (std::pow(q, n) - 1.0);
}

Mesh structured_grid(int nx, int ny, int nz,
                     const std::function<tensor::Vec3(int, int, int)>& position,
                     std::string block_name, int material) {
  const auto node = [&](int i, int j, int k) { return grid_node(i, j, k, nx, ny); };
  check_size("structured grid", double(nx) * double(ny) * double(nz), kOnePointElementBytes);
  Mesh m;
  m.coordinates_mm.resize(static_cast<std::size_t>((nx + 1) * (ny + 1) * (nz + 1)));
  for (int k = 0; k <= nz; ++k) {
    for (int j = 0; j <= ny; ++j) {
      for (int i = 0; i <= nx; ++i) {
        m.coordinates_mm[static_cast<std::size_t>(node(i, j, k))] = position(i, j, k);
      }
    }
  }
  ElementBlock block{std::move(block_name), material, {}};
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
  return m;
}

} // namespace dermadyn::mesh
