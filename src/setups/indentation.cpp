/// indentation — dynamic indentation (DI) of isolated skin clamped over a 50.8 mm hole, hit at
/// the centre by a 12.7 mm hemispherical-tip rigid indenter on a 9 kg impactor at 7 m/s
/// (reference data `dynamic_indentation`). Quarter model, symmetry on x = 0 and y = 0, the skin
/// in z in [0, t] (domed downwards in the curved variant), the indenter coming down from +z.
/// Variants:
///   taut-fixed         the skin disc inside the hole, its rim held in every direction;
///   taut-sandwiched    the clamped square between two rigid plates with the hole (friction
///                      plate_friction), free to slide, pinned at the screw positions;
///   curved-sandwiched  as taut-sandwiched with the skin in the hole initially an elliptical
///                      dome of height dome_height_mm, sagging away from the indenter.
/// Failure force: the largest force up to the frame before the first erosion (the force
/// peaks as the skin tears); failure displacement and depth: at that frame.
/// History: indenter force (x4), force per thickness, centre displacement (bottom surface, from
/// where it started) and depth (below the clamp plane z = 0), the centre's maximum principal
/// strain. Summary: failure_force_N,
/// failure_force_per_thickness_N_mm, failure_displacement_mm (at the frame before the first
/// erosion), failed, failure_time_ms, peak_force_N. Profile `contour.csv`: the bottom surface
/// along y = 0 (radius vs z) at the frame before failure. Validation only: the skin law's
/// parameters come from tension and compression (examples/indentation/validate.sh).
///
///   dermadyn new indentation variant=taut-sandwiched > di.yaml && dermadyn run di.yaml --out di

#include "setups/indentation.hpp"

