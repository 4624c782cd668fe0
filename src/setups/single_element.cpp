/// single-element — a 1 mm cube of skin, bottom face restrained (symmetry on x = 0, y = 0,
/// z = 0), top face pulled at a constant engineering strain rate, as in the source's
/// appendix A code verification; `path: load-unload-reload` loads past lam*, unloads and
/// reloads beyond failure. Its stress-stretch (force over current area, stretch from the top
/// face) matches `dermadyn point` within 0.5 % up to erosion (tests/solver_test.cpp).
///
///   dermadyn new single-element material=skin-upper > se.yaml && dermadyn run se.yaml --out se

#include "setups/single_element.hpp"

#include "mesh/block_generator.hpp"
#include "setups/key_table.hpp"
#include "setups/probe_row.hpp"
#include "setups/tension_summary.hpp"

#include <fmt/format.h>

namespace dermadyn::setups {
namespace {

constexpr int kTopCorner = 7; // node (1, 1, 1) of the unit cube

/// The set-up's case values (key_table() declares each key: unit, range, meaning).
struct Keys {
  std::string path; ///< tension | load-unload-reload
  double rate_per_s = 0.0;
  double end_stretch = 0.0;
  double unload_from_stretch = 0.0;
  double unload_to_stretch = 0.0;
};

const KeyTable<Keys>& key_table() {
  static const KeyTable<Keys> table({
      {{"path", KeyKind::choice, "tension", "-",
        "tension to end_stretch, or load past lam*, unload, reload", 0, 0,
        "tension|load-unload-reload"},
       &Keys::path},
      {{"rate_per_s", KeyKind::number, "180", "1/s", "engineering strain rate", 1e-3, 1e5},
       &Keys::rate_per_s},
      {{"end_stretch", KeyKind::number, "1.7", "-", "stretch at the end of the path", 1.001, 5.0},
       &Keys::end_stretch},
      {{"unload_from_stretch", KeyKind::number, "1.5", "-",
        "load-unload-reload: stretch where unloading starts", 1.001, 5.0},
       &Keys::unload_from_stretch},
      {{"unload_to_stretch", KeyKind::number, "1.2", "-",
        "load-unload-reload: stretch where reloading starts", 1.0, 5.0},
       &Keys::unload_to_stretch},
  });
  return table;
}

/// A history row: the top face's stretch, true and engineering stress, the element's damage
/// and erosion.
struct Row {
  double stretch, true_stress_MPa, eng_stress_MPa, damage, eroded;
};

const RowLayout<Row>& layout() {
  static const RowLayout<Row> columns({{"stretch", &Row::stretch},
                                       {"true_stress_MPa", &Row::true_stress_MPa},
                                       {"eng_stress_MPa", &Row::eng_stress_MPa},
                                       {"damage", &Row::damage},
                                       {"eroded", &Row::eroded}});
  return columns;
}

/// Velocity curve of the top face: constant rate, with the direction changes of the
/// load-unload-reload path over 1e-6 of the duration.
solver::Curve top_velocity(const Keys& k, double& end_ms) {
  const double speed = k.rate_per_s * 1.0e-3; // mm/ms on a 1 mm cube
  const double end_stretch = k.end_stretch;
  if (k.path == "tension") {
    end_ms = (end_stretch - 1.0) / speed;
    return solver::Curve({{0.0, speed}});
  }
  const double from = k.unload_from_stretch;
  const double to = k.unload_to_stretch;
  if (!(to < from && from < end_stretch)) {
    throw material::InvalidParameter(
        "unload_to_stretch",
        fmt::format("unload_to_stretch < unload_from_stretch < end_stretch ({:g} < {:g} < {:g})",
                    to, from, end_stretch),
        fmt::format("{:g}", to));
  }
  const double t1 = (from - 1.0) / speed;
  const double t2 = t1 + (from - to) / speed;
  end_ms = t2 + (end_stretch - to) / speed;
  const double eps = 1e-6 * end_ms;
  return solver::Curve(
      {{0.0, speed}, {t1, speed}, {t1 + eps, -speed}, {t2, -speed}, {t2 + eps, speed}});
}

SetupRun build(const CaseValues& v, material::Material law) {
  const Keys k = key_table().read(v);
  SetupRun run;
  run.model.mesh = mesh::block_mesh({});
  run.model.materials.push_back(std::move(law));
  run.model.fixed = {{"x_min", {true, false, false}},
                     {"y_min", {false, true, false}},
                     {"z_min", {false, false, true}}};
  double end_ms = 0.0;
  run.model.velocities = {{"z_max", 2, top_velocity(k, end_ms)}};
  apply_common_keys(v, run.model);
  run.model.controls.end_time_ms = end_ms;
  run.probe = layout().probe([](const solver::ExplicitSolver& s, const solver::HistoryRow& row) {
    const tensor::Vec3& u = s.displacement_mm()[kTopCorner];
    const double force = row.reaction_N[3](2); // the top face's velocity condition
    return Row{1.0 + u(2), force / ((1.0 + u(0)) * (1.0 + u(1))), force, s.damage()[0],
               double(s.eroded()[0])};
  });
  run.summary = [](const std::vector<double>& t, const std::vector<std::vector<double>>& rows) {
    std::vector<TensionPoint> points;
    for (const Row& r : layout().rows(rows)) {
      points.push_back({r.stretch, r.eng_stress_MPa, r.eroded});
    }
    return tension_summary(t, points);
  };
  return run;
}

} // namespace

Setup single_element_setup() {
  return {"single-element",
          "1 mm skin cube, symmetry on three faces, top face pulled (appendix A verification)",
          "source appendix A: single-element code verification against the material law",
          key_table().keys(), build};
}

} // namespace dermadyn::setups
