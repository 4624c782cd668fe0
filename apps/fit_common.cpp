#include "apps/fit_common.hpp"

#include "io/material_file.hpp"
#include "io/output_file.hpp"
#include "io/table_csv.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fmt/chrono.h>
#include <fmt/format.h>

namespace dermadyn::apps {
namespace {

namespace fs = std::filesystem;

/// ", searched on K thinned points" when the search replayed fewer points than the report.
std::string searched_text(const CurveReport& e, const char* format) {
  return e.searched_points > 0 && e.searched_points < e.points
             ? fmt::format(fmt::runtime(format), e.searched_points)
             : std::string();
}

} // namespace

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '\\' || c == '"') {
      out += '\\';
    }
    out += c;
  }
  return out;
}

std::string utc_now() {
  return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", fmt::gmtime(std::time(nullptr)));
}

material::QlvOgdenDamageParameters skin_parameters(const std::string& which, const char* flag) {
  const material::Material m = io::resolve_material(which);
  const auto* skin = std::get_if<material::QlvOgdenDamage>(&m);
  if (skin == nullptr) {
    throw io::InputError(flag, 0, "law", "a qlv-ogden-damage material",
                         fmt::format("{} ({})", which, material::law_key(m)));
  }
  return skin->parameters();
}

void write_result(const std::string& out, const std::string& tool, const std::string& options,
                  const material::Material& m, const std::vector<CurveReport>& errors,
                  double wall_s, const std::vector<PlottedCurve>& curves,
                  const std::string& extra_provenance) {
  std::string text = io::material_yaml(m);
  text += fmt::format("provenance:  # how this file was made\n  tool: \"dermadyn fit {}\"\n"
                      "  date: \"{}\"\n  options: \"{}\"\n  wall_s: {:.3g}\n  data:\n",
                      tool, utc_now(), escaped(options), wall_s);
  for (const CurveReport& e : errors) {
    text += fmt::format("    - {{file: \"{}\", nrmse: {:.5g}, points: {}{}}}\n", escaped(e.path),
                        e.nrmse, e.points, searched_text(e, ", searched_points: {}"));
  }
  text += extra_provenance;
  io::write_file(out, text);
  const fs::path dir = out + ".curves";
  fs::create_directories(dir);
  std::vector<std::string> names;
  for (const auto& [curve, model] : curves) {
    std::vector<double> padded = *model; // NaN where the law stopped early
    padded.resize(curve->time_ms.size(), NAN);
    std::string name = fs::path(curve->path).stem().string();
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      name += fmt::format("-{}", names.size() + 1); // two files of one name in other folders
    }
    names.push_back(name);
    // The stress columns are named by the curve's own measure, as its data file names it.
    const std::string stress = curve->measure == fit::StressMeasure::incompressible
                                   ? "true_stress_incompressible_MPa"
                                   : "true_stress_MPa";
    io::write_table(dir / (name + ".csv"), {"time_ms", "stretch", stress, "model_" + stress},
                    {curve->time_ms, curve->stretch, curve->true_stress_MPa, padded});
  }
  for (const CurveReport& e : errors) {
    fmt::print("  {}: N-RMSE {:.2f} % over {} points{}\n", e.path, 100.0 * e.nrmse, e.points,
               searched_text(e, " (the search on {} of them, thinned)"));
  }
  fmt::print("wrote {} and {}/ in {:.1f} s (plot: /usr/bin/python3 scripts/plot_fit.py --out "
             "{}.png {})\n",
             out, dir.string(), wall_s, out, dir.string());
}

std::vector<fit::LabCurve> read_all(const std::vector<std::string>& paths, fit::Family family) {
  std::vector<fit::LabCurve> curves;
  for (const std::string& p : paths) {
    curves.push_back(fit::read_lab_curve(p, family));
  }
  return curves;
}

} // namespace dermadyn::apps
