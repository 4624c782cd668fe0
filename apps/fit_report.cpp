#include "apps/fit_report.hpp"

#include "io/output_file.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>

namespace dermadyn::apps {
namespace {

/// A number for YAML: .nan where not finite.
std::string yaml_number(double v) {
  return std::isfinite(v) ? fmt::format("{:.6g}", v) : ".nan";
}

/// A number for a table: "—" where not finite.
std::string cell(double v, const char* format = "{:.4g}") {
  return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : "—";
}

/// "mu_1 (MPa)", "alpha_1", "g_3 (10 /s)".
std::string label(const std::string& name, const std::vector<double>& rates) {
  if (name.ends_with("_MPa")) {
    return name.substr(0, name.size() - 4) + " (MPa)";
  }
  if (name.starts_with("g_")) {
    const auto i = std::stoul(name.substr(2)) - 1;
    return i < rates.size() ? fmt::format("{} ({:g} /s)", name, rates[i]) : name;
  }
  return name;
}

/// The pairs correlated beyond |r| 0.9, as "mu_1_MPa-alpha_1 (-0.93)".
std::vector<std::string> strong_pairs(const fit::Uncertainty& u) {
  std::vector<std::string> out;
  for (std::size_t j = 0; j < u.parameters.size(); ++j) {
    for (std::size_t k = j + 1; k < u.parameters.size(); ++k) {
      const double r = u.correlation[j][k];
      if (std::isfinite(r) && std::abs(r) > 0.9) {
        out.push_back(
            fmt::format("{}–{} ({:+.3f})", u.parameters[j].name, u.parameters[k].name, r));
      }
    }
  }
  return out;
}

std::string parameter_table(const fit::Uncertainty& u, const std::vector<double>& rates) {
  std::string t = fmt::format("| parameter | value | standard error | {:g} % interval |\n"
                              "|---|---|---|---|\n",
                              100.0 * u.confidence);
  for (const fit::ParameterInterval& e : u.parameters) {
    t += fmt::format("| {} | {} | {} | [{}, {}] |\n", label(e.name, rates), cell(e.value, "{:.5g}"),
                     cell(e.standard_error, "{:.3g}"), cell(e.lower, "{:.5g}"),
                     cell(e.upper, "{:.5g}"));
  }
  return t;
}

std::string correlation_table(const fit::Uncertainty& u) {
  std::string t = "| |";
  std::string rule = "|---|";
  for (const fit::ParameterInterval& e : u.parameters) {
    t += fmt::format(" {} |", e.name);
    rule += "---|";
  }
  t += "\n" + rule + "\n";
  for (std::size_t j = 0; j < u.parameters.size(); ++j) {
    t += fmt::format("| {} |", u.parameters[j].name);
    for (std::size_t k = 0; k < u.parameters.size(); ++k) {
      t += fmt::format(" {} |", cell(u.correlation[j][k], "{:+.2f}"));
    }
    t += "\n";
  }
  return t;
}

} // namespace

std::string uncertainty_yaml(const fit::Uncertainty& u) {
  std::string text = fmt::format("  uncertainty:\n    method: \"{}\"\n    confidence: {}\n"
                                 "    parameters:\n",
                                 escaped(u.method), u.confidence);
  for (const fit::ParameterInterval& e : u.parameters) {
    text += fmt::format("      - {{name: {}, value: {}, standard_error: {}, lower: {}, upper: "
                        "{}}}\n",
                        e.name, yaml_number(e.value), yaml_number(e.standard_error),
                        yaml_number(e.lower), yaml_number(e.upper));
  }
  text += "    correlation:  # rows and columns in the order of the parameters\n";
  for (const std::vector<double>& row : u.correlation) {
    std::vector<std::string> cells;
    for (const double r : row) {
      cells.push_back(std::isfinite(r) ? fmt::format("{:.4f}", r) : ".nan");
    }
    text += fmt::format("      - [{}]\n", fmt::join(cells, ", "));
  }
  return text;
}

void print_intervals(const fit::Uncertainty& u, const std::vector<double>& rates) {
  fmt::print("  intervals: {}\n  {:<16} {:>11} {:>11}   {:g} % interval\n", u.method, "parameter",
             "value", "std. error", 100.0 * u.confidence);
  for (const fit::ParameterInterval& e : u.parameters) {
    fmt::print("  {:<16} {:>11} {:>11}   [{}, {}]\n", label(e.name, rates), cell(e.value, "{:.5g}"),
               cell(e.standard_error, "{:.3g}"), cell(e.lower, "{:.5g}"), cell(e.upper, "{:.5g}"));
  }
  for (const std::string& p : strong_pairs(u)) {
    fmt::print("  correlated: {}\n", p);
  }
}

void write_report(const std::string& out, const ReportContext& c, const fit::QlvFit& fit,
                  const std::vector<CurveReport>& curves) {
  const std::string name = std::filesystem::path(out).filename().string();
  std::string md = fmt::format(
      "# Fit report: {} ({} set)\n\n`dermadyn fit qlv {}` on {}: {} law replays, objective "
      "{:.4g}, {:.1f} s.\n\n![data against model and the residuals over time per curve, and the "
      "parameter table]({}.png)\n\n## Parameters\n\nIntervals: {}, at {:g} %.\n\n",
      name, c.which, c.options, utc_now(), fit.evaluations, fit.objective, c.wall_s, name,
      fit.uncertainty.method, 100.0 * fit.uncertainty.confidence);
  md += parameter_table(fit.uncertainty, c.prony_rates_per_s);
  md += "\n## Correlations\n\n" + correlation_table(fit.uncertainty);
  const std::vector<std::string> pairs = strong_pairs(fit.uncertainty);
  md += pairs.empty() ? "\nNo pair is correlated beyond |r| 0.9.\n"
                      : fmt::format("\nCorrelated beyond |r| 0.9: {}. The data determine such a "
                                    "pair's combination better than either parameter alone.\n",
                                    fmt::join(pairs, ", "));
  md += "\n## Curves\n\n| curve | points | searched | N-RMSE |\n|---|---|---|---|\n";
  for (const CurveReport& e : curves) {
    md += fmt::format("| {} | {} | {} | {:.2f} % |\n", e.path, e.points,
                      e.searched_points > 0 ? e.searched_points : e.points, 100.0 * e.nrmse);
  }
  md += fmt::format("\nThe data and model curves are in `{}.curves/` (time_ms, stretch, "
                    "true_stress_MPa and model_true_stress_MPa, or for a curve of F lambda / A0 "
                    "true_stress_incompressible_MPa and model_true_stress_incompressible_MPa).\n",
                    name);
  io::write_file(out + ".report.md", md);
}

} // namespace dermadyn::apps
