#include "mesh/planform.hpp"

#include "mesh/size_limit.hpp"
#include "mesh/structured_grid.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace dermadyn::mesh {
namespace {

using tensor::Vec2;

/// Elements over `length` growing geometrically from size h1 to h2 (n = L ln(h2/h1)/(h2-h1),
/// the integral of dx / h(x) for a linear h).
int graded_divisions(double length, double h1, double h2) {
  const double n =
      std::abs(h2 - h1) < 1e-9 * h1 ? length / h1 : length * std::log(h2 / h1) / (h2 - h1);
  return std::max(1, static_cast<int>(std::lround(n)));
}

/// Throws std::invalid_argument for a radius or mesh size out of range, or an outer square
/// (half-width W, 0: none) that does not reach past the circle.
void check_spec(double R, double L, double W) {
  if (!(R > 0.0) || !(L > 0.0) || !(L <= R)) {
    throw std::invalid_argument(fmt::format(
        "quarter disc: expected a radius > 0 and a mesh size in (0, radius], found {} and {} mm", R,
        L));
  }
  if (W != 0.0 && !(W > R + 0.5 * L)) {
    throw std::invalid_argument(fmt::format(
        "quarter disc: expected an outer half-width beyond the circle (> {} mm), found {} mm",
        R + 0.5 * L, W));
  }
}

/// Point (i, j) of the core's (nc + 1)^2 grid.
int core_point(int i, int j, int nc) {
  return i + (nc + 1) * j;
}

/// The core: a rounded square, its outer sides blended with the circle of radius a that
/// touches them on the axes, e = (1 - b) q + b a q / |q|. A sharp square corner leaves the
/// ring's cells on the diagonal half as deep as on the axes and sheared (about half the
/// stable time step of a square cell); b = 0.4 takes the corner in to 1.25 a. Interior by
/// transfinite (Coons) interpolation of the four sides.
void add_core(Planform& p, int nc, double a) {
  const auto core = [nc](int i, int j) { return core_point(i, j, nc); };
  constexpr double kRounding = 0.4;
  const auto rounded = [&](Vec2 q) {
    return Vec2((1.0 - kRounding) * q + kRounding * a * q.normalized());
  };
  const auto right = [&](double v) { return rounded(Vec2(a, a * v)); };
  const auto top = [&](double u) { return rounded(Vec2(a * u, a)); };
  const Vec2 corner = rounded(Vec2(a, a));
  for (int j = 0; j <= nc; ++j) {
    for (int i = 0; i <= nc; ++i) {
      const double u = double(i) / nc;
      const double v = double(j) / nc;
      // Sides: bottom (a u, 0), left (0, a v), right(v), top(u); corners 0, (a,0), (0,a), corner.
      Vec2 x = (1.0 - v) * Vec2(a * u, 0.0) + v * (i == 0 ? Vec2(0.0, a) : top(u)) +
               (1.0 - u) * Vec2(0.0, a * v) + u * (j == 0 ? Vec2(a, 0.0) : right(v)) -
               ((1.0 - u) * v * Vec2(0.0, a) + u * (1.0 - v) * Vec2(a, 0.0) + u * v * corner);
      if (i == 0) {
        x(0) = 0.0; // exactly on the symmetry planes
      }
      if (j == 0) {
        x(1) = 0.0;
      }
      p.points_mm.push_back(x);
    }
  }
  for (int j = 0; j < nc; ++j) {
    for (int i = 0; i < nc; ++i) {
      p.quads.push_back({core(i, j), core(i + 1, j), core(i + 1, j + 1), core(i, j + 1)});
    }
  }
}

} // namespace