#include "mesh/planform.hpp"
#include "setups/key_table.hpp"
#include "setups/probe_row.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace dermadyn::setups {
namespace {

using tensor::Vec2;
using tensor::Vec3;

/// The set-up's case values (key_table() declares each key: unit, range, meaning).
struct Keys {
  std::string variant; ///< taut-fixed | taut-sandwiched | curved-sandwiched
  double skin_thickness_mm = 0.0;
  double hole_diameter_mm = 0.0;
  double clamp_width_mm = 0.0;
  double hole_edge_radius_mm = 0.0;
  long screws = 0;
  double screw_offset_mm = 0.0;
  double dome_height_mm = 0.0;
  double indenter_diameter_mm = 0.0;
  double indenter_mass_g = 0.0;
  double velocity_m_s = 0.0;
  double indenter_friction = 0.0;
  double plate_friction = 0.0;
  double poisson_ratio = 0.0; ///< 0: the set's
  double mesh_size_mm = 0.0;
  double end_time_ms = 0.0;
};

const KeyTable<Keys>& key_table() {
  static const KeyTable<Keys> table({
      {{"variant", KeyKind::choice, "taut-sandwiched", "-",
        "edge held at the hole, skin between plates, or domed skin between plates", 0, 0,
        "taut-fixed|taut-sandwiched|curved-sandwiched"},
       &Keys::variant},
      {{"skin_thickness_mm", KeyKind::number, "2.96", "mm", "skin thickness (mean of 18 samples)",
        0.1, 50.0},
       &Keys::skin_thickness_mm},
      {{"hole_diameter_mm", KeyKind::number, "50.8", "mm", "diameter of the clamp plates' hole",
        1.0, 1000.0},
       &Keys::hole_diameter_mm},
      {{"clamp_width_mm", KeyKind::number, "127", "mm", "side of the clamped square sample", 1.0,
        2000.0},
       &Keys::clamp_width_mm},
      {{"hole_edge_radius_mm", KeyKind::number, "1.0", "mm", "rounding of the plates' hole edge",
        0.0, 100.0},
       &Keys::hole_edge_radius_mm},
      {{"screws", KeyKind::integer, "22", "-", "screws around the sample (sandwiched)", 0, 1000},
       &Keys::screws},
      {{"screw_offset_mm", KeyKind::number, "50.8", "mm",
        "half-size of the square the screws sit on", 1.0, 1000.0},
       &Keys::screw_offset_mm},
      {{"dome_height_mm", KeyKind::number, "5.0", "mm",
        "curved-sandwiched: centre height of the elliptical dome (not in the reference data)", 0.0,
        100.0},
       &Keys::dome_height_mm},
      {{"indenter_diameter_mm", KeyKind::number, "12.7", "mm", "hemispherical tip diameter", 0.1,
        500.0},
       &Keys::indenter_diameter_mm},
      {{"indenter_mass_g", KeyKind::number, "9000", "g", "mass of the impactor", 1e-3, 1e7},
       &Keys::indenter_mass_g},
      {{"velocity_m_s", KeyKind::number, "7", "m/s", "impact velocity", 1e-3, 1e4},
       &Keys::velocity_m_s},
      {{"indenter_friction", KeyKind::number, "0.1", "-", "skin-indenter Coulomb friction", 0.0,
        10.0},
       &Keys::indenter_friction},
      {{"plate_friction", KeyKind::number, "1.0", "-", "skin-plate Coulomb friction", 0.0, 10.0},
       &Keys::plate_friction},
      {{"poisson_ratio", KeyKind::number, "0", "-",
        "override the skin set's Poisson ratio (0: keep the set's)", 0.0, 0.49999},
       &Keys::poisson_ratio},
      {{"mesh_size_mm", KeyKind::number, "2.0", "mm",
        "target element size (at least 2 elements through the thickness)", 0.05, 20.0},
       &Keys::mesh_size_mm},
      {{"end_time_ms", KeyKind::number, "8", "ms", "end of the run if nothing erodes", 1e-6, 1e6},
       &Keys::end_time_ms},
  });
  return table;
}

/// A history row: indenter force (x4) and per thickness, centre displacement, indenter
/// displacement and velocity, the centre element's strain, erosions, centre depth.
struct Row {
  double indenter_force_N, force_per_thickness_N_mm, centre_displacement_mm,
      indenter_displacement_mm, indenter_velocity_m_s, centre_max_principal_strain, eroded_elements,
      centre_depth_mm;
};

const RowLayout<Row>& layout() {
  static const RowLayout<Row> columns({
      {"indenter_force_N", &Row::indenter_force_N},
      {"force_per_thickness_N_mm", &Row::force_per_thickness_N_mm},
      {"centre_displacement_mm", &Row::centre_displacement_mm},
      {"indenter_displacement_mm", &Row::indenter_displacement_mm},
      {"indenter_velocity_m_s", &Row::indenter_velocity_m_s},
      {"centre_max_principal_strain", &Row::centre_max_principal_strain},
      {"eroded_elements", &Row::eroded_elements},
      {"centre_depth_mm", &Row::centre_depth_mm},
  });
  return columns;
}

/// Planform points of the screws: n_total equally spaced on the square of half-size `offset`
/// (starting on the x axis), those in the quarter x >= 0, y >= 0.
std::vector<Vec2> screw_positions(double offset, int n_total) {
  std::vector<Vec2> points;
  const double spacing = 8.0 * offset / n_total;
  for (int k = 0; k * spacing < 2.0 * offset - 1e-9; ++k) {
    const double p = k * spacing; // arc length from (offset, 0) along x = offset, then y = offset
    points.push_back(p <= offset ? Vec2(offset, p) : Vec2(2.0 * offset - p, offset));
  }
  return points;
}

solver::RigidBody indenter(const Keys& k, double tip_z) {
  const double radius = 0.5 * k.indenter_diameter_mm;
  solver::RigidBody b;
  b.name = "indenter";
  b.shape = solver::Cylinder{Vec3(0, 0, tip_z), Vec3(0, 0, -1), radius, 60.0, radius};
  b.mass_g = 0.25 * k.indenter_mass_g; // quarter model
  b.initial_velocity_mm_per_ms = Vec3(0, 0, -k.velocity_m_s);
  b.fixed_dofs = {true, true, false};
  return b;
}

solver::Contact contact(const std::string& set, int body, double mu) {
  solver::Contact c;
  c.node_set = set;
  c.body = body;
  c.static_friction = mu;
  c.dynamic_friction = mu;
  return c;
}

/// The keys that must agree: a clamp wider than the hole, screws between hole and edge, a hole
/// edge radius and an indenter smaller than the hole.
void check_geometry(const Keys& k, bool sandwiched, double R, double W, double L) {
  if (sandwiched && !(W > R + L)) {
    throw material::InvalidParameter("clamp_width_mm",
                                     "a clamped square wider than the hole by two elements",
                                     fmt::format("{} mm", 2.0 * W));
  }
  if (sandwiched && !(k.screw_offset_mm > R && k.screw_offset_mm < W)) {
    throw material::InvalidParameter("screw_offset_mm",
                                     "screws between the hole and the sample's edge",
                                     fmt::format("{} mm", k.screw_offset_mm));
  }
  if (sandwiched && !(k.hole_edge_radius_mm < R)) {
    throw material::InvalidParameter("hole_edge_radius_mm",
                                     fmt::format("less than the hole's radius {} mm", R),
                                     fmt::format("{} mm", k.hole_edge_radius_mm));
  }
  if (!(0.5 * k.indenter_diameter_mm < R)) {
    throw material::InvalidParameter("indenter_diameter_mm",
                                     fmt::format("less than the hole's diameter {} mm", 2.0 * R),
                                     fmt::format("{} mm", k.indenter_diameter_mm));
  }
}

/// The sandwiched variants: the two plates with the hole, their contacts, and the screws (every
/// node within 1.5 mm of a screw axis, at least the nearest column, pinned).
void clamp_between_plates(SetupRun& run, const Keys& k, const mesh::Planform& planform, int layers,
                          double t, double R) {
  mesh::Mesh& m = run.model.mesh;
  const double edge = k.hole_edge_radius_mm;
  solver::RigidBody top;
  top.name = "top_plate";
  top.shape = solver::HolePlate{Vec3(0, 0, t), Vec3(0, 0, -1), R, edge};
  solver::RigidBody bottom;
  bottom.name = "bottom_plate";
  bottom.shape = solver::HolePlate{Vec3::Zero(), Vec3(0, 0, 1), R, edge};
  run.model.bodies.push_back(top);
  run.model.bodies.push_back(bottom);
  run.model.contacts.push_back(contact("all", 1, k.plate_friction));
  run.model.contacts.push_back(contact("all", 2, k.plate_friction));
  // Screws: every node within 1.5 mm of a screw axis (at least the nearest column) pinned.
  mesh::NodeSet screws{"screws", {}};
  const auto np = static_cast<int>(planform.points_mm.size());
  for (const Vec2& s : screw_positions(k.screw_offset_mm, static_cast<int>(k.screws))) {
    std::vector<int> points{mesh::nearest_point(planform, s)};
    for (int i = 0; i < np; ++i) {
      if ((planform.points_mm[static_cast<std::size_t>(i)] - s).norm() <= 1.5) {
        points.push_back(i);
      }
    }
    for (int layer = 0; layer <= layers; ++layer) {
      for (const int p : points) {
        screws.nodes.push_back(p + np * layer);
      }
    }
  }
  std::sort(screws.nodes.begin(), screws.nodes.end());
  screws.nodes.erase(std::unique(screws.nodes.begin(), screws.nodes.end()), screws.nodes.end());
  m.node_sets.push_back(std::move(screws));
  run.model.fixed.push_back({"screws", {true, true, true}});
}

/// The history rows (Row) of the mesh's centre.
Probe probe_of(const mesh::Mesh& m, double t) {
  const int centre = m.node_set("centre_bottom").nodes.front();
  const double z_centre = m.coordinates_mm[static_cast<std::size_t>(centre)](2);
  const std::size_t centre_element = 0; // core cell (0, 0), bottom layer: the most stretched
  return layout().probe([=](const solver::ExplicitSolver& s, const solver::HistoryRow& row) {
    const double force = 4.0 * row.contact_force_N[0](2); // quarter model; the skin pushes up
    const double u_centre = s.displacement_mm()[static_cast<std::size_t>(centre)](2);
    return Row{force,
               force / t,
               -u_centre,
               -row.bodies[0].displacement_mm(2),
               -row.bodies[0].velocity_mm_per_ms(2),
               s.max_stretch()[centre_element] - 1.0,
               double(row.eroded_elements),
               -(z_centre + u_centre)};
  });
}

/// Failure force: the largest force up to the frame before the first erosion; displacement
/// and depth at that frame.
std::function<SummaryEntries(const std::vector<double>&, const std::vector<std::vector<double>>&)>
summary_of(double t) {
  return [t](const std::vector<double>& times, const std::vector<std::vector<double>>& probe_rows) {
    const std::vector<Row> rows = layout().rows(probe_rows);
    double peak = 0.0;
    double before_force = 0.0; // the largest force up to the frame before the first erosion
    double before_displacement = NAN;
    double before_depth = NAN;
    double failure_time = NAN;
    double max_strain = 0.0;
    double max_displacement = 0.0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      peak = std::max(peak, r.indenter_force_N);
      max_displacement = std::max(max_displacement, r.centre_displacement_mm);
      if (std::isnan(failure_time)) {
        if (r.eroded_elements > 0.0) {
          failure_time = times[i];
          continue;
        }
        before_force = std::max(before_force, r.indenter_force_N);
        before_displacement = r.centre_displacement_mm;
        before_depth = r.centre_depth_mm;
        max_strain = std::max(max_strain, r.centre_max_principal_strain);
      }
    }
    const bool failed = !std::isnan(failure_time);
    return SummaryEntries{{"failed", failed ? 1.0 : 0.0},
                          {"failure_time_ms", failure_time},
                          {"failure_force_N", failed ? before_force : NAN},
                          {"failure_force_per_thickness_N_mm", failed ? before_force / t : NAN},
                          {"failure_displacement_mm", failed ? before_displacement : NAN},
                          {"failure_depth_mm", failed ? before_depth : NAN},
                          {"peak_force_N", peak},
                          {"max_displacement_mm", max_displacement},
                          {"centre_max_principal_strain", max_strain}};
  };
}

