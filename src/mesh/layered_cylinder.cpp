#include "mesh/layered_cylinder.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace dermadyn::mesh {

Mesh layered_cylinder(const LayeredCylinderSpec& s) {
  if (s.layers.empty() || !(s.fine_radius_mm > 0.0) ||
      !(s.fine_size_mm > 0.0 && s.fine_size_mm <= s.coarse_size_mm)) {
    throw std::invalid_argument(fmt::format(
        "layered cylinder: expected layers, a fine radius > 0 and 0 < fine size <= coarse "
        "size, found {} layers, fine radius {} mm, radius {} mm, sizes {} and {} mm",
        s.layers.size(), s.fine_radius_mm, s.radius_mm, s.fine_size_mm, s.coarse_size_mm));
  }
  // Fine to the edge when the fine region reaches within an element of it.
  const bool all_fine = s.fine_radius_mm + s.fine_size_mm >= s.radius_mm;
  const Planform planform =
      all_fine ? quarter_disc({s.radius_mm, 0.0, s.fine_size_mm})
               : quarter_disc({s.fine_radius_mm, s.radius_mm, s.fine_size_mm, s.coarse_size_mm,
                               /*outer_circle=*/true});
  double total = 0.0;
  for (const TissueLayer& l : s.layers) {
    if (!(l.thickness_mm > 0.0)) {
      throw std::invalid_argument(
          fmt::format("layered cylinder: layer {}: expected a positive thickness, found {} mm",
                      l.name, l.thickness_mm));
    }
    if (!(l.min_element_thickness_mm >= 0.0) ||
        (&l == &s.layers.front() && l.min_element_thickness_mm != 0.0)) {
      throw std::invalid_argument(fmt::format(
          "layered cylinder: layer {}: expected a least element thickness >= 0 (0 on the top "
          "layer, whose elements are set by min_top_elements), found {} mm",
          l.name, l.min_element_thickness_mm));
    }
    total += l.thickness_mm;
  }
  // Top layer uniform at the thickness size h0; below it the element thickness grows
  // geometrically with depth from h0 to the coarse size, each layer taking its share of that
  // progression.
  const double h0 = s.thickness_size_mm > 0.0 ? s.thickness_size_mm : s.fine_size_mm;
  std::vector<Layer> layers;
  double top = total;
  const double depth_below = total - s.layers.front().thickness_mm;
  const double growth = depth_below > 0.0 && s.coarse_size_mm > h0
                            ? std::log(s.coarse_size_mm / h0) / depth_below
                            : 0.0;
  for (std::size_t i = 0; i < s.layers.size(); ++i) {
    const TissueLayer& l = s.layers[i];
    const double bottom = top - l.thickness_mm;
    if (i == 0) {
      const int n =
          std::max(s.min_top_elements, static_cast<int>(std::ceil(l.thickness_mm / h0 - 1e-9)));
      layers.push_back({l.name, l.material, n, bottom, top, 1.0});
    } else {
      // Element size h(D) = h0 exp(growth D) at depth D below the skin.
      const double depth = (total - s.layers.front().thickness_mm) - top;
      const double graded_top = h0 * std::exp(growth * depth);
      const double h_top = std::max(graded_top, l.min_element_thickness_mm);
      const double h_bottom = std::max(graded_top * std::exp(growth * l.thickness_mm), h_top);
      const double mean =
          h_bottom > h_top * (1.0 + 1e-9) ? (h_bottom - h_top) / std::log(h_bottom / h_top) : h_top;
      const int n = std::max(1, static_cast<int>(std::lround(l.thickness_mm / mean)));
      layers.push_back({l.name, l.material, n, bottom, top, n > 1 ? h_bottom / h_top : 1.0});
    }
    top = bottom;
  }
  std::reverse(layers.begin(), layers.end()); // extrude() stacks bottom to top
  for (Layer& l : layers) {
    const double offset = -total; // skin surface at z = 0, base at z = -total
    l.bottom_mm += offset;
    l.top_mm += offset;
  }
  return extrude(planform, layers, s.z_shift);
}

} // namespace dermadyn::mesh
