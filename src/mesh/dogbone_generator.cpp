#include "mesh/dogbone_generator.hpp"

#include "mesh/structured_grid.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace dermadyn::mesh {
namespace {

/// Stations from a to b with spacing at most h (at least one interval), excluding a.
void append_stations(std::vector<double>& x, double a, double b, double h) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a) / h - 1e-9)));
  for (int i = 1; i <= n; ++i) {
    x.push_back(a + (b - a) * i / n);
  }
}

} // namespace

double grip_separation_mm(const DogboneSpec& s) {
  const double step = 0.5 * (s.grip_width_mm - s.gauge_width_mm);
  const double r = s.fillet_radius_mm;
  return s.gauge_length_mm + 2.0 * std::sqrt(r * r - (r - step) * (r - step));
}

Mesh dogbone_mesh(const DogboneSpec& s) {
  const double step = (s.grip_width_mm - s.gauge_width_mm) / 2.0;
  if (!(s.gauge_width_mm > 0.0 && s.gauge_length_mm > 0.0 && s.thickness_mm > 0.0 &&
        s.grip_length_mm > 0.0 && s.mesh_size_mm > 0.0)) {
    throw std::invalid_argument("dogbone: expected positive dimensions and mesh size");
  }
  if (!(step > 0.0)) {
    throw std::invalid_argument(
        fmt::format("dogbone: expected a grip wider than the gauge, found {} mm and {} mm",
                    s.grip_width_mm, s.gauge_width_mm));
  }
  if (!(s.fillet_radius_mm > step)) {
    throw std::invalid_argument(fmt::format(
        "dogbone: expected a fillet radius above half the width step ({} mm), found {} mm", step,
        s.fillet_radius_mm));
  }
  const double r = s.fillet_radius_mm;
  const double fillet = std::sqrt(r * r - (r - step) * (r - step)); // length along x
  const double half_gauge = 0.5 * s.gauge_length_mm;
  const double end = half_gauge + fillet + s.grip_length_mm;
  const auto half_width = [&](double x) {
    const double d = std::abs(x) - half_gauge;
    if (d <= 0.0) {
      return 0.5 * s.gauge_width_mm;
    }
    if (d >= fillet) {
      return 0.5 * s.grip_width_mm;
    }
    return 0.5 * s.gauge_width_mm + r - std::sqrt(r * r - d * d);
  };
  // Stations symmetric about x = 0, with nodes exactly at 0, +-gauge/2 and the fillet ends.
  std::vector<double> positive{0.0};
  append_stations(positive, 0.0, half_gauge, s.mesh_size_mm);
  append_stations(positive, half_gauge, half_gauge + fillet, s.mesh_size_mm);
  append_stations(positive, half_gauge + fillet, end, s.mesh_size_mm);
  std::vector<double> xs;
  for (auto it = positive.rbegin(); it != positive.rend(); ++it) {
    if (*it > 0.0) {
      xs.push_back(-*it);
    }
  }
  xs.insert(xs.end(), positive.begin(), positive.end());
  const int ny = std::max(2, static_cast<int>(std::ceil(0.5 * s.gauge_width_mm / s.mesh_size_mm)));
  const int nz = std::max(2, static_cast<int>(std::ceil(0.5 * s.thickness_mm / s.mesh_size_mm)));
  const int nx = static_cast<int>(xs.size()) - 1;
  const auto node = [&](int i, int j, int k) { return grid_node(i, j, k, nx, ny); };
  Mesh m = structured_grid(
      nx, ny, nz,
      [&](int i, int j, int k) {
        const double x = xs[static_cast<std::size_t>(i)];
        return tensor::Vec3(x, half_width(x) * j / ny, 0.5 * s.thickness_mm * k / nz);
      },
      "skin", s.material);

  const auto station = [&](double x) {
    for (int i = 0; i <= nx; ++i) {
      if (std::abs(xs[static_cast<std::size_t>(i)] - x) < 1e-9) {
        return i;
      }
    }
    throw std::logic_error("dogbone: missing station");
  };
  const double grip_start = half_gauge + fillet;
  NodeSet fixed{"fixed_grip", {}};
  NodeSet moving{"moving_grip", {}};
  NodeSet sym_y{"symmetry_y", {}};
  NodeSet sym_z{"symmetry_z", {}};
  for (int k = 0; k <= nz; ++k) {
    for (int j = 0; j <= ny; ++j) {
      for (int i = 0; i <= nx; ++i) {
        const double x = xs[static_cast<std::size_t>(i)];
        const int id = node(i, j, k);
        if (x <= -grip_start + 1e-9) {
          fixed.nodes.push_back(id);
        }
        if (x >= grip_start - 1e-9) {
          moving.nodes.push_back(id);
        }
        if (j == 0) {
          sym_y.nodes.push_back(id);
        }
        if (k == 0) {
          sym_z.nodes.push_back(id);
        }
      }
    }
  }
  for (NodeSet* set : {&fixed, &moving, &sym_y, &sym_z}) {
    std::sort(set->nodes.begin(), set->nodes.end());
    m.node_sets.push_back(std::move(*set));
  }
  m.node_sets.push_back({"gauge_a", {node(station(-half_gauge), 0, 0)}});
  m.node_sets.push_back({"gauge_b", {node(station(half_gauge), 0, 0)}});
  m.node_sets.push_back({"centre_width", {node(station(0.0), ny, 0)}});
  m.node_sets.push_back({"centre_thickness", {node(station(0.0), 0, nz)}});
  return m;
}

} // namespace dermadyn::mesh
