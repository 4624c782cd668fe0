#include "setups/sam.hpp"

#include "data/butterworth.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace dermadyn::setups::sam {

const std::vector<BodyRegion>& body_regions() {
  // Reference data sub_system: table 14 thicknesses, model radii, base conditions.
  static const std::vector<BodyRegion> regions{
      {"pectoralis-major", 1.52, 4.72, 14.94, 60.0, true},
      {"external-oblique", 1.91, 7.85, 13.83, 60.0, true},
      {"rectus-abdominis", 2.12, 14.5, 17.59, 125.0, false},
  };
  return regions;
}

std::string_view region_choices() {
  return "pectoralis-major|external-oblique|rectus-abdominis";
}

const BodyRegion& body_region(std::string_view name) {
  for (const BodyRegion& r : body_regions()) {
    if (r.name == name) {
      return r;
    }
  }
  throw std::invalid_argument(fmt::format("unknown body region '{}'", name));
}

std::vector<CaseKey> tissue_keys() {
  return {{"adipose_material", KeyKind::material, "adipose", "-",
           "adipose law: built-in set or material file (ogden-prony)"},
          {"muscle_material", KeyKind::material, "muscle", "-",
           "muscle law: built-in set or material file (ogden-prony)"},
          {"muscle_poisson_ratio", KeyKind::number, "0", "-",
           "override the muscle's Poisson ratio (0: keep the set's; source 0.49999)", 0.0,
           0.49999}};
}

std::vector<material::Material> tissue_materials(const CaseValues& v, material::Material skin) {
  material::Material muscle = v.material("muscle_material");
  if (v.number("muscle_poisson_ratio") > 0.0) {
    muscle = material::with_poisson_ratio(muscle, v.number("muscle_poisson_ratio"));
  }
  return {std::move(skin), v.material("adipose_material"), std::move(muscle)};
}

std::vector<mesh::TissueLayer> tissue_layers(double skin_mm, double adipose_mm,
                                             double muscle_mm) {
  return {{"skin", 0, skin_mm}, {"adipose", 1, adipose_mm}, {"muscle", 2, muscle_mm}};
}

std::vector<std::size_t> elements_touching(const mesh::Mesh& m, const std::string& set,
                                           const std::string& block) {
  const std::vector<int>& nodes = m.node_set(set).nodes; // sorted
  std::vector<std::size_t> out;
  std::size_t e = 0;
  for (const mesh::ElementBlock& b : m.blocks) {
    for (const mesh::Hex8& h : b.elements) {
      if ((block.empty() || b.name == block) &&
          std::any_of(h.begin(), h.end(), [&](int n) {
            return std::binary_search(nodes.begin(), nodes.end(), n);
          })) {
        out.push_back(e);
      }
      ++e;
    }
  }
  return out;
}

FilteredForce impactor_force(const std::vector<double>& times_ms,
                             const std::vector<double>& velocity_m_s, double mass_g, int order,
                             double cutoff_hz) {
  FilteredForce out;
  const std::size_t n = times_ms.size();
  if (n < 3 || !(times_ms.back() > times_ms.front())) {
    return out;
  }
  // Uniform times at the mean history interval, the velocity interpolated onto them.
  const double dt = (times_ms.back() - times_ms.front()) / static_cast<double>(n - 1);
  std::vector<double> v(n);
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = std::min(times_ms.front() + dt * static_cast<double>(i), times_ms.back());
    while (j + 2 < n && times_ms[j + 1] < t) {
      ++j;
    }
    const double span = times_ms[j + 1] - times_ms[j];
    const double w = span > 0.0 ? std::clamp((t - times_ms[j]) / span, 0.0, 1.0) : 0.0;
    out.times_ms.push_back(t);
    v[i] = velocity_m_s[j] + w * (velocity_m_s[j + 1] - velocity_m_s[j]);
  }
  // F = -m dv/dt (braking positive): g mm/ms^2 = N.
  out.raw_N.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = i + 1 == n ? n - 1 : i + 1;
    out.raw_N[i] = -mass_g * (v[b] - v[a]) / (out.times_ms[b] - out.times_ms[a]);
  }
  const double fs_hz = 1000.0 / dt;
  // Half the order each way: the forward-backward pair has `order` poles in effect and zero
  // phase; its magnitude is |H_(order/2)|^2, so the single pass's cut-off is raised by
  // (sqrt 2 - 1)^(-1/order) to put the pair's -3 dB point at cutoff_hz (as SAE J211 does).
  const int half = order / 2;
  const double design_hz = cutoff_hz / std::pow(std::sqrt(2.0) - 1.0, 1.0 / order);
  if (design_hz >= 0.5 * fs_hz) {
    throw std::invalid_argument(fmt::format(
        "impactor force filter: cut-off {} Hz too close to the Nyquist frequency {} Hz of the "
        "history (interval {} ms); lower history_interval_ms",
        cutoff_hz, 0.5 * fs_hz, dt));
  }
  const data::Sections s = data::butterworth_lowpass(half, design_hz, fs_hz);
  out.filtered_N = data::filter_phaseless(s, out.raw_N, data::butterworth_padding(cutoff_hz, fs_hz));
  return out;
}

} // namespace dermadyn::setups::sam
