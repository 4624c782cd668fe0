/// sam-impact — a rigid impactor (sphere, or flat cylinder with a rounded edge) on a body
/// region of the reference data (`sub_system`, table 14): skin over adipose over muscle, tied,
/// as a quarter cylinder with symmetry on x = 0 and y = 0, the skin surface at z = 0 (domed
/// with dome_radius_mm > 0), the impactor coming down from +z. Base held vertically and free
/// in plane (pectoralis major, external oblique: muscle on bone) or free (rectus abdominis:
/// organs below); edge free, or held with edge = fixed.
/// The run ends at the first skin erosion (open skin injury), or as `end` says: when the
/// impactor has stopped (its velocity through zero, the source's criterion), when it has left
/// the skin after the rebound, or at end_time_ms.
/// History: impactor force (contact, x4), displacement and velocity, skin surface centre
/// displacement, deepest skin displacement, max principal stretch at the skin's and at all
/// layers' edge, skin max damage. `impactor_force.csv`: time, mass x acceleration and the same
/// low-passed (Butterworth, force_filter_order poles, zero phase, -3 dB at force_cutoff_hz).
/// Summary: failed, failure_time_ms, max_damage, max_skin_displacement_mm, edge_max_stretch,
/// edge_max_stretch_all_layers, impactor_rebound_m_s, peak_force_N (filtered mass x
/// acceleration), peak_contact_force_N, max_impactor_displacement_mm, impactor_stop_time_ms.
///
///   dermadyn new sam-impact region=rectus-abdominis velocity_m_s=5 > ra.yaml
///   dermadyn run ra.yaml --out ra

#include "setups/sam_impact.hpp"

