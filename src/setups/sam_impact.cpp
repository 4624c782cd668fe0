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

#include "setups/sam.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace dermadyn::setups {
namespace {

using tensor::Vec3;

/// The region's value unless the key overrides it (> 0).
double region_or(const CaseValues& v, const std::string& key, double region_value) {
  return v.number(key) > 0.0 ? v.number(key) : region_value;
}

/// The impactor just touching the skin at its centre, moving down.
solver::RigidBody impactor(const CaseValues& v, double skin_top_z) {
  const double radius = v.number("impactor_radius_mm");
  solver::RigidBody b;
  b.name = "impactor";
  const Vec3 down(0, 0, -1);
  if (v.text("impactor") == "sphere") {
    b.shape = solver::Sphere{Vec3(0, 0, skin_top_z + radius), radius};
  } else {
    b.shape = sam::flat_face(v, "impactor_edge_radius_mm", radius, skin_top_z);
  }
  b.mass_g = 0.25 * v.number("impactor_mass_g"); // quarter model
  b.initial_velocity_mm_per_ms = v.number("velocity_m_s") * down;
  b.fixed_dofs = {true, true, false};
  return b;
}

/// far_field_one_point's blocks (none: no block), each one of the model's.
std::vector<std::string> far_field_blocks(const CaseValues& v, const mesh::Mesh& mesh) {
  const std::string& list = v.text("far_field_one_point");
  if (list == "none") {
    return {};
  }
  std::vector<std::string> names = split_names(list);
  check_block_names(mesh, "far_field_one_point", names, "none");
  return names;
}

/// The keys that must agree: a thickness size of 0 or at least 0.05 mm, an impactor inside the
/// model, a dome wider than the model.
void check_keys(const CaseValues& v, double a, double R) {
  const double thickness_size = v.number("thickness_size_mm");
  if (thickness_size != 0.0 && !(thickness_size >= 0.05)) {
    throw material::InvalidParameter("thickness_size_mm", "0 (mesh_size_mm) or at least 0.05 mm",
                                     fmt::format("{} mm", thickness_size));
  }
  if (!(a < R)) { // the impactor must meet skin inside the model, away from its held edge
    throw material::InvalidParameter("impactor_radius_mm",
                                     fmt::format("less than the model radius {} mm", R),
                                     fmt::format("{} mm", a));
  }
  const double dome = v.number("dome_radius_mm");
  if (dome > 0.0 && !(dome > R)) {
    throw material::InvalidParameter("dome_radius_mm",
                                     fmt::format("0 (flat) or more than the model radius {} mm", R),
                                     fmt::format("{} mm", dome));
  }
}

/// Symmetry, base and edge supports, the impactor with its contact on every skin node, the
/// common keys, the one-point far field and how the run ends.
void add_conditions(SetupRun& run, const CaseValues& v, const sam::BodyRegion& region,
                    double fine_radius) {
  run.model.fixed = {{"symmetry_x", {true, false, false}}, {"symmetry_y", {false, true, false}}};
  if (sam::base_held(v.text("base"), region)) {
    run.model.fixed.push_back({"bottom", {false, false, true}});
  }
  if (v.text("edge") == "fixed") {
    run.model.fixed.push_back({"outer", {true, true, true}});
  }
  run.model.bodies.push_back(impactor(v, 0.0));
  solver::Contact c;
  c.node_set = "skin_nodes"; // every skin node: those bared by erosion keep contacting
  c.body = 0;
  c.static_friction = v.number("friction");
  c.dynamic_friction = v.number("friction");
  run.model.contacts.push_back(c);
  apply_common_keys(v, run.model);
  run.model.controls.end_time_ms = v.number("end_time_ms");
  run.model.controls.one_point_elements =
      sam::elements_beyond_radius(run.model.mesh, fine_radius, far_field_blocks(v, run.model.mesh));
  const std::string end = v.text("end");
  if (end != "end-time") {
    run.model.controls.end_at_body = {0, end == "impactor-stops"
                                             ? solver::Controls::BodyEnd::When::stops
                                             : solver::Controls::BodyEnd::When::leaves};
  }
}

/// The history columns: impactor force (x4), travel and velocity, skin centre and deepest
/// displacement, the largest stretch at the model's edge (skin, all layers), erosions, damage.
Probe probe_of(const mesh::Mesh& m) {
  Probe probe;
  const std::vector<int> top = m.node_set("top").nodes;
  const int centre = m.node_set("centre_top").nodes.front();
  const std::vector<std::size_t> skin_edge = sam::elements_touching(m, "outer", "skin");
  const std::vector<std::size_t> edge = sam::elements_touching(m, "outer");
  probe.columns = {"impactor_force_N",
                   "impactor_displacement_mm",
                   "impactor_velocity_m_s",
                   "skin_centre_displacement_mm",
                   "max_skin_displacement_mm",
                   "skin_edge_max_stretch",
                   "edge_max_stretch_all_layers",
                   "eroded_elements",
                   "max_damage"};
  probe.values = [=](const solver::ExplicitSolver& s, const solver::HistoryRow& row) {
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
    return std::vector<double>{4.0 * row.contact_force_N[0](2), // quarter model; skin pushes up
                               -row.bodies[0].displacement_mm(2),
                               -row.bodies[0].velocity_mm_per_ms(2),
                               -u[static_cast<std::size_t>(centre)](2),
                               deepest,
                               largest(skin_edge),
                               largest(edge),
                               double(row.eroded_elements),
                               row.max_damage};
  };
  return probe;
}

/// The summary from the history rows (probe_of's columns) and the filtered impactor force.
SummaryEntries impact_summary(const std::vector<double>& times,
                              const std::vector<std::vector<double>>& rows,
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
    const auto& r = rows[i];
    if (std::isnan(failure_time) && r[7] > 0.0) {
      failure_time = times[i];
    }
    if (std::isnan(stop_time) && i > 0 && r[2] <= 0.0) {
      stop_time = times[i];
    }
    peak_contact = std::max(peak_contact, r[0]);
    max_travel = std::max(max_travel, r[1]);
    deepest = std::max(deepest, r[4]);
    skin_edge_stretch = std::max(skin_edge_stretch, r[5]);
    edge_stretch = std::max(edge_stretch, r[6]);
    max_damage = std::max(max_damage, r[8]);
  }
  const double rebound = rows.empty() ? NAN : -rows.back()[2];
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

SetupRun build(const CaseValues& v, material::Material skin) {
  const sam::BodyRegion& region = sam::body_region(v.text("region"));
  const double t_skin = region_or(v, "skin_thickness_mm", region.skin_mm);
  const double t_adipose = region_or(v, "adipose_thickness_mm", region.adipose_mm);
  const double t_muscle = region_or(v, "muscle_thickness_mm", region.muscle_mm);
  const double R = region_or(v, "model_radius_mm", region.model_radius_mm);
  const double a = v.number("impactor_radius_mm");
  const double fine_radius = std::min(v.number("fine_radius_factor") * a, R); // all fine at most
  const double L = v.number("mesh_size_mm");
  sam::check_mesh_sizes(v);
  sam::check_force_filter(v);
  check_keys(v, a, R);
  const double thickness_size = v.number("thickness_size_mm");
  const double dome = v.number("dome_radius_mm");
  mesh::LayeredCylinderSpec spec{
      R,
      fine_radius,
      L,
      v.number("coarse_size_mm"),
      sam::tissue_layers(t_skin, t_adipose, t_muscle, v.number("muscle_element_thickness_mm")),
      static_cast<int>(v.integer("skin_elements")),
      thickness_size,
      {}};
  if (dome > 0.0) {
    spec.z_shift = [dome](double x, double y) {
      return std::sqrt(dome * dome - (x * x + y * y)) - dome; // a spherical cap, top at z = 0
    };
  }
  SetupRun run;
  run.model.mesh = mesh::layered_cylinder(spec);
  run.model.materials = sam::tissue_materials(v, std::move(skin));
  add_conditions(run, v, region, fine_radius);
  const mesh::Mesh& m = run.model.mesh;
  run.probe = probe_of(m);
  const double mass = v.number("impactor_mass_g");
  const auto order = static_cast<int>(v.integer("force_filter_order"));
  const double cutoff = v.number("force_cutoff_hz");
  const auto force = [=](const std::vector<double>& times,
                         const std::vector<std::vector<double>>& rows) {
    std::vector<double> velocity;
    for (const auto& r : rows) {
      velocity.push_back(r[2]);
    }
    // The impactor touches the skin at t = 0 and flew freely before.
    return sam::impactor_force(times, velocity, mass, order, cutoff, sam::RecordStart::free_flight);
  };
  run.tables = [=](const std::vector<double>& times, const std::vector<std::vector<double>>& rows) {
    return std::vector<SeriesTable>{
        sam::force_table("impactor_force", "mass_acceleration_N", force(times, rows))};
  };
  run.summary = [=](const std::vector<double>& times,
                    const std::vector<std::vector<double>>& rows) {
    return impact_summary(times, rows, force(times, rows));
  };
  return run;
}

} // namespace

