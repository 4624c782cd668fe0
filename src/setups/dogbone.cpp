/// dogbone — a quarter dogbone of skin (mesh/dogbone_generator.hpp, ASTM D412 die planform,
/// gauge width 6.35 mm, thickness 3.669 mm: the 180 /s group of the source's ch. 3), one grip
/// held, the other pulled at the velocity that gives `rate_per_s` over the gauge length.
/// History: gauge stretch from the two gauge-length nodes, force from the held grip's reaction,
/// engineering stress over the gauge section and true stress over the current centre section.
/// Summary: failure_stretch, peak_eng_stress_MPa, failed, failure_time_ms. Reproduces the
/// appendix A mesh study (examples/appendix-a/).
///
///   dermadyn new dogbone mesh_size_mm=0.5 > db.yaml && dermadyn run db.yaml --out db

#include "setups/dogbone.hpp"

#include "mesh/dogbone_generator.hpp"
#include "setups/tension_summary.hpp"

namespace dermadyn::setups {
namespace {

int single_node(const mesh::Mesh& m, const std::string& set) {
  return m.node_set(set).nodes.front();
}

SetupRun build(const CaseValues& v, material::Material law) {
  mesh::DogboneSpec spec;
  spec.gauge_width_mm = v.number("gauge_width_mm");
  spec.gauge_length_mm = v.number("gauge_length_mm");
  spec.grip_width_mm = v.number("grip_width_mm");
  spec.grip_length_mm = v.number("grip_length_mm");
  spec.fillet_radius_mm = v.number("fillet_radius_mm");
  spec.thickness_mm = v.number("thickness_mm");
  spec.mesh_size_mm = v.number("mesh_size_mm");
  SetupRun run;
  try {
    run.model.mesh = mesh::dogbone_mesh(spec);
  } catch (const std::invalid_argument& e) {
    throw material::InvalidParameter("grip_width_mm", "a consistent dogbone geometry", e.what());
  }
  run.model.materials.push_back(std::move(law));
  run.model.fixed = {{"fixed_grip", {true, true, true}},
                     {"moving_grip", {false, true, true}},
                     {"symmetry_y", {false, true, false}},
                     {"symmetry_z", {false, false, true}}};
  // Nominal rate = grip speed / grip separation (gauge and both fillets), as a test machine
  // sets it; the gauge, being narrowest, strains faster (summary: gauge_rate_per_s).
  const double rate_per_ms = v.number("rate_per_s") * 1.0e-3;
  const double separation = mesh::grip_separation_mm(spec);
  const double speed = rate_per_ms * separation;
  const double rise = v.number("rise_time_ms");
  run.model.velocities = {{"moving_grip", 0, solver::Curve({{0.0, 0.0}, {rise, speed}})}};
  apply_common_keys(v, run.model);
  run.model.controls.end_time_ms = 0.5 * rise + (v.number("end_stretch") - 1.0) / rate_per_ms;

  const mesh::Mesh& m = run.model.mesh;
  const int a = single_node(m, "gauge_a");
  const int b = single_node(m, "gauge_b");
  const int w = single_node(m, "centre_width");
  const int t = single_node(m, "centre_thickness");
  const tensor::Vec3 xa = m.coordinates_mm[static_cast<std::size_t>(a)];
  const tensor::Vec3 xb = m.coordinates_mm[static_cast<std::size_t>(b)];
  const tensor::Vec3 xw = m.coordinates_mm[static_cast<std::size_t>(w)];
  const tensor::Vec3 xt = m.coordinates_mm[static_cast<std::size_t>(t)];
  const double area = spec.gauge_width_mm * spec.thickness_mm;
  run.probe.columns = {"stretch", "force_N", "eng_stress_MPa", "true_stress_MPa",
                       "eroded_elements"};
  run.probe.values = [=](const solver::ExplicitSolver& s, const solver::HistoryRow& row) {
    const auto& u = s.displacement_mm();
    const double length =
        (xb(0) + u[static_cast<std::size_t>(b)](0)) - (xa(0) + u[static_cast<std::size_t>(a)](0));
    // Quarter model: four times the held grip's reaction (it pulls towards -x).
    const double force = -4.0 * row.reaction_N[0](0);
    const double half_width = xw(1) + u[static_cast<std::size_t>(w)](1);
    const double half_thickness = xt(2) + u[static_cast<std::size_t>(t)](2);
    return std::vector<double>{length / (xb(0) - xa(0)), force, force / area,
                               force / (4.0 * half_width * half_thickness),
                               double(row.eroded_elements)};
  };
  run.summary = [](const std::vector<double>& times, const std::vector<std::vector<double>>& rows) {
    SummaryEntries s = tension_summary(times, rows, {0, 2, 4});
    // Mean gauge strain rate over the second half of the loading (after the rise).
    const std::size_t half = rows.size() / 2;
    if (rows.size() > 4 && times.back() > times[half]) {
      s.emplace_back("gauge_rate_per_s",
                     1.0e3 * (rows.back()[0] - rows[half][0]) / (times.back() - times[half]));
    }
    return s;
  };
  return run;
}

} // namespace

Setup dogbone_setup() {
  return {
      "dogbone",
      "quarter dogbone in tension, one grip held, the other pulled (ch. 3, appendix A)",
      "source ch. 3 dogbone tension at 1-180 /s and appendix A mesh sensitivity",
      {{"rate_per_s", KeyKind::number, "180", "1/s",
        "nominal strain rate: grip speed over grip separation", 1e-3, 1e5},
       {"end_stretch", KeyKind::number, "1.9", "-",
        "nominal stretch (grip travel / grip separation) at which the run ends if nothing "
        "erodes",
        1.001, 5.0},
       {"rise_time_ms", KeyKind::number, "1.0", "ms",
        "the grip speed rises linearly over this time (limits ringing)", 1e-6, 1e6},
       {"gauge_width_mm", KeyKind::number, "6.35", "mm", "width of the gauge section", 0.1, 100.0},
       {"gauge_length_mm", KeyKind::number, "33", "mm", "length of the gauge section", 1.0, 500.0},
       {"grip_width_mm", KeyKind::number, "25", "mm", "width of the grip tabs", 0.2, 200.0},
       {"grip_length_mm", KeyKind::number, "25", "mm", "length of each grip tab", 1.0, 200.0},
       {"fillet_radius_mm", KeyKind::number, "14", "mm",
        "radius of the fillet between gauge and tab", 0.5, 200.0},
       {"thickness_mm", KeyKind::number, "3.669", "mm", "specimen thickness", 0.1, 50.0},
       {"mesh_size_mm", KeyKind::number, "1.0", "mm", "target element size", 0.05, 20.0}},
      build};
}

} // namespace dermadyn::setups
