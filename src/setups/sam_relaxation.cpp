/// sam-relaxation — the source's sub-system relaxation test (reference data
/// `sub_system.relaxation_test`): a skin-adipose-muscle block (2.3 / 4.61 / 13.56 mm) filling
/// an acrylic tube of 38.1 mm inner radius, resting on the tube's floor (held vertically, free
/// in plane), indented at the centre by a 7.625 mm radius rigid indenter driven by the actuator
/// (its 780 g do not enter: the motion is prescribed) to `compression` of the block's thickness
/// at `strain_rate_per_s` (the indenter speed over the thickness), then held for hold_ms. Quarter
/// model, symmetry on x = 0 and y = 0, skin surface at z = 0.
/// History: indenter force (x4), indenter displacement, compression, tube wall force (x4).
/// `indenter_force.csv`: the contact force and the same low-passed (zero-phase Butterworth,
/// force_filter_order poles, -3 dB at force_cutoff_hz). Summary (filtered force of the intact
/// block, i.e. the record before any skin erosion, filtered alone, less its last 1 / cutoff
/// where the filter's end holds the eroding element's spike): peak_force_N,
/// peak_time_ms, compression_at_peak, skin_failed and skin_failure_time_ms, end_force_N and
/// relaxed_fraction (1 - end / peak force; NaN unless the hold ran to its end intact),
/// ramp_time_ms; peak_contact_force_N unfiltered.
///
///   dermadyn new sam-relaxation > relax.yaml && dermadyn run relax.yaml --out relax

#include "setups/sam_relaxation.hpp"

