#include "cases/erosion_watch.hpp"

#include "material/qlv_ogden_damage.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace dermadyn::cases {

ErosionWatch erosion_watch(const solver::Model& model) {
  ErosionWatch w;
  std::size_t first = 0;
  for (const mesh::ElementBlock& b : model.mesh.blocks) {
    const std::size_t last = first + b.elements.size();
    const auto* law = std::get_if<material::QlvOgdenDamage>(
        &model.materials[static_cast<std::size_t>(b.material)]);
    if (law != nullptr && law->parameters().switches.erosion) {
      w.failure_stretch = std::min(w.failure_stretch, law->parameters().damage.failure_stretch);
      w.ranges.emplace_back(first, last);
    }
    first = last;
  }
  return w;
}

std::string erosion_progress(const ErosionWatch& w, const solver::ExplicitSolver& solver,
                             bool ends_at_erosion) {
  if (!ends_at_erosion || w.ranges.empty()) {
    return {};
  }
  // The element nearest its own erosion stretch (the same for every element of a law without
  // a size regularisation): the largest share of its failure strain.
  double largest = 1.0;
  double at = w.failure_stretch;
  double share = 0.0;
  for (const auto& [first, last] : w.ranges) {
    for (std::size_t e = first; e < last; ++e) {
      const double s = (solver.max_stretch()[e] - 1.0) / (solver.erosion_stretch()[e] - 1.0);
      if (s > share) {
        share = s;
        largest = solver.max_stretch()[e];
        at = solver.erosion_stretch()[e];
      }
    }
  }
  return fmt::format(" (or sooner: largest stretch {:.3f} of the {:.3g} that erodes)", largest, at);
}

} // namespace dermadyn::cases