#include "setups/probe_row.hpp"
#include "setups/sam.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace dermadyn::setups {
namespace {

using tensor::Vec3;

/// The set-up's case values (key_table() declares each key: unit, range, meaning).
struct Keys {
  std::string region; ///< pectoralis-major | external-oblique | rectus-abdominis
  double skin_thickness_mm = 0.0;
  double adipose_thickness_mm = 0.0;
  double muscle_thickness_mm = 0.0;
  double model_radius_mm = 0.0;
  std::string base; ///< region | held | free
  std::string edge; ///< free | fixed
  double dome_radius_mm = 0.0;
  std::string impactor; ///< cylinder | sphere
  double impactor_radius_mm = 0.0;
  double impactor_edge_radius_mm = 0.0;
  double impactor_mass_g = 0.0;
  double velocity_m_s = 0.0;
  double friction = 0.0;
  double mesh_size_mm = 0.0;
  double coarse_size_mm = 0.0;
  double thickness_size_mm = 0.0;
  double muscle_element_thickness_mm = 0.0;
  std::string far_field_one_point; ///< none, or block names separated by commas
  long skin_elements = 0;
  double fine_radius_factor = 0.0;
  std::string end; ///< impactor-stops | impactor-leaves | end-time
  double end_time_ms = 0.0;
  sam::ForceFilterKeys filter;
  sam::TissueKeys tissue;
};

const KeyTable<Keys>& key_table() {
  static const KeyTable<Keys> table({
      {{"region", KeyKind::choice, "pectoralis-major", "-",
        "body region of table 14 (thicknesses, model radius, base)", 0, 0, sam::region_choices()},
       &Keys::region},
      {{"skin_thickness_mm", KeyKind::number, "0", "mm", "skin thickness (0: the region's)", 0.0,
        50.0},
       &Keys::skin_thickness_mm},
      {{"adipose_thickness_mm", KeyKind::number, "0", "mm", "adipose thickness (0: the region's)",
        0.0, 200.0},
       &Keys::adipose_thickness_mm},
      {{"muscle_thickness_mm", KeyKind::number, "0", "mm", "muscle thickness (0: the region's)",
        0.0, 200.0},
       &Keys::muscle_thickness_mm},
      {{"model_radius_mm", KeyKind::number, "0", "mm",
        "radius of the tissue cylinder (0: the region's, 60 or 125)", 0.0, 2000.0},
       &Keys::model_radius_mm},
      {{"base", KeyKind::choice, "region", "-",
        "base support: the region's (PM, EO held vertically; RA free), held vertically, or free", 0,
        0, "region|held|free"},
       &Keys::base},
      {{"edge", KeyKind::choice, "free", "-", "model edge free or held in every direction", 0, 0,
        "free|fixed"},
       &Keys::edge},
      {{"dome_radius_mm", KeyKind::number, "0", "mm",
        "radius of a domed (spherical) body surface (0: flat)", 0.0, 1e5},
       &Keys::dome_radius_mm},
      {{"impactor", KeyKind::choice, "cylinder", "-",
        "rigid sphere, or flat-faced cylinder with a rounded edge", 0, 0, "cylinder|sphere"},
       &Keys::impactor},
      {{"impactor_radius_mm", KeyKind::number, "20", "mm",
        "impactor radius (validation: 40 mm diameter; study: 8.636 mm)", 0.1, 500.0},
       &Keys::impactor_radius_mm},
      {{"impactor_edge_radius_mm", KeyKind::number, "1", "mm",
        "cylinder: rounding of the face's edge", 0.0, 500.0},
       &Keys::impactor_edge_radius_mm},
      {{"impactor_mass_g", KeyKind::number, "40", "g", "impactor mass", 1e-3, 1e6},
       &Keys::impactor_mass_g},
      {{"velocity_m_s", KeyKind::number, "11", "m/s", "impact velocity", 1e-3, 1e4},
       &Keys::velocity_m_s},
      {{"friction", KeyKind::number, "0.1", "-", "skin-impactor Coulomb friction", 0.0, 10.0},
       &Keys::friction},
      {{"mesh_size_mm", KeyKind::number, "1.5", "mm",
        "element size under and around the impactor (at least 2 through the skin)", 0.05, 20.0},
       &Keys::mesh_size_mm},
      {{"coarse_size_mm", KeyKind::number, "4", "mm",
        "element size at the model edge and towards the base", 0.05, 100.0},
       &Keys::coarse_size_mm},
      {{"thickness_size_mm", KeyKind::number, "0.75", "mm",
        "element thickness through the skin and at the top of the adipose, growing downwards "
        "from there (0: mesh_size_mm)",
        0.0, 20.0},
       &Keys::thickness_size_mm},
      {{"muscle_element_thickness_mm", KeyKind::number, "3", "mm",
        "least element thickness in the muscle (0: as graded from the adipose): thicker muscle "
        "elements raise the stable step, which the nearly incompressible muscle sets",
        0.0, 100.0},
       &Keys::muscle_element_thickness_mm},
      {{"far_field_one_point", KeyKind::text, "adipose,muscle", "-",
        "blocks whose elements outside the fine region (the graded ring) are one-point whatever "
        "element_formulation says, comma-separated (none, or block names)"},
       &Keys::far_field_one_point},
      {{"skin_elements", KeyKind::integer, "2", "-", "least number of elements through the skin", 1,
        64},
       &Keys::skin_elements},
      {{"fine_radius_factor", KeyKind::number, "2.5", "-",
        "radius of the fine region in impactor radii", 0.5, 100.0},
       &Keys::fine_radius_factor},
      {{"end", KeyKind::choice, "impactor-stops", "-",
        "end when the impactor stops (source), when it leaves the skin, or at end_time_ms (a "
        "skin erosion ends the run in every case with end_at_first_erosion)",
        0, 0, "impactor-stops|impactor-leaves|end-time"},
       &Keys::end},
      {{"end_time_ms", KeyKind::number, "20", "ms", "latest end of the run", 1e-6, 1e6},
       &Keys::end_time_ms},
  });
  return table;
}

/// The region's value unless the key's `value` overrides it (> 0).
double region_or(double value, double region_value) {
  return value > 0.0 ? value : region_value;
}

/// A history row: impactor force (contact, x4), travel and velocity, skin centre and deepest
/// displacement, the largest stretch at the model's edge (skin, all layers), erosions, damage.
struct Row {
  double impactor_force_N, impactor_displacement_mm, impactor_velocity_m_s,
      skin_centre_displacement_mm, max_skin_displacement_mm, skin_edge_max_stretch,
      edge_max_stretch_all_layers, eroded_elements, max_damage;
};

const RowLayout<Row>& layout() {
  static const RowLayout<Row> columns({
      {"impactor_force_N", &Row::impactor_force_N},
      {"impactor_displacement_mm", &Row::impactor_displacement_mm},
      {"impactor_velocity_m_s", &Row::impactor_velocity_m_s},
      {"skin_centre_displacement_mm", &Row::skin_centre_displacement_mm},
      {"max_skin_displacement_mm", &Row::max_skin_displacement_mm},
      {"skin_edge_max_stretch", &Row::skin_edge_max_stretch},
      {"edge_max_stretch_all_layers", &Row::edge_max_stretch_all_layers},
      {"eroded_elements", &Row::eroded_elements},
      {"max_damage", &Row::max_damage},
  });
  return columns;
}

/// The impactor just touching the skin at its centre, moving down.
solver::RigidBody impactor(const Keys& k, double skin_top_z) {
  const double radius = k.impactor_radius_mm;
  solver::RigidBody b;
  b.name = "impactor";
  const Vec3 down(0, 0, -1);
  if (k.impactor == "sphere") {
    b.shape = solver::Sphere{Vec3(0, 0, skin_top_z + radius), radius};
  } else {
    b.shape =
        sam::flat_face(k.impactor_edge_radius_mm, "impactor_edge_radius_mm", radius, skin_top_z);
  }
  b.mass_g = 0.25 * k.impactor_mass_g; // quarter model
  b.initial_velocity_mm_per_ms = k.velocity_m_s * down;
  b.fixed_dofs = {true, true, false};
  return b;
}

/// far_field_one_point's blocks (none: no block), each one of the model's.
std::vector<std::string> far_field_blocks(const Keys& k, const mesh::Mesh& mesh) {
  const std::string& list = k.far_field_one_point;
  if (list == "none") {
    return {};
  }
  std::vector<std::string> names = split_names(list);
  check_block_names(mesh, "far_field_one_point", names, "none");
  return names;
}

/// The keys that must agree: a thickness size of 0 or at least 0.05 mm, an impactor inside the
/// model, a dome wider than the model.
void check_keys(const Keys& k, double a, double R) {
  const double thickness_size = k.thickness_size_mm;
  if (thickness_size != 0.0 && !(thickness_size >= 0.05)) {
    throw material::InvalidParameter("thickness_size_mm", "0 (mesh_size_mm) or at least 0.05 mm",
                                     fmt::format("{} mm", thickness_size));
  }
  if (!(a < R)) { // the impactor must meet skin inside the model, away from its held edge
    throw material::InvalidParameter("impactor_radius_mm",
                                     fmt::format("less than the model radius {} mm", R),
                                     fmt::format("{} mm", a));
  }
  const double dome = k.dome_radius_mm;
  if (dome > 0.0 && !(dome > R)) {
    throw material::InvalidParameter("dome_radius_mm",
                                     fmt::format("0 (flat) or more than the model radius {} mm", R),
                                     fmt::format("{} mm", dome));
  }
}

/// Symmetry, base and edge supports, the impactor with its contact on every skin node, the
/// common keys, the one-point far field and how the run ends.
void add_conditions(SetupRun& run, const CaseValues& v, const Keys& k,
                    const sam::BodyRegion& region, double fine_radius) {
  run.model.fixed = {{"symmetry_x", {true, false, false}}, {"symmetry_y", {false, true, false}}};
  if (sam::base_held(k.base, region)) {
    run.model.fixed.push_back({"bottom", {false, false, true}});
  }
  if (k.edge == "fixed") {
    run.model.fixed.push_back({"outer", {true, true, true}});
  }
  run.model.bodies.push_back(impactor(k, 0.0));
  solver::Contact c;
  c.node_set = "skin_nodes"; // every skin node: those bared by erosion keep contacting
  c.body = 0;
  c.static_friction = k.friction;
  c.dynamic_friction = k.friction;
  run.model.contacts.push_back(c);
  apply_common_keys(v, run.model);
  run.model.controls.end_time_ms = k.end_time_ms;
  run.model.controls.one_point_elements =
      sam::elements_beyond_radius(run.model.mesh, fine_radius, far_field_blocks(k, run.model.mesh));
  if (k.end != "end-time") {
    run.model.controls.end_at_body = {0, k.end == "impactor-stops"
                                             ? solver::Controls::BodyEnd::When::stops
                                             : solver::Controls::BodyEnd::When::leaves};
  }
}

/// The history rows (Row) of the mesh's skin, centre and edge.
Probe probe_of(const mesh::Mesh& m) {
  const std::vector<int> top = m.node_set("top").nodes;
  const int centre = m.node_set("centre_top").nodes.front();
  const std::vector<std::size_t> skin_edge = sam::elements_touching(m, "outer", "skin");
  const std::vector<std::size_t> edge = sam::elements_touching(m, "outer");
  return layout().probe([=](const solver::ExplicitSolver& s, const solver::HistoryRow& row) {
    const auto& u = s.displacement_mm();
    double deepest = 0.0;
    for (const int n : top) {
      deepest = std::max(deepest, -u[static_cast<std::size_t>(n)](2));
    }
    const auto largest = [&](const std::vector<std::size_t>& elements) {
      double l = 1.0;
      for (const std::size_t e : elements) {
        l = std::max(l, s.max_stretch()[e]);
      }
      return l;
    };
    return Row{4.0 * row.contact_force_N[0](2), // quarter model; skin pushes up
               -row.bodies[0].displacement_mm(2),
               -row.bodies[0].velocity_mm_per_ms(2),
               -u[static_cast<std::size_t>(centre)](2),
               deepest,
               largest(skin_edge),
               largest(edge),
               double(row.eroded_elements),
               row.max_damage};
  });
}

/// The summary from the history rows (probe_of's columns) and the filtered impactor force.
SummaryEntries impact_summary(const std::vector<double>& times, const std::vector<Row>& rows,
                              const sam::FilteredForce& f) {
  double peak_filtered = 0.0;
  double peak_time = NAN;
  for (std::size_t i = 0; i < f.filtered_N.size(); ++i) {
    if (f.filtered_N[i] > peak_filtered) {
      peak_filtered = f.filtered_N[i];
      peak_time = f.times_ms[i];
    }
  }
  double peak_contact = 0.0;
  double deepest = 0.0;
  double skin_edge_stretch = 1.0;
  double edge_stretch = 1.0;
  double max_damage = 0.0;
  double max_travel = 0.0;
  double failure_time = NAN;
  double stop_time = NAN;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    if (std::isnan(failure_time) && r.eroded_elements > 0.0) {
      failure_time = times[i];
    }
    if (std::isnan(stop_time) && i > 0 && r.impactor_velocity_m_s <= 0.0) {
      stop_time = times[i];
    }
    peak_contact = std::max(peak_contact, r.impactor_force_N);
    max_travel = std::max(max_travel, r.impactor_displacement_mm);
    deepest = std::max(deepest, r.max_skin_displacement_mm);
    skin_edge_stretch = std::max(skin_edge_stretch, r.skin_edge_max_stretch);
    edge_stretch = std::max(edge_stretch, r.edge_max_stretch_all_layers);
    max_damage = std::max(max_damage, r.max_damage);
  }
  const double rebound = rows.empty() ? NAN : -rows.back().impactor_velocity_m_s;
  return SummaryEntries{{"failed", std::isnan(failure_time) ? 0.0 : 1.0},
                        {"failure_time_ms", failure_time},
                        {"max_damage", max_damage},
                        {"max_skin_displacement_mm", deepest},
                        {"edge_max_stretch", skin_edge_stretch},
                        {"edge_max_stretch_all_layers", edge_stretch},
                        {"impactor_rebound_m_s", rebound},
                        {"peak_force_N", peak_filtered},
                        {"peak_force_time_ms", peak_time},
                        {"peak_contact_force_N", peak_contact},
                        {"max_impactor_displacement_mm", max_travel},
                        {"impactor_stop_time_ms", stop_time}};
}