#include "setups/probe_row.hpp"
#include "setups/sam.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace dermadyn::setups {
namespace {

using tensor::Vec3;

/// The set-up's case values (key_table() declares each key: unit, range, meaning).
struct Keys {
  double tube_radius_mm = 0.0;
  double skin_thickness_mm = 0.0;
  double adipose_thickness_mm = 0.0;
  double muscle_thickness_mm = 0.0;
  std::string indenter; ///< flat | hemispherical
  double indenter_radius_mm = 0.0;
  double indenter_edge_radius_mm = 0.0;
  double compression = 0.0;
  double strain_rate_per_s = 0.0;
  double hold_ms = 0.0;
  double indenter_friction = 0.0;
  double wall_friction = 0.0;
  double mesh_size_mm = 0.0;
  double coarse_size_mm = 0.0;
  double fine_radius_factor = 0.0;
  sam::ForceFilterKeys filter;
  sam::TissueKeys tissue;
};

const KeyTable<Keys>& key_table() {
  static const KeyTable<Keys> table({
      {{"tube_radius_mm", KeyKind::number, "38.1", "mm", "inner radius of the confining tube", 1.0,
        1000.0},
       &Keys::tube_radius_mm},
      {{"skin_thickness_mm", KeyKind::number, "2.3", "mm", "skin layer", 0.1, 50.0},
       &Keys::skin_thickness_mm},
      {{"adipose_thickness_mm", KeyKind::number, "4.61", "mm", "adipose layer", 0.1, 200.0},
       &Keys::adipose_thickness_mm},
      {{"muscle_thickness_mm", KeyKind::number, "13.56", "mm", "muscle layer", 0.1, 200.0},
       &Keys::muscle_thickness_mm},
      {{"indenter", KeyKind::choice, "flat", "-",
        "flat-faced cylinder with a rounded edge, or hemispherical", 0, 0, "flat|hemispherical"},
       &Keys::indenter},
      {{"indenter_radius_mm", KeyKind::number, "7.625", "mm", "indenter radius", 0.1, 500.0},
       &Keys::indenter_radius_mm},
      {{"indenter_edge_radius_mm", KeyKind::number, "2", "mm",
        "flat indenter: rounding of the face's edge (not published; at 0.5 mm the model's skin "
        "tears at the edge before the peak, which the test did not report)",
        0.0, 500.0},
       &Keys::indenter_edge_radius_mm},
      {{"compression", KeyKind::number, "0.66", "-",
        "indenter travel as a fraction of the block's thickness (the source's modelled sample: "
        "0.66; its test series 0.5 +- 0.1)",
        0.01, 0.9},
       &Keys::compression},
      {{"strain_rate_per_s", KeyKind::number, "200", "1/s",
        "indenter speed over the block's thickness (source about 200 /s)", 1e-3, 1e5},
       &Keys::strain_rate_per_s},
      {{"hold_ms", KeyKind::number, "5", "ms", "hold after the ramp", 0.0, 1e6}, &Keys::hold_ms},
      {{"indenter_friction", KeyKind::number, "0.1", "-", "skin-indenter Coulomb friction", 0.0,
        10.0},
       &Keys::indenter_friction},
      {{"wall_friction", KeyKind::number, "0.1", "-", "tissue-tube Coulomb friction", 0.0, 10.0},
       &Keys::wall_friction},
      {{"mesh_size_mm", KeyKind::number, "1", "mm",
        "element size under and around the indenter (at least 2 through the skin)", 0.05, 20.0},
       &Keys::mesh_size_mm},
      {{"coarse_size_mm", KeyKind::number, "2", "mm",
        "element size at the tube wall and towards the base", 0.05, 100.0},
       &Keys::coarse_size_mm},
      {{"fine_radius_factor", KeyKind::number, "2.5", "-",
        "radius of the fine region in indenter radii", 0.5, 100.0},
       &Keys::fine_radius_factor},
  });
  return table;
}

/// A history row: indenter force (x4), travel, compression, tube wall force (x4), skin erosions.
struct Row {
  double indenter_force_N, indenter_displacement_mm, compression, wall_force_N,
      skin_eroded_elements;
};

const RowLayout<Row>& layout() {
  static const RowLayout<Row> columns({{"indenter_force_N", &Row::indenter_force_N},
                                       {"indenter_displacement_mm", &Row::indenter_displacement_mm},
                                       {"compression", &Row::compression},
                                       {"wall_force_N", &Row::wall_force_N},
                                       {"skin_eroded_elements", &Row::skin_eroded_elements}});
  return columns;
}

/// The indenter (hemispherical or flat, driven down by `travel` then held) and the tube, with
/// their contacts on the top and the outer surface.
void add_indenter_and_tube(SetupRun& run, const Keys& k, double a, double R, double total,
                           std::vector<std::pair<double, double>> travel) {
  solver::RigidBody indenter;
  indenter.name = "indenter";
  if (k.indenter == "hemispherical") {
    indenter.shape = solver::Sphere{Vec3(0, 0, a), a};
  } else {
    indenter.shape = sam::flat_face(k.indenter_edge_radius_mm, "indenter_edge_radius_mm", a, 0.0);
  }
  indenter.fixed_dofs = {true, true, false};
  indenter.motions.push_back(
      {solver::RigidBody::Motion::Kind::displacement, 2, solver::Curve(std::move(travel))});
  solver::RigidBody tube;
  tube.name = "tube";
  tube.shape = solver::Tube{Vec3(0, 0, -total), Vec3(0, 0, 1), R};
  run.model.bodies = {indenter, tube};
  solver::Contact on_indenter;
  on_indenter.node_set = "top";
  on_indenter.body = 0;
  on_indenter.static_friction = on_indenter.dynamic_friction = k.indenter_friction;
  solver::Contact on_wall;
  on_wall.node_set = "outer";
  on_wall.body = 1;
  on_wall.static_friction = on_wall.dynamic_friction = k.wall_friction;
  run.model.contacts = {on_indenter, on_wall};
}

/// The indenter force low-passed like the impact force (zero-phase Butterworth): the penalty
/// contact's force rings at the element frequencies.
struct IndenterForce {
  int order;
  double cutoff;
  sam::FilteredForce operator()(const std::vector<double>& times,
                                const std::vector<Row>& rows) const {
    std::vector<double> f;
    for (const Row& r : rows) {
      f.push_back(r.indenter_force_N);
    }
    return sam::low_pass(times, f, order, cutoff);
  }
};

/// The ramp and hold the indenter follows.
struct Loading {
  double ramp_ms;
  double end_ms;
  double compression;
};

/// The tissue's peak is that of the intact block: the record up to the last row before the
/// first skin erosion, filtered alone (an erosion's force spike would otherwise be smeared into
/// the filtered peak, or be the peak).
SummaryEntries relaxation_summary(const std::vector<double>& times, const std::vector<Row>& rows,
                                  const IndenterForce& force, const Loading& load) {
  const double cutoff = force.cutoff;
  const double ramp = load.ramp_ms;
  const double end = load.end_ms;
  std::size_t intact = rows.size();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].skin_eroded_elements > 0.0) {
      intact = i;
      break;
    }
  }
  const bool skin_failed = intact < rows.size();
  const std::vector<double> before(times.begin(), times.begin() + std::ptrdiff_t(intact));
  const std::vector<Row> rows_before(rows.begin(), rows.begin() + std::ptrdiff_t(intact));
  const sam::FilteredForce f =
      before.size() >= 2 ? force(before, rows_before) : sam::FilteredForce{};
  // A zero-phase filter keeps a record's last values: a record cut at an erosion ends on the
  // eroding element's spike, so its last filter period (1 / cutoff) is not searched.
  const double inf = std::numeric_limits<double>::infinity();
  const double searched_to =
      !skin_failed ? inf : (intact > 0 ? times[intact - 1] - 1.0e3 / cutoff : -inf);
  double peak = 0.0;
  double peak_time = NAN;
  for (std::size_t i = 0; i < f.filtered_N.size() && f.times_ms[i] <= searched_to; ++i) {
    if (f.filtered_N[i] > peak) {
      peak = f.filtered_N[i];
      peak_time = f.times_ms[i];
    }
  }
  const double peak_compression =
      std::isnan(peak_time) ? NAN : std::min(peak_time / ramp, 1.0) * load.compression;
  double peak_raw = 0.0;
  for (std::size_t i = 0; i < rows_before.size() && times[i] <= searched_to; ++i) {
    peak_raw = std::max(peak_raw, rows_before[i].indenter_force_N);
  }
  const bool held_to_end = !skin_failed && !times.empty() && times.back() >= end - 1e-9;
  const double end_force = held_to_end ? f.filtered_N.back() : NAN;
  return SummaryEntries{{"peak_force_N", peak},
                        {"peak_contact_force_N", peak_raw},
                        {"peak_time_ms", peak_time},
                        {"compression_at_peak", peak_compression},
                        {"skin_failed", skin_failed ? 1.0 : 0.0},
                        {"skin_failure_time_ms", skin_failed ? times[intact] : NAN},
                        {"end_force_N", end_force},
                        {"relaxed_fraction", peak > 0.0 ? 1.0 - end_force / peak : NAN},
                        {"ramp_time_ms", ramp}};
}