Setup sam_impact_setup() {
  std::vector<CaseKey> keys{
      {"region", KeyKind::choice, "pectoralis-major", "-",
       "body region of table 14 (thicknesses, model radius, base)", 0, 0, sam::region_choices()},
      {"skin_thickness_mm", KeyKind::number, "0", "mm", "skin thickness (0: the region's)", 0.0,
       50.0},
      {"adipose_thickness_mm", KeyKind::number, "0", "mm", "adipose thickness (0: the region's)",
       0.0, 200.0},
      {"muscle_thickness_mm", KeyKind::number, "0", "mm", "muscle thickness (0: the region's)", 0.0,
       200.0},
      {"model_radius_mm", KeyKind::number, "0", "mm",
       "radius of the tissue cylinder (0: the region's, 60 or 125)", 0.0, 2000.0},
      {"base", KeyKind::choice, "region", "-",
       "base support: the region's (PM, EO held vertically; RA free), held vertically, or free", 0,
       0, "region|held|free"},
      {"edge", KeyKind::choice, "free", "-", "model edge free or held in every direction", 0, 0,
       "free|fixed"},
      {"dome_radius_mm", KeyKind::number, "0", "mm",
       "radius of a domed (spherical) body surface (0: flat)", 0.0, 1e5},
      {"impactor", KeyKind::choice, "cylinder", "-",
       "rigid sphere, or flat-faced cylinder with a rounded edge", 0, 0, "cylinder|sphere"},
      {"impactor_radius_mm", KeyKind::number, "20", "mm",
       "impactor radius (validation: 40 mm diameter; study: 8.636 mm)", 0.1, 500.0},
      {"impactor_edge_radius_mm", KeyKind::number, "1", "mm",
       "cylinder: rounding of the face's edge", 0.0, 500.0},
      {"impactor_mass_g", KeyKind::number, "40", "g", "impactor mass", 1e-3, 1e6},
      {"velocity_m_s", KeyKind::number, "11", "m/s", "impact velocity", 1e-3, 1e4},
      {"friction", KeyKind::number, "0.1", "-", "skin-impactor Coulomb friction", 0.0, 10.0},
      {"mesh_size_mm", KeyKind::number, "1.5", "mm",
       "element size under and around the impactor (at least 2 through the skin)", 0.05, 20.0},
      {"coarse_size_mm", KeyKind::number, "4", "mm",
       "element size at the model edge and towards the base", 0.05, 100.0},
      {"thickness_size_mm", KeyKind::number, "0.75", "mm",
       "element thickness through the skin and at the top of the adipose, growing downwards "
       "from there (0: mesh_size_mm)",
       0.0, 20.0},
      {"muscle_element_thickness_mm", KeyKind::number, "3", "mm",
       "least element thickness in the muscle (0: as graded from the adipose): thicker muscle "
       "elements raise the stable step, which the nearly incompressible muscle sets",
       0.0, 100.0},
      {"far_field_one_point", KeyKind::text, "adipose,muscle", "-",
       "blocks whose elements outside the fine region (the graded ring) are one-point whatever "
       "element_formulation says, comma-separated (none, or block names)"},
      {"skin_elements", KeyKind::integer, "2", "-", "least number of elements through the skin", 1,
       64},
      {"fine_radius_factor", KeyKind::number, "2.5", "-",
       "radius of the fine region in impactor radii", 0.5, 100.0},
      {"end", KeyKind::choice, "impactor-stops", "-",
       "end when the impactor stops (source), when it leaves the skin, or at end_time_ms (a "
       "skin erosion ends the run in every case with end_at_first_erosion)",
       0, 0, "impactor-stops|impactor-leaves|end-time"},
      {"end_time_ms", KeyKind::number, "20", "ms", "latest end of the run", 1e-6, 1e6}};
  for (const CaseKey& k : sam::force_filter_keys()) {
    keys.push_back(k);
  }
  for (const CaseKey& k : sam::tissue_keys()) {
    keys.push_back(k);
  }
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