Planform quarter_disc(const QuarterDiscSpec& spec) {
  const double R = spec.radius_mm;
  const double L = spec.mesh_size_mm;
  const double W = spec.half_width_mm;
  check_spec(R, L, W);
  const int nc = std::max(2, static_cast<int>(std::lround(std::numbers::pi * R / (4.0 * L))));
  const double a = 0.6 * R; // the core square's side in the quarter (before rounding)
  // Radial cells of the ring: its longest radial line (on the axes, R - a) at most L long.
  const int nr = std::max(2, static_cast<int>(std::ceil((R - a) / L - 1e-9)));
  const int ns = 2 * nc; // cells along the circle
  const double outer_size = spec.outer_mesh_size_mm > 0.0 ? spec.outer_mesh_size_mm : L;
  const double circle_size = 0.5 * std::numbers::pi * R / ns;
  const double grading = outer_size / circle_size;
  const int no = W > 0.0 ? graded_divisions(W - R, circle_size, outer_size) : 0;
  // Every quad becomes at least one element: refuse a planform that cannot fit before it is
  // allocated.
  check_size("quarter-disc planform", double(nc) * nc + double(ns) * (nr + no),
             kOnePointElementBytes);
  Planform p;
  const auto core = [nc](int i, int j) { return core_point(i, j, nc); };
  add_core(p, nc, a);
  // Rings of 2 nc + 1 points each; ring 0 is the core's edge, from the x axis to the y axis.
  std::vector<std::vector<int>> rings(1);
  for (int s = 0; s <= ns; ++s) {
    rings[0].push_back(s <= nc ? core(nc, s) : core(ns - s, nc));
  }
  const auto add_ring = [&](const std::function<Vec2(int)>& position) {
    std::vector<int> ring;
    for (int s = 0; s <= ns; ++s) {
      ring.push_back(static_cast<int>(p.points_mm.size()));
      p.points_mm.push_back(position(s));
    }
    const std::vector<int>& inner = rings.back();
    for (int s = 0; s < ns; ++s) {
      const auto us = static_cast<std::size_t>(s);
      p.quads.push_back({inner[us], ring[us], ring[us + 1], inner[us + 1]});
    }
    rings.push_back(std::move(ring));
  };
  const auto circle_point = [&](int s, double radius) {
    if (s == ns) {
      return Vec2(0.0, radius); // exactly on the symmetry plane
    }
    const double theta = 0.5 * std::numbers::pi * s / ns;
    return Vec2(radius * std::cos(theta), radius * std::sin(theta));
  };
  std::vector<Vec2> core_edge;
  for (const int id : rings[0]) {
    core_edge.push_back(p.points_mm[static_cast<std::size_t>(id)]);
  }
  for (int l = 1; l <= nr; ++l) {
    const double w = double(l) / nr;
    add_ring([&](int s) {
      return Vec2((1.0 - w) * core_edge[static_cast<std::size_t>(s)] + w * circle_point(s, R));
    });
  }
  p.circle = rings.back();
  if (W > 0.0) {
    const auto edge_point = [&](int s) {
      if (spec.outer_circle) {
        return circle_point(s, W);
      }
      return s <= nc ? Vec2(W, W * s / nc) : Vec2(W * (ns - s) / nc, W);
    };
    for (int m = 1; m <= no; ++m) {
      const double w = graded_fraction(m, no, grading);
      add_ring([&](int s) { return Vec2((1.0 - w) * circle_point(s, R) + w * edge_point(s)); });
    }
  }
  p.outer = rings.back();
  return p;
}