SetupRun build(const CaseValues& v, material::Material skin) {
  const Keys k = sam::read_with_filter_and_tissue(key_table(), v);
  const double R = k.tube_radius_mm;
  const double a = k.indenter_radius_mm;
  const double total = k.skin_thickness_mm + k.adipose_thickness_mm + k.muscle_thickness_mm;
  const double L = k.mesh_size_mm;
  const double fine_radius = std::min(k.fine_radius_factor * a, R); // all fine at most
  sam::check_mesh_sizes(L, k.coarse_size_mm);
  sam::check_force_filter(k.filter, common_keys(v).history_interval_ms);
  SetupRun run;
  run.model.mesh = mesh::layered_cylinder(
      {R,
       fine_radius,
       L,
       k.coarse_size_mm,
       sam::tissue_layers(k.skin_thickness_mm, k.adipose_thickness_mm, k.muscle_thickness_mm),
       2,
       {}});
  run.model.materials = sam::tissue_materials(k.tissue, std::move(skin));
  run.model.fixed = {{"symmetry_x", {true, false, false}},
                     {"symmetry_y", {false, true, false}},
                     {"bottom", {false, false, true}}};

  // Indenter: down to compression x thickness at rate x thickness, then held.
  const double depth = k.compression * total;
  const double speed = k.strain_rate_per_s * 1.0e-3 * total; // mm/ms
  const double ramp = depth / speed;
  const double end = ramp + k.hold_ms;
  std::vector<std::pair<double, double>> travel{{0.0, 0.0}, {ramp, -depth}};
  if (end > ramp) {
    travel.emplace_back(end, -depth);
  }
  add_indenter_and_tube(run, k, a, R, total, std::move(travel));
  apply_common_keys(v, run.model);
  run.model.controls.end_time_ms = end;

  run.probe = layout().probe([total](const solver::ExplicitSolver&, const solver::HistoryRow& row) {
    const double travel = -row.bodies[0].displacement_mm(2);
    return Row{4.0 * row.contact_force_N[0](2), travel, travel / total,
               4.0 * row.contact_force_N[1].head<2>().norm(),
               double(row.eroded_elements)}; // only the skin law erodes
  });
  const IndenterForce force{static_cast<int>(k.filter.force_filter_order),
                            k.filter.force_cutoff_hz};
  run.tables = [=](const std::vector<double>& times, const std::vector<std::vector<double>>& rows) {
    return std::vector<SeriesTable>{
        sam::force_table("indenter_force", "contact_N", force(times, layout().rows(rows)))};
  };
  const Loading load{ramp, end, k.compression};
  run.summary = [=](const std::vector<double>& times,
                    const std::vector<std::vector<double>>& rows) {
    return relaxation_summary(times, layout().rows(rows), force, load);
  };
  return run;
}

} // namespace

Setup sam_relaxation_setup() {
  std::vector<CaseKey> keys = sam::keys_with_filter_and_tissue(key_table());
  return {"sam-relaxation",
          "ramp-hold indentation of a skin-adipose-muscle block in a rigid tube (ch. 7)",
          "source ch. 7 relaxation test (peak force of the order of 500 N)",
          std::move(keys),
          build,
          // The viscous form let an adipose element invert in the hold at 66 % travel; the
          // stiffness form runs the hold with hourglass energy 4.7 % of the internal.
          {{"hourglass_form", "stiffness"}}};
}

} // namespace dermadyn::setups
