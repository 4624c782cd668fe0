#pragma once
/// @file sam.hpp
/// What the skin-adipose-muscle (SAM) set-ups share (the source's ch. 7): the body regions of
/// table 14, the tissue material keys, the layered quarter model and the impactor-force filter.

#include "mesh/layered_cylinder.hpp"
#include "setups/key_table.hpp"
#include "setups/setup.hpp"

#include <string>
#include <vector>

namespace dermadyn::setups::sam {

/// A body region of table 14: layer thicknesses, model radius and how its base is supported.
struct BodyRegion {
  std::string_view name;
  double skin_mm;
  double adipose_mm;
  double muscle_mm;
  double model_radius_mm;
  bool base_held; ///< base held vertically, free in plane (muscle on bone); false: free
};

/// pectoralis-major, external-oblique, rectus-abdominis.
[[nodiscard]] const std::vector<BodyRegion>& body_regions();
/// Whether the base is held vertically for the `base` key's value (region | held | free) on
/// `region`: held, or the region's own support (muscle on bone) for `region`.
[[nodiscard]] bool base_held(std::string_view base, const BodyRegion& region);
/// "a|b|c" for a choice key.
[[nodiscard]] std::string_view region_choices();
[[nodiscard]] const BodyRegion& body_region(std::string_view name);

/// The tissue keys' values: the adipose and muscle laws and the muscle's Poisson override.
struct TissueKeys {
  const material::Material* adipose_material = nullptr; ///< the case's, resolved
  const material::Material* muscle_material = nullptr;
  double muscle_poisson_ratio = 0.0; ///< 0: the set's
};
/// adipose_material, muscle_material, muscle_poisson_ratio.
[[nodiscard]] const KeyTable<TissueKeys>& tissue_keys();

/// A SAM set-up's keys: its own (`own`), then the force filter's and the tissue's.
template <class Keys>
[[nodiscard]] std::vector<CaseKey> keys_with_filter_and_tissue(const KeyTable<Keys>& own);

/// A SAM set-up's typed values: its own keys, and its `filter` and `tissue` groups.
template <class Keys>
[[nodiscard]] Keys read_with_filter_and_tissue(const KeyTable<Keys>& own, const CaseValues& v);

/// Block materials 0 = skin, 1 = adipose, 2 = muscle, with the muscle Poisson override.
[[nodiscard]] std::vector<material::Material> tissue_materials(const TissueKeys& k,
                                                               material::Material skin);

/// Layers skin (material 0), adipose (1), muscle (2), top first; the muscle's elements at
/// least `muscle_element_mm` thick (0: as graded from the skin down).
[[nodiscard]] std::vector<mesh::TissueLayer>
tissue_layers(double skin_mm, double adipose_mm, double muscle_mm, double muscle_element_mm = 0.0);

/// Refuses a coarse_size_mm below mesh_size_mm (material::InvalidParameter).
void check_mesh_sizes(double mesh_size_mm, double coarse_size_mm);

/// A flat-faced cylinder of `radius_mm` looking down (-z), its face centre at height `face_z_mm`
/// on the axis, the face's edge rounded by `edge_mm`, the value of `edge_key` (refused above
/// the radius).
[[nodiscard]] solver::Shape flat_face(double edge_mm, const std::string& edge_key, double radius_mm,
                                      double face_z_mm);

/// Indices of the elements of `blocks` whose centroid lies farther than `radius_mm` from the z
/// axis (the impact axis), in the solver's element order.
[[nodiscard]] std::vector<std::size_t>
elements_beyond_radius(const mesh::Mesh& m, double radius_mm,
                       const std::vector<std::string>& blocks);

/// Indices of the elements with a node in `set` (element order of the solver: blocks in order).
[[nodiscard]] std::vector<std::size_t>
elements_touching(const mesh::Mesh& m, const std::string& set, const std::string& block = {});

/// The force filter keys' values.
struct ForceFilterKeys {
  double force_cutoff_hz = 0.0;
  long force_filter_order = 0; ///< even
};
/// force_cutoff_hz and force_filter_order (the source's 4000 Hz, 4 poles).
[[nodiscard]] const KeyTable<ForceFilterKeys>& force_filter_keys();

/// Refuses (material::InvalidParameter) an odd force_filter_order, or a force_cutoff_hz the
/// history (history_interval_ms) samples too slowly to filter.
void check_force_filter(const ForceFilterKeys& filter, double history_interval_ms);

/// Force from an impactor's velocity record, mass x acceleration (central differences on the
/// history rows resampled to their mean interval), low-passed by a zero-phase Butterworth
/// filter of `order` poles in effect (even: order/2 forward, order/2 backward) with its -3 dB
/// point at `cutoff_hz`. Returns
/// the unfiltered and the filtered force on the uniform times, N. `velocity_m_s` is along the
/// direction of travel; the force is positive when it brakes the impactor.
struct FilteredForce {
  std::vector<double> times_ms;
  std::vector<double> raw_N;
  std::vector<double> filtered_N;
};
/// `values` on uniform times at the mean interval of `times_ms` (linear interpolation) and the
/// same low-passed as for impactor_force; a contact-force record's `raw_N` is the resampled
/// record.
[[nodiscard]] FilteredForce low_pass(const std::vector<double>& times_ms,
                                     const std::vector<double>& values, int order,
                                     double cutoff_hz);
/// What came before a force record's first sample: `unknown` (the filter extends the record by
/// its odd reflection, as filtfilt does) or `free_flight` (an impactor that touches at the
/// first sample: no force before it, so the difference there is central with the velocity
/// constant before, and the filter runs over zeros before the record — otherwise the contact's
/// first-interval slap, reflected about itself, survives the low pass as a peak at t = 0).
enum class RecordStart { unknown, free_flight };

[[nodiscard]] FilteredForce impactor_force(const std::vector<double>& times_ms,
                                           const std::vector<double>& velocity_m_s, double mass_g,
                                           int order, double cutoff_hz,
                                           RecordStart start = RecordStart::unknown);

/// The table `name` with time_ms, `raw_column` and filtered_N.
[[nodiscard]] SeriesTable force_table(const std::string& name, const std::string& raw_column,
                                      const FilteredForce& f);

template <class Keys> std::vector<CaseKey> keys_with_filter_and_tissue(const KeyTable<Keys>& own) {
  std::vector<CaseKey> keys = own.keys();
  for (const std::vector<CaseKey>& group : {force_filter_keys().keys(), tissue_keys().keys()}) {
    keys.insert(keys.end(), group.begin(), group.end());
  }
  return keys;
}

template <class Keys>
Keys read_with_filter_and_tissue(const KeyTable<Keys>& own, const CaseValues& v) {
  Keys k = own.read(v);
  k.filter = force_filter_keys().read(v);
  k.tissue = tissue_keys().read(v);
  return k;
}

} // namespace dermadyn::setups::sam