int nearest_point(const Planform& planform, const tensor::Vec2& xy_mm) {
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < planform.points_mm.size(); ++i) {
    const double d = (planform.points_mm[i] - xy_mm).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

Mesh extrude(const Planform& planform, const std::vector<Layer>& layers,
             const std::function<double(double, double)>& z_shift) {
  if (layers.empty()) {
    throw std::invalid_argument("extrude: expected at least one layer, found none");
  }
  std::vector<double> z{layers.front().bottom_mm};
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const Layer& layer = layers[l];
    if (layer.divisions < 1 || !(layer.top_mm > layer.bottom_mm) ||
        std::abs(layer.bottom_mm - z.back()) > 1e-12) {
      throw std::invalid_argument(fmt::format(
          "extrude: layer {}: expected at least one division and a top above a bottom that "
          "meets the layer below, found {} divisions from {} to {} mm",
          layer.block_name, layer.divisions, layer.bottom_mm, layer.top_mm));
    }
    if (!(layer.grading > 0.0)) {
      throw std::invalid_argument(
          fmt::format("extrude: layer {}: expected a positive grading, found {}", layer.block_name,
                      layer.grading));
    }
    // Fractions from the top down (the top element is the finest when grading > 1).
    for (int k = 1; k <= layer.divisions; ++k) {
      const double from_top = graded_fraction(layer.divisions - k, layer.divisions, layer.grading);
      z.push_back(k == layer.divisions
                      ? layer.top_mm
                      : layer.top_mm - (layer.top_mm - layer.bottom_mm) * from_top);
    }
  }
  const auto np = static_cast<int>(planform.points_mm.size());
  check_size("extruded mesh", double(planform.quads.size()) * double(z.size() - 1),
             kOnePointElementBytes);
  const auto node = [&](int point, int level) { return point + np * level; };
  Mesh m;
  for (std::size_t k = 0; k < z.size(); ++k) {
    for (const Vec2& xy : planform.points_mm) {
      const double shift = z_shift ? z_shift(xy(0), xy(1)) : 0.0;
      m.coordinates_mm.emplace_back(xy(0), xy(1), z[k] + shift);
    }
  }
  int level = 0;
  for (const Layer& layer : layers) {
    ElementBlock block{layer.block_name, layer.material, {}};
    NodeSet nodes{layer.block_name + "_nodes", {}};
    for (int k = level; k < level + layer.divisions; ++k) {
      for (const auto& q : planform.quads) {
        block.elements.push_back({node(q[0], k), node(q[1], k), node(q[2], k), node(q[3], k),
                                  node(q[0], k + 1), node(q[1], k + 1), node(q[2], k + 1),
                                  node(q[3], k + 1)});
      }
    }
    for (int id = node(0, level); id < node(0, level + layer.divisions + 1); ++id) {
      nodes.nodes.push_back(id);
    }
    level += layer.divisions;
    m.blocks.push_back(std::move(block));
    m.node_sets.push_back(std::move(nodes));
  }
  const int levels = static_cast<int>(z.size());
  const auto column_set = [&](std::string name, const std::vector<int>& points) {
    NodeSet set{std::move(name), {}};
    for (int k = 0; k < levels; ++k) {
      for (const int pt : points) {
        set.nodes.push_back(node(pt, k));
      }
    }
    std::sort(set.nodes.begin(), set.nodes.end());
    set.nodes.erase(std::unique(set.nodes.begin(), set.nodes.end()), set.nodes.end());
    return set;
  };
  std::vector<int> on_x0;
  std::vector<int> on_y0;
  std::vector<int> every;
  for (int i = 0; i < np; ++i) {
    const Vec2& xy = planform.points_mm[static_cast<std::size_t>(i)];
    if (std::abs(xy(0)) < 1e-9) {
      on_x0.push_back(i);
    }
    if (std::abs(xy(1)) < 1e-9) {
      on_y0.push_back(i);
    }
    every.push_back(i);
  }
  NodeSet bottom{"bottom", {}};
  NodeSet top{"top", {}};
  for (int i = 0; i < np; ++i) {
    bottom.nodes.push_back(node(i, 0));
    top.nodes.push_back(node(i, levels - 1));
  }
  m.node_sets.push_back(std::move(bottom));
  m.node_sets.push_back(std::move(top));
  m.node_sets.push_back(column_set("symmetry_x", on_x0));
  m.node_sets.push_back(column_set("symmetry_y", on_y0));
  m.node_sets.push_back(column_set("circle", planform.circle));
  m.node_sets.push_back(column_set("outer", planform.outer));
  m.node_sets.push_back({"centre_bottom", {node(0, 0)}});
  m.node_sets.push_back({"centre_top", {node(0, levels - 1)}});
  m.node_sets.push_back(column_set("all", every));
  return m;
}

} // namespace dermadyn::mesh
