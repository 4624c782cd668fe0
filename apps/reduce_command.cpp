/// dermadyn data reduce — raw tension records to stress-stretch curves, as the source's ch. 3
/// reduced its dogbone tests: one specimen file per record (io/specimen_file.hpp: geometry,
/// the record's columns and units, the load-cell filter), each reduced to
/// `OUT/<specimen>.csv` (time_ms, stretch, force_N, eng_stress_MPa,
/// true_stress_incompressible_MPa = F lambda / A0: what `dermadyn fit` and `data metrics` read;
/// the fit replays the law's sigma J against it, fit/lab_curve.hpp) with its tension metrics in the
/// same pass
/// (`OUT/metrics.json`: `specimens`, each with its metrics, orientation, geometry and every
/// repair made to its record; `anisotropy`, when specimens of both orientations to Langer's
/// lines are there, each metric of the parallel ones against the perpendicular ones by the
/// Mann-Whitney test, as the source's ch. 3 compared them).
///
///   dermadyn data reduce lab/s1.yaml lab/s2.yaml --out reduced
///   -> s1  parallel  6 rows bridged   UTS 25.1 MPa  lam_uts 1.59  lam_f 1.65 ...

#include "apps/commands.hpp"
#include "apps/metrics_json.hpp"
#include "data/rank_sum.hpp"
#include "data/tension_metrics.hpp"
#include "io/output_file.hpp"
#include "io/specimen_file.hpp"
#include "io/table_csv.hpp"

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

