#include "validate/fe_experiments.hpp"

#include "cases/case_file.hpp"
#include "cases/case_runner.hpp"
#include "setups/setup.hpp"
#include "validate/reference.hpp"

#include <cmath>
#include <fmt/format.h>
#include <fstream>

namespace dermadyn::validate {
namespace {

Row base_row(const FeOptions& o, std::string experiment, std::string quantity) {
  Row r;
  r.material = o.label;
  r.experiment = std::move(experiment);
  r.quantity = std::move(quantity);
  return r;
}

Row failed(Row r, const RunResult& run) {
  r.verdict = Verdict::run_failed;
  r.note = run.message;
  return r;
}

/// Dynamic indentation (ch. 4 and 6): failure force per thickness and displacement against
/// the 1-SD box, per variant.
std::vector<Row> indentation(const FeOptions& o, const std::string& variant) {
  const IndentationReference ref;
  const std::string experiment = "dynamic indentation, " + variant;
  const RunResult run = run_setup("indentation", {{"material", o.material}, {"variant", variant}},
                                  o.dir / ("indentation-" + variant), o.threads);
  Row force = base_row(o, experiment, "failure_force_per_thickness_N_mm");
  force.experiment_mean = ref.force_per_thickness_N_mm.mean;
  force.experiment_sd = ref.force_per_thickness_N_mm.sd;
  force.experiment_text = "ch. 4: 415 ± 107.4 (n = 18)";
  force.source_model = "outside the 1-SD box (ch. 6)";
  Row disp = base_row(o, experiment, "failure_displacement_mm");
  disp.experiment_mean = ref.displacement_mm.mean;
  disp.experiment_sd = ref.displacement_mm.sd;
  disp.experiment_text = "ch. 4: 28.77 ± 3.84 (n = 18)";
  disp.source_model = force.source_model;
  Row box = base_row(o, experiment, "inside the 1-SD box");
  box.experiment_text = "both within 1 SD";
  box.source_model = "no (ch. 6)";
  if (!run.ok) {
    return {failed(force, run), failed(disp, run), failed(box, run)};
  }
  if (cases::summary_number(run.summary, "failed") != 1.0) {
    force.note = disp.note = "the skin did not fail";
  }
  force.value = cases::summary_number(run.summary, "failure_force_per_thickness_N_mm");
  disp.value = cases::summary_number(run.summary, "failure_displacement_mm");
  force = banded(force);
  disp = banded(disp);
  const bool inside = force.verdict == Verdict::inside && disp.verdict == Verdict::inside;
  box.value = inside ? 1.0 : 0.0;
  box.verdict = inside ? Verdict::inside : Verdict::outside;
  box.note = inside ? "inside" : "outside";
  return {force, disp, box};
}

Overrides tube_mesh(bool quick) {
  if (quick) {
    return {{"mesh_size_mm", "2"}, {"coarse_size_mm", "3"}};
  }
  return {};
}

/// Sub-system tube test (ch. 7) at the modelled sample's 66 % travel.
std::vector<Row> tube(const FeOptions& o) {
  const TubeReference ref;
  const std::string experiment = "sub-system tube test, 66 % travel at 200 /s";
  Overrides keys{
      {"material", o.material}, {"muscle_material", o.muscle}, {"field_interval_ms", "0"}};
  for (const auto& k : tube_mesh(o.quick)) {
    keys.push_back(k);
  }
  const RunResult run = run_setup("sam-relaxation", keys, o.dir / "tube-test", o.threads);
  Row peak = base_row(o, experiment, "peak_force_N");
  peak.experiment_mean = ref.peak_force_N;
  peak.experiment_sd = ref.band_N;
  peak.experiment_text = "ch. 7: of the order of 500 N (band ± 75 N)";
  peak.source_model = "fitted to it (ch. 7)";
  Row relaxed = base_row(o, experiment, "relaxed_fraction_end_of_hold");
  relaxed.experiment_text = "not published";
  Row hourglass = base_row(o, experiment, "hourglass_to_internal");
  hourglass.experiment_mean = 0.0;
  hourglass.experiment_sd = 0.1;
  hourglass.experiment_text = "numerical quality: below 0.1";
  if (!run.ok) {
    return {failed(peak, run), failed(relaxed, run), failed(hourglass, run),
            failed(base_row(o, experiment, "skin_failed"), run)};
  }
  peak.value = cases::summary_number(run.summary, "peak_force_N");
  relaxed.value = cases::summary_number(run.summary, "relaxed_fraction");
  hourglass.value = cases::summary_number(run.summary, "hourglass_to_internal");
  Row skin = base_row(o, experiment, "skin_failed");
  skin.experiment_text = "no tear reported";
  skin.value = cases::summary_number(run.summary, "skin_failed");
  peak = banded(peak);
  if (skin.value == 1.0) {
    const std::string at = fmt::format("skin eroded at {:.3f} ms (ramp ends at {:.3f} ms)",
                                       cases::summary_number(run.summary, "skin_failure_time_ms"),
                                       cases::summary_number(run.summary, "ramp_time_ms"));
    skin.note = at;
    peak.note += "; peak of the intact block, before the skin eroded";
    relaxed.note = "the hold did not run intact: " + at;
  }
  return {peak, relaxed, banded(hourglass), skin};
}

Overrides impact_keys(const FeOptions& o, const std::string& region, double velocity,
                      double radius_mm, double end_ms) {
  Overrides k{{"material", o.material},
              {"region", region},
              {"impactor", "cylinder"},
              {"impactor_radius_mm", "20"},
              {"impactor_mass_g", "40"},
              {"velocity_m_s", fmt::format("{:g}", velocity)},
              {"model_radius_mm", fmt::format("{:g}", radius_mm)},
              {"field_interval_ms", "0"},
              {"end_time_ms", fmt::format("{:g}", end_ms)}};
  if (o.quick) {
    // A smoke test of the chain, not a figure: 2 mm elements through the depth too, and the
    // one-point element (with the stiffness form), a fifth of the selective one's cost. Its
    // hourglass energy is over the warning limit, and the run says so.
    k.emplace_back("mesh_size_mm", "2");
    k.emplace_back("thickness_size_mm", "0");
    k.emplace_back("coarse_size_mm", "6");
    k.emplace_back("element_formulation", "one-point");
  }
  return k;
}

/// A 40 g, 40 mm cylinder validation impact (ch. 7) and the same on a model of twice the radius.
std::vector<Row> impact(const FeOptions& o, const std::string& region, const std::string& name,
                        double velocity, double end_ms) {
  const double radius = 60.0;
  const std::string experiment =
      fmt::format("sub-system impact, 40 g cylinder at {:g} m/s, {}", velocity, name);
  const std::string folder = fmt::format("impact-{}-{:g}", region, velocity);
  const RunResult run = run_setup("sam-impact", impact_keys(o, region, velocity, radius, end_ms),
                                  o.dir / folder, o.threads);
  const RunResult big =
      run_setup("sam-impact", impact_keys(o, region, velocity, 2.0 * radius, end_ms),
                o.dir / (folder + "-r120"), o.threads);
  Row peak = base_row(o, experiment, "peak_force_N (60 mm model)");
  peak.experiment_text = "PMHS force-time (not in the reference data)";
  Row travel = base_row(o, experiment, "impactor_travel_mm (60 mm model)");
  travel.experiment_text = peak.experiment_text;
  Row edge = base_row(o, experiment, "edge_max_stretch (60 mm model)");
  edge.experiment_mean = 1.0;
  edge.experiment_sd = edge_stretch_limit - 1.0;
  edge.experiment_text = "source's check: below 1.05";
  Row size_force = base_row(o, experiment, "peak force change at 120 mm");
  size_force.experiment_mean = 0.0;
  size_force.experiment_sd = edge_force_tolerance;
  size_force.experiment_text = "model-size rule: within 2 %";
  Row size_travel = base_row(o, experiment, "travel change at 120 mm");
  size_travel.experiment_mean = 0.0;
  size_travel.experiment_sd = edge_force_tolerance;
  size_travel.experiment_text = size_force.experiment_text;
  std::vector<Row> rows;
  if (!run.ok) {
    return {failed(peak, run), failed(travel, run), failed(edge, run), failed(size_force, run),
            failed(size_travel, run)};
  }
  peak.value = cases::summary_number(run.summary, "peak_force_N");
  travel.value = cases::summary_number(run.summary, "max_impactor_displacement_mm");
  edge.value = cases::summary_number(run.summary, "edge_max_stretch");
  rows = {peak, travel, banded(edge)};
  if (!big.ok) {
    rows.push_back(failed(size_force, big));
    rows.push_back(failed(size_travel, big));
    return rows;
  }
  const double big_peak = cases::summary_number(big.summary, "peak_force_N");
  const double big_travel = cases::summary_number(big.summary, "max_impactor_displacement_mm");
  size_force.value = peak.value / big_peak - 1.0;
  size_force.note = fmt::format("{:.4g} N at 120 mm", big_peak);
  size_travel.value = travel.value / big_travel - 1.0;
  size_travel.note = fmt::format("{:.4g} mm at 120 mm", big_travel);
  rows.push_back(banded(size_force));
  rows.push_back(banded(size_travel));
  return rows;
}

} // namespace

RunResult run_setup(const std::string& setup, const Overrides& overrides,
                    const std::filesystem::path& dir, int threads) {
  RunResult out;
  try {
    std::filesystem::create_directories(dir);
    const std::filesystem::path case_path = dir / "case.yaml";
    {
      std::ofstream f(case_path);
      if (!(f << cases::case_yaml(setups::find_setup(setup), overrides)) || !f.flush()) {
        throw std::runtime_error(case_path.string() + ": cannot write");
      }
    }
    cases::LoadedCase loaded = cases::load_case(case_path.string());
    std::ofstream log(dir / "run.log");
    const cases::CaseOutcome o = cases::run_case(loaded, dir, threads, log);
    out.summary = o.summary;
    out.ok = o.end.reason != solver::RunEnd::Reason::failed;
    out.message = out.ok ? "" : "numerical failure: " + o.end.message;
  } catch (const std::exception& e) {
    out.ok = false;
    out.message = e.what();
  }
  return out;
}

std::vector<Task> fe_tasks(const FeOptions& o) {
  std::vector<Task> tasks;
  // The longest first, so that parallel workers end together.
  tasks.emplace_back([o] { return impact(o, "pectoralis-major", "pectoral", 11.0, 20.0); });
  tasks.emplace_back([o] { return impact(o, "rectus-abdominis", "abdomen", 5.0, 8.0); });
  tasks.emplace_back([o] { return tube(o); });
  for (const char* variant : {"taut-fixed", "taut-sandwiched", "curved-sandwiched"}) {
    tasks.emplace_back([o, v = std::string(variant)] { return indentation(o, v); });
  }
  return tasks;
}

} // namespace dermadyn::validate