/// The bottom surface along y = 0 (radius, z, displacement) at the frame before failure.
Profile contour_of(const mesh::Mesh& m) {
  std::vector<int> line;
  const std::vector<int>& on_axis = m.node_set("symmetry_y").nodes; // sorted
  for (const int id : m.node_set("bottom").nodes) {
    if (std::binary_search(on_axis.begin(), on_axis.end(), id)) {
      line.push_back(id);
    }
  }
  std::sort(line.begin(), line.end(), [&m](int a, int b) {
    return m.coordinates_mm[static_cast<std::size_t>(a)](0) <
           m.coordinates_mm[static_cast<std::size_t>(b)](0);
  });
  return Profile{"contour",
                 {"radius_mm", "z_mm", "displacement_z_mm"},
                 [line](const solver::ExplicitSolver& s) {
                   std::vector<std::vector<double>> rows;
                   for (const int id : line) {
                     const auto n = static_cast<std::size_t>(id);
                     const Vec3 x = s.model().mesh.coordinates_mm[n] + s.displacement_mm()[n];
                     rows.push_back({x(0), x(2), s.displacement_mm()[n](2)});
                   }
                   return rows;
                 }};
}

SetupRun build(const CaseValues& v, material::Material law) {
  const Keys k = key_table().read(v);
  const bool sandwiched = k.variant != "taut-fixed";
  const double t = k.skin_thickness_mm;
  const double R = 0.5 * k.hole_diameter_mm;
  const double W = 0.5 * k.clamp_width_mm;
  const double h = k.variant == "curved-sandwiched" ? k.dome_height_mm : 0.0;
  const double L = k.mesh_size_mm;
  check_geometry(k, sandwiched, R, W, L);
  if (k.poisson_ratio > 0.0) {
    law = material::with_poisson_ratio(law, k.poisson_ratio);
  }
  const mesh::Planform planform = mesh::quarter_disc({R, sandwiched ? W : 0.0, L});
  const int layers = std::max(2, static_cast<int>(std::lround(t / L)));
  SetupRun run;
  run.model.mesh = mesh::extrude(planform, {{"skin", 0, layers, 0.0, t}}, [=](double x, double y) {
    const double r2 = (x * x + y * y) / (R * R);
    return r2 < 1.0 ? -h * std::sqrt(1.0 - r2) : 0.0;
  });
  run.model.materials.push_back(std::move(law));
  run.model.fixed = {{"symmetry_x", {true, false, false}}, {"symmetry_y", {false, true, false}}};
  run.model.bodies.push_back(indenter(k, t - h));
  run.model.contacts.push_back(contact("all", 0, k.indenter_friction));
  mesh::Mesh& m = run.model.mesh;
  if (sandwiched) {
    clamp_between_plates(run, k, planform, layers, t, R);
  } else {
    run.model.fixed.push_back({"circle", {true, true, true}});
  }
  apply_common_keys(v, run.model);
  run.model.controls.end_time_ms = k.end_time_ms;

  run.probe = probe_of(m, t);
  run.summary = summary_of(t);
  run.profile = contour_of(m);
  return run;
}

} // namespace

Setup indentation_setup() {
  return {"indentation",
          "dynamic indentation of clamped skin by a hemispherical indenter (ch. 4 and 6)",
          "source ch. 4 DI experiment (415 +- 107 N/mm at 28.77 +- 3.84 mm), ch. 6 DI model",
          key_table().keys(), build};
}

} // namespace dermadyn::setups