namespace dermadyn::apps {
namespace {

struct ReduceArgs {
  std::vector<std::string> files;
  std::string out;
};

/// One specimen reduced: its curve written, its entry of metrics.json returned.
nlohmann::json reduce_one(const std::string& file, const std::filesystem::path& out) {
  const io::Specimen s = io::read_specimen(file);
  const data::ReducedCurve c = io::reduce_specimen(s);
  const std::filesystem::path csv = out / (s.name + ".csv");
  const data::RecordScaleErrors e = data::record_scale_errors(c, s.geometry, !s.crosshead());
  std::vector<std::string> comments{
      fmt::format("dermadyn data reduce of {}: the errors this whole record shares, as relative "
                  "SDs (fit/lab_curve.hpp)",
                  file)};
  for (const auto& [key, field] : data::kRecordScaleErrorKeys) {
    comments.push_back(fmt::format("{}: {:.6g}", key, e.*field));
  }
  io::write_table(
      csv, {"time_ms", "stretch", "force_N", "eng_stress_MPa", "true_stress_incompressible_MPa"},
      {c.time_ms, c.stretch, c.force_N, c.eng_stress_MPa, c.true_stress_MPa}, comments);
  nlohmann::json j{{"specimen", s.name},
                   {"file", file},
                   {"curve", csv.string()},
                   {"orientation", s.orientation},
                   {"width_mm", s.geometry.width_mm},
                   {"thickness_mm", s.geometry.thickness_mm},
                   {"initial_gauge_mm", c.initial_gauge_mm},
                   {"initial_gauge_sd_mm", c.initial_gauge_sd_mm},
                   {"rest_samples", c.rest_samples},
                   {"width_sd_mm", s.geometry.width_sd_mm},
                   {"thickness_sd_mm", s.geometry.thickness_sd_mm},
                   {"rows", c.time_ms.size()},
                   {"repairs", nlohmann::json::array()}};
  for (const auto& [key, field] : data::kRecordScaleErrorKeys) {
    j[std::string(key)] = e.*field;
  }
  for (const data::ReduceNote& n : c.notes) {
    j["repairs"].push_back(
        {{"first_row", n.first_row}, {"last_row", n.last_row}, {"what", n.what}});
    fmt::print("{}: {} (data rows {}-{})\n", s.name, n.what, n.first_row + 1, n.last_row + 1);
  }
  const data::TensionMetrics m = data::tension_metrics({c.stretch, c.eng_stress_MPa, {}});
  j["metrics"] = metrics_to_json(m);
  fmt::print("{:<24} {:<13} {:>8} {:>9.4g} {:>8.4f} {:>8.4f} {:<11} {:>9.4g} {:>9.4g} {:>9.4g}\n",
             s.name, s.orientation, c.time_ms.size(), m.uts_MPa, m.stretch_at_uts,
             m.failure_stretch, data::rule_name(m.failure_rule), m.strain_energy_mJ_per_mm3,
             m.e1_MPa, m.e2_MPa);
  return j;
}

/// The in-plane anisotropy check: each metric of the parallel specimens against the
/// perpendicular ones (to Langer's lines), Mann-Whitney two-sided p; null unless both
/// orientations are there.
nlohmann::json anisotropy(const nlohmann::json& specimens) {
  std::map<std::string, std::vector<const nlohmann::json*>> by;
  for (const nlohmann::json& s : specimens) {
    by[s.at("orientation").get<std::string>()].push_back(&s.at("metrics"));
  }
  if (by["parallel"].empty() || by["perpendicular"].empty()) {
    return nullptr;
  }
  nlohmann::json out = nlohmann::json::array();
  fmt::print("anisotropy, parallel against perpendicular (Mann-Whitney, two-sided):\n");
  for (const char* key : {"uts_MPa", "stretch_at_uts", "failure_stretch",
                          "strain_energy_mJ_per_mm3", "e1_MPa", "e2_MPa"}) {
    std::vector<double> a;
    std::vector<double> b;
    for (const nlohmann::json* m : by["parallel"]) {
      a.push_back(m->at(key).get<double>());
    }
    for (const nlohmann::json* m : by["perpendicular"]) {
      b.push_back(m->at(key).get<double>());
    }
    const data::RankSumResult r = data::rank_sum_test(a, b);
    const auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      const std::size_t n = v.size();
      return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    };
    fmt::print(
        "  {:<26} parallel n {} median {:.4g}, perpendicular n {} median {:.4g}: p = {:.3g} ({})\n",
        key, a.size(), median(a), b.size(), median(b), r.p_two_sided,
        r.method == data::RankSumMethod::exact ? "exact" : "normal approximation");
    out.push_back({{"metric", key},
                   {"parallel_n", a.size()},
                   {"parallel_median", median(a)},
                   {"perpendicular_n", b.size()},
                   {"perpendicular_median", median(b)},
                   {"u_parallel", r.u_a},
                   {"p_two_sided", r.p_two_sided},
                   {"method", r.method == data::RankSumMethod::exact ? "exact" : "normal"}});
  }
  return out;
}

int run_reduce(const ReduceArgs& a) {
  const std::filesystem::path out(a.out);
  std::filesystem::create_directories(out);
  fmt::print("{:<24} {:<13} {:>8} {:>9} {:>8} {:>8} {:<11} {:>9} {:>9} {:>9}\n", "specimen",
             "orientation", "rows", "UTS_MPa", "lam_uts", "lam_f", "lam_f_rule", "energy_MPa",
             "E1_MPa", "E2_MPa");
  nlohmann::json all = nlohmann::json::array();
  for (const std::string& file : a.files) {
    all.push_back(reduce_one(file, out));
  }
  const nlohmann::json report{{"specimens", all}, {"anisotropy", anisotropy(all)}};
  const std::filesystem::path metrics = out / "metrics.json";
  io::write_file(metrics, report.dump(2) + "\n");
  fmt::print("wrote {} curve(s) and {}\n", all.size(), metrics.string());
  return 0;
}

} // namespace

void add_reduce_command(CLI::App* data, Action& action) {
  auto a = std::make_shared<ReduceArgs>();
  CLI::App* cmd = data->add_subcommand(
      "reduce", "raw tension records (specimen files) to stress-stretch curves and metrics");
  cmd->add_option("specimens", a->files, "specimen files (.yaml): geometry, record, units, filter")
      ->required();
  cmd->add_option("--out", a->out, "folder for the curves and metrics.json")->required();
  cmd->callback([a, &action] { action = [a] { return run_reduce(*a); }; });
}

} // namespace dermadyn::apps
