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
#include "setups/key_table.hpp"
#include "setups/probe_row.hpp"
#include "setups/tension_summary.hpp"

namespace dermadyn::setups {
namespace {

/// The set-up's case values (key_table() declares each key: unit, range, meaning).
struct Keys {
  double rate_per_s = 0.0;
  double end_stretch = 0.0;
  double rise_time_ms = 0.0;
  mesh::DogboneSpec spec;
};

/// The keys; the specimen's go straight into its mesh spec.
const KeyTable<Keys>& key_table() {
  static const KeyTable<Keys> table({
      {{"rate_per_s", KeyKind::number, "180", "1/s",
        "nominal strain rate: grip speed over grip separation", 1e-3, 1e5},
       &Keys::rate_per_s},
      {{"end_stretch", KeyKind::number, "1.9", "-",
        "nominal stretch (grip travel / grip separation) at which the run ends if nothing "
        "erodes",
        1.001, 5.0},
       &Keys::end_stretch},
      {{"rise_time_ms", KeyKind::number, "1.0", "ms",
        "the grip speed rises linearly over this time (limits ringing)", 1e-6, 1e6},
       &Keys::rise_time_ms},
  });
  return table;
}

const KeyTable<mesh::DogboneSpec>& spec_table() {
  using S = mesh::DogboneSpec;
  static const KeyTable<S> table({
      {{"gauge_width_mm", KeyKind::number, "6.35", "mm", "width of the gauge section", 0.1, 100.0},
       &S::gauge_width_mm},
      {{"gauge_length_mm", KeyKind::number, "33", "mm", "length of the gauge section", 1.0, 500.0},
       &S::gauge_length_mm},
      {{"grip_width_mm", KeyKind::number, "25", "mm", "width of the grip tabs", 0.2, 200.0},
       &S::grip_width_mm},
      {{"grip_length_mm", KeyKind::number, "25", "mm", "length of each grip tab", 1.0, 200.0},
       &S::grip_length_mm},
      {{"fillet_radius_mm", KeyKind::number, "14", "mm",
        "radius of the fillet between gauge and tab", 0.5, 200.0},
       &S::fillet_radius_mm},
      {{"thickness_mm", KeyKind::number, "3.669", "mm", "specimen thickness", 0.1, 50.0},
       &S::thickness_mm},
      {{"mesh_size_mm", KeyKind::number, "1.0", "mm", "target element size", 0.05, 20.0},
       &S::mesh_size_mm},
  });
  return table;
}

/// A history row: gauge stretch, force, engineering and true stress, eroded elements.
struct Row {
  double stretch, force_N, eng_stress_MPa, true_stress_MPa, eroded_elements;
};

const RowLayout<Row>& layout() {
  static const RowLayout<Row> columns({{"stretch", &Row::stretch},
                                       {"force_N", &Row::force_N},
                                       {"eng_stress_MPa", &Row::eng_stress_MPa},
                                       {"true_stress_MPa", &Row::true_stress_MPa},
                                       {"eroded_elements", &Row::eroded_elements}});
  return columns;
}

int single_node(const mesh::Mesh& m, const std::string& set) {
  return m.node_set(set).nodes.front();
}

/// The gauge stretch from the two gauge-length nodes, the force from the held grip's reaction,
/// the stresses over the gauge section and the current centre section.
Probe probe_of(const mesh::Mesh& m, const mesh::DogboneSpec& spec) {
  const int a = single_node(m, "gauge_a");
  const int b = single_node(m, "gauge_b");
  const int w = single_node(m, "centre_width");
  const int t = single_node(m, "centre_thickness");
  const tensor::Vec3 xa = m.coordinates_mm[static_cast<std::size_t>(a)];
  const tensor::Vec3 xb = m.coordinates_mm[static_cast<std::size_t>(b)];
  const tensor::Vec3 xw = m.coordinates_mm[static_cast<std::size_t>(w)];
  const tensor::Vec3 xt = m.coordinates_mm[static_cast<std::size_t>(t)];
  const double area = spec.gauge_width_mm * spec.thickness_mm;
  return layout().probe([=](const solver::ExplicitSolver& s, const solver::HistoryRow& row) {
    const auto& u = s.displacement_mm();
    const double length =
        (xb(0) + u[static_cast<std::size_t>(b)](0)) - (xa(0) + u[static_cast<std::size_t>(a)](0));
    // Quarter model: four times the held grip's reaction (it pulls towards -x).
    const double force = -4.0 * row.reaction_N[0](0);
    const double half_width = xw(1) + u[static_cast<std::size_t>(w)](1);
    const double half_thickness = xt(2) + u[static_cast<std::size_t>(t)](2);
    return Row{length / (xb(0) - xa(0)), force, force / area,
               force / (4.0 * half_width * half_thickness), double(row.eroded_elements)};
  });
}

SummaryEntries dogbone_summary(const std::vector<double>& times,
                               const std::vector<std::vector<double>>& probe_rows) {
  const std::vector<Row> rows = layout().rows(probe_rows);
  std::vector<TensionPoint> points;
  for (const Row& r : rows) {
    points.push_back({r.stretch, r.eng_stress_MPa, r.eroded_elements});
  }
  SummaryEntries s = tension_summary(times, points);
  // Mean gauge strain rate over the second half of the loading (after the rise).
  const std::size_t half = rows.size() / 2;
  if (rows.size() > 4 && times.back() > times[half]) {
    s.emplace_back("gauge_rate_per_s", 1.0e3 * (rows.back().stretch - rows[half].stretch) /
                                           (times.back() - times[half]));
  }
  return s;
}

SetupRun build(const CaseValues& v, material::Material law) {
  Keys k = key_table().read(v);
  spec_table().read(v, k.spec);
  const mesh::DogboneSpec& spec = k.spec;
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
  const double rate_per_ms = k.rate_per_s * 1.0e-3;
  const double separation = mesh::grip_separation_mm(spec);
  const double speed = rate_per_ms * separation;
  const double rise = k.rise_time_ms;
  run.model.velocities = {{"moving_grip", 0, solver::Curve({{0.0, 0.0}, {rise, speed}})}};
  apply_common_keys(v, run.model);
  run.model.controls.end_time_ms = 0.5 * rise + (k.end_stretch - 1.0) / rate_per_ms;
  run.probe = probe_of(run.model.mesh, spec);
  run.summary = dogbone_summary;
  return run;
}

} // namespace

Setup dogbone_setup() {
  std::vector<CaseKey> keys = key_table().keys();
  for (const CaseKey& k : spec_table().keys()) {
    keys.push_back(k);
  }
  return {"dogbone",
          "quarter dogbone in tension, one grip held, the other pulled (ch. 3, appendix A)",
          "source ch. 3 dogbone tension at 1-180 /s and appendix A mesh sensitivity",
          std::move(keys), build};
}

} // namespace dermadyn::setups
