#include "setups/sam.hpp"

#include "data/butterworth.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>
#include <tuple>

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

bool base_held(std::string_view base, const BodyRegion& region) {
  return base == "held" || (base == "region" && region.base_held);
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

const KeyTable<TissueKeys>& tissue_keys() {
  static const KeyTable<TissueKeys> table({
      {{"adipose_material", KeyKind::material, "adipose", "-",
        "adipose law: built-in set or material file (ogden-prony)"},
       &TissueKeys::adipose_material},
      {{"muscle_material", KeyKind::material, "muscle", "-",
        "muscle law: built-in set or material file (ogden-prony)"},
       &TissueKeys::muscle_material},
      {{"muscle_poisson_ratio", KeyKind::number, "0", "-",
        "override the muscle's Poisson ratio (0: keep the set's; source 0.49999)", 0.0, 0.49999},
       &TissueKeys::muscle_poisson_ratio},
  });
  return table;
}

std::vector<material::Material> tissue_materials(const TissueKeys& k, material::Material skin) {
  material::Material muscle = *k.muscle_material;
  if (k.muscle_poisson_ratio > 0.0) {
    muscle = material::with_poisson_ratio(muscle, k.muscle_poisson_ratio);
  }
  return {std::move(skin), *k.adipose_material, std::move(muscle)};
}

std::vector<mesh::TissueLayer> tissue_layers(double skin_mm, double adipose_mm, double muscle_mm,
                                             double muscle_element_mm) {
  return {{"skin", 0, skin_mm, 0.0},
          {"adipose", 1, adipose_mm, 0.0},
          {"muscle", 2, muscle_mm, muscle_element_mm}};
}

void check_mesh_sizes(double mesh_size_mm, double coarse_size_mm) {
  if (!(coarse_size_mm >= mesh_size_mm)) {
    throw material::InvalidParameter("coarse_size_mm", "at least mesh_size_mm",
                                     fmt::format("{} mm", coarse_size_mm));
  }
}

solver::Shape flat_face(double edge, const std::string& edge_key, double radius_mm,
                        double face_z_mm) {
  if (!(edge <= radius_mm)) {
    throw material::InvalidParameter(
        edge_key, fmt::format("an edge radius at most the radius {} mm", radius_mm),
        fmt::format("{} mm", edge));
  }
  return solver::Cylinder{tensor::Vec3(0, 0, face_z_mm), tensor::Vec3(0, 0, -1), radius_mm,
                          std::max(2.0 * edge, radius_mm), edge};
}

std::vector<std::size_t> elements_beyond_radius(const mesh::Mesh& m, double radius_mm,
                                                const std::vector<std::string>& blocks) {
  std::vector<std::size_t> out;
  std::size_t e = 0;
  for (const mesh::ElementBlock& b : m.blocks) {
    const bool listed = std::find(blocks.begin(), blocks.end(), b.name) != blocks.end();
    for (const mesh::Hex8& h : b.elements) {
      tensor::Vec3 centroid = tensor::Vec3::Zero();
      for (const int n : h) {
        centroid += m.coordinates_mm[static_cast<std::size_t>(n)] / 8.0;
      }
      if (listed && centroid.head<2>().norm() > radius_mm) {
        out.push_back(e);
      }
      ++e;
    }
  }
  return out;
}

std::vector<std::size_t> elements_touching(const mesh::Mesh& m, const std::string& set,
                                           const std::string& block) {
  const std::vector<int>& nodes = m.node_set(set).nodes; // sorted
  std::vector<std::size_t> out;
  std::size_t e = 0;
  for (const mesh::ElementBlock& b : m.blocks) {
    for (const mesh::Hex8& h : b.elements) {
      if ((block.empty() || b.name == block) && std::any_of(h.begin(), h.end(), [&](int n) {
            return std::binary_search(nodes.begin(), nodes.end(), n);
          })) {
        out.push_back(e);
      }
      ++e;
    }
  }
  return out;
}

namespace {

/// `values` on n uniform times from the first to the last of `times_ms`.
std::pair<std::vector<double>, std::vector<double>> resample(const std::vector<double>& times_ms,
                                                             const std::vector<double>& values) {
  const std::size_t n = times_ms.size();
  const double dt = (times_ms.back() - times_ms.front()) / static_cast<double>(n - 1);
  std::vector<double> t(n);
  std::vector<double> y(n);
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = std::min(times_ms.front() + dt * static_cast<double>(i), times_ms.back());
    while (j + 2 < n && times_ms[j + 1] < t[i]) {
      ++j;
    }
    const double span = times_ms[j + 1] - times_ms[j];
    const double w = span > 0.0 ? std::clamp((t[i] - times_ms[j]) / span, 0.0, 1.0) : 0.0;
    y[i] = values[j] + w * (values[j + 1] - values[j]);
  }
  return {t, y};
}

/// Zero-phase Butterworth of `order` poles in effect with its -3 dB point at cutoff_hz.
std::vector<double> zero_phase(const std::vector<double>& x, double dt_ms, int order,
                               double cutoff_hz) {
  const double fs_hz = 1000.0 / dt_ms;
  try {
    return data::zero_phase_lowpass(x, fs_hz, order, cutoff_hz);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(
        fmt::format("force filter of the history (interval {} ms): {}; lower history_interval_ms",
                    dt_ms, e.what()));
  }
}

} // namespace