/// The layered quarter cylinder of the region (or the keys' thicknesses and radius), fine
/// within `fine_radius`, domed with dome_radius_mm > 0.
mesh::LayeredCylinderSpec mesh_spec(const Keys& k, const sam::BodyRegion& region, double R,
                                    double fine_radius) {
  mesh::LayeredCylinderSpec spec{
      R,
      fine_radius,
      k.mesh_size_mm,
      k.coarse_size_mm,
      sam::tissue_layers(region_or(k.skin_thickness_mm, region.skin_mm),
                         region_or(k.adipose_thickness_mm, region.adipose_mm),
                         region_or(k.muscle_thickness_mm, region.muscle_mm),
                         k.muscle_element_thickness_mm),
      static_cast<int>(k.skin_elements),
      k.thickness_size_mm,
      {}};
  if (const double dome = k.dome_radius_mm; dome > 0.0) {
    spec.z_shift = [dome](double x, double y) {
      return std::sqrt(dome * dome - (x * x + y * y)) - dome; // a spherical cap, top at z = 0
    };
  }
  return spec;
}

SetupRun build(const CaseValues& v, material::Material skin) {
  const Keys k = sam::read_with_filter_and_tissue(key_table(), v);
  const sam::BodyRegion& region = sam::body_region(k.region);
  const double R = region_or(k.model_radius_mm, region.model_radius_mm);
  const double a = k.impactor_radius_mm;
  const double fine_radius = std::min(k.fine_radius_factor * a, R); // all fine at most
  sam::check_mesh_sizes(k.mesh_size_mm, k.coarse_size_mm);
  sam::check_force_filter(k.filter, common_keys(v).history_interval_ms);
  check_keys(k, a, R);
  SetupRun run;
  run.model.mesh = mesh::layered_cylinder(mesh_spec(k, region, R, fine_radius));
  run.model.materials = sam::tissue_materials(k.tissue, std::move(skin));
  add_conditions(run, v, k, region, fine_radius);
  run.probe = probe_of(run.model.mesh);
  const double mass = k.impactor_mass_g;
  const auto order = static_cast<int>(k.filter.force_filter_order);
  const double cutoff = k.filter.force_cutoff_hz;
  const auto force = [=](const std::vector<double>& times, const std::vector<Row>& rows) {
    std::vector<double> velocity;
    for (const Row& r : rows) {
      velocity.push_back(r.impactor_velocity_m_s);
    }
    // The impactor touches the skin at t = 0 and flew freely before.
    return sam::impactor_force(times, velocity, mass, order, cutoff, sam::RecordStart::free_flight);
  };
  run.tables = [=](const std::vector<double>& times, const std::vector<std::vector<double>>& rows) {
    return std::vector<SeriesTable>{sam::force_table("impactor_force", "mass_acceleration_N",
                                                     force(times, layout().rows(rows)))};
  };
  run.summary = [=](const std::vector<double>& times,
                    const std::vector<std::vector<double>>& probe_rows) {
    const std::vector<Row> rows = layout().rows(probe_rows);
    return impact_summary(times, rows, force(times, rows));
  };
  return run;
}

} // namespace

Setup sam_impact_setup() {
  std::vector<CaseKey> keys = sam::keys_with_filter_and_tissue(key_table());
  return {"sam-impact",
          "rigid impactor on a skin-adipose-muscle body region (ch. 7 and 8)",
          "source ch. 7 sub-system impacts (40 g, 40 mm cylinder at 5 and 11 m/s), ch. 8 study",
          std::move(keys),
          build,
          // The study mesh (docs/notes/study-mesh-sensitivity.md): one-point elements with the
          // viscous form under an impactor carried 0.36-0.49 of the internal energy as
          // hourglass energy and gave thresholds up to 1.9x too high (issue 29).
          {{"hourglass_form", "stiffness"}, {"element_formulation", "selective-reduced"}}};
}

} // namespace dermadyn::setups