const KeyTable<ForceFilterKeys>& force_filter_keys() {
  static const KeyTable<ForceFilterKeys> table({
      {{"force_cutoff_hz", KeyKind::number, "4000", "Hz",
        "-3 dB point of the force low pass (source: 4000 Hz)", 1.0, 1e7},
       &ForceFilterKeys::force_cutoff_hz},
      {{"force_filter_order", KeyKind::integer, "4", "-",
        "poles of the zero-phase Butterworth low pass (even)", 2, 20},
       &ForceFilterKeys::force_filter_order},
  });
  return table;
}

SeriesTable force_table(const std::string& name, const std::string& raw_column,
                        const FilteredForce& f) {
  SeriesTable t{name, {"time_ms", raw_column, "filtered_N"}, {}};
  for (std::size_t i = 0; i < f.times_ms.size(); ++i) {
    t.rows.push_back({f.times_ms[i], f.raw_N[i], f.filtered_N[i]});
  }
  return t;
}

void check_force_filter(const ForceFilterKeys& filter, double history_interval_ms) {
  const long order = filter.force_filter_order;
  if (order % 2 != 0) {
    throw material::InvalidParameter("force_filter_order", "an even number of poles",
                                     fmt::format("{}", order));
  }
  const double nyquist_hz = 0.5e3 / history_interval_ms;
  const double design_hz =
      filter.force_cutoff_hz / std::pow(std::sqrt(2.0) - 1.0, 1.0 / double(order));
  if (!(design_hz < 0.5 * nyquist_hz)) {
    throw material::InvalidParameter(
        "force_cutoff_hz",
        fmt::format("a cut-off below {:.4g} Hz for history_interval_ms = {} (or a shorter "
                    "interval)",
                    0.5 * nyquist_hz * std::pow(std::sqrt(2.0) - 1.0, 1.0 / double(order)),
                    history_interval_ms),
        fmt::format("{} Hz", filter.force_cutoff_hz));
  }
}

FilteredForce low_pass(const std::vector<double>& times_ms, const std::vector<double>& values,
                       int order, double cutoff_hz) {
  FilteredForce out;
  if (times_ms.size() < 3 || !(times_ms.back() > times_ms.front())) {
    return out;
  }
  std::tie(out.times_ms, out.raw_N) = resample(times_ms, values);
  out.filtered_N = zero_phase(out.raw_N, out.times_ms[1] - out.times_ms[0], order, cutoff_hz);
  return out;
}

FilteredForce impactor_force(const std::vector<double>& times_ms,
                             const std::vector<double>& velocity_m_s, double mass_g, int order,
                             double cutoff_hz, RecordStart start) {
  FilteredForce out;
  const std::size_t n = times_ms.size();
  if (n < 3 || !(times_ms.back() > times_ms.front())) {
    return out;
  }
  std::vector<double> v;
  std::tie(out.times_ms, v) = resample(times_ms, velocity_m_s);
  // F = -m dv/dt (braking positive): g mm/ms^2 = N.
  out.raw_N.resize(n);
  const double dt = out.times_ms[1] - out.times_ms[0];
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = i + 1 == n ? n - 1 : i + 1;
    // Free flight before the record: v(-dt) = v(0), a central difference at the first sample.
    const double span =
        i == 0 && start == RecordStart::free_flight ? 2.0 * dt : out.times_ms[b] - out.times_ms[a];
    out.raw_N[i] = -mass_g * (v[b] - v[a]) / span;
  }
  if (start == RecordStart::unknown) {
    out.filtered_N = zero_phase(out.raw_N, dt, order, cutoff_hz);
    return out;
  }
  // The filter's own padding length of zeros before the record: its transient has died there.
  const std::size_t lead = data::butterworth_padding(cutoff_hz, 1000.0 / dt);
  std::vector<double> padded(lead, 0.0);
  padded.insert(padded.end(), out.raw_N.begin(), out.raw_N.end());
  const std::vector<double> filtered = zero_phase(padded, dt, order, cutoff_hz);
  out.filtered_N.assign(filtered.begin() + static_cast<std::ptrdiff_t>(lead), filtered.end());
  return out;
}

} // namespace dermadyn::setups::sam
