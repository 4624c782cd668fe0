/// dermadyn fit qlv — the QLV-Ogden terms to relaxation and tension curves of one or n
/// specimens (all at once with equal weight, or the corridor's mean), with the parameters'
/// intervals and correlations (linearised, or a bootstrap over specimens), the upper- and
/// lower-bound sets fitted to the corridor's bounds (the source's table 9), and a fit report
/// (OUT.report.md and OUT.png) per set.
///
///   dermadyn fit qlv --relaxation sr1.csv sr2.csv sr3.csv --tension dt1.csv dt2.csv dt3.csv
///     --combine corridor --bounds --intervals bootstrap --out skin.yaml
///   (writes skin.yaml, skin-upper.yaml, skin-lower.yaml, each with .report.md, .png, .curves/)

#include "apps/fit_common.hpp"
#include "apps/fit_report.hpp"
#include "apps/plot_script.hpp"
#include "fit/qlv_fit.hpp"
#include "fit/specimens.hpp"
#include "io/input_error.hpp"

#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <fmt/ranges.h>

namespace dermadyn::apps {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

fit::QlvFitOptions qlv_options(const FitArgs& a) {
  fit::QlvFitOptions o;
  o.ogden_terms = a.ogden_terms;
  o.signs = fit::parse_signs(a.signs);
  o.prony_rates_per_s = a.prony_rates;
  if (a.tension_range != "max-tangent" && a.tension_range != "all") {
    throw io::InputError("--tension-range", 0, "tension-range", "max-tangent or all",
                         "'" + a.tension_range + "'");
  }
  o.tension_range =
      a.tension_range == "all" ? fit::TensionRange::all : fit::TensionRange::max_tangent;
  o.base = skin_parameters(a.base, "--base");
  o.base.name = fs::path(a.out).stem().string();
  o.search = {a.starts, a.max_evaluations, 1e-8};
  o.thin_fraction = a.thin_percent / 100.0;
  o.confidence = a.confidence;
  return o;
}

/// The choices that need the specimens counted: --combine, --intervals, --bounds.
void check_specimen_options(const FitArgs& a, std::size_t n_sr, std::size_t n_dt) {
  if (a.combine != "all" && a.combine != "corridor") {
    throw io::InputError("--combine", 0, "combine", "all or corridor", "'" + a.combine + "'");
  }
  if (a.intervals != "linearised" && a.intervals != "bootstrap") {
    throw io::InputError("--intervals", 0, "intervals", "linearised or bootstrap",
                         "'" + a.intervals + "'");
  }
  const std::string found = fmt::format("{} relaxation and {} tension curves", n_sr, n_dt);
  if (a.intervals == "bootstrap" && (n_sr < 3 || n_dt < 3)) {
    throw io::InputError("--intervals", 0, "intervals",
                         "at least 3 relaxation and 3 tension curves for a bootstrap over "
                         "specimens (or --intervals linearised)",
                         found);
  }
  if (a.bounds && (n_sr < 2 || n_dt < 2)) {
    throw io::InputError("--bounds", 0, "bounds",
                         "at least 2 relaxation and 2 tension curves (the corridor's bounds are "
                         "its mean +- the specimens' SD)",
                         found);
  }
}

/// OUT with `suffix` before its extension: skin.yaml, "-upper" -> skin-upper.yaml.
std::string with_suffix(const std::string& out, const std::string& suffix) {
  const fs::path p(out);
  return (p.parent_path() / (p.stem().string() + suffix + p.extension().string())).string();
}

/// One fitted set and the curves it was fitted to.
struct SetFit {
  std::string out;
  std::string which; ///< "average", "upper bound", "lower bound"
  std::vector<fit::LabCurve> sr;
  std::vector<fit::LabCurve> dt;
  fit::QlvFit fit;
  double wall_s = 0.0;
};

std::string options_text(const FitArgs& a) {
  return fmt::format(
      "--ogden-terms {} --signs {} --prony-rates-per-s {} --tension-range {} --base {} "
      "--starts {} --max-evaluations {} --thin-percent {} --combine {}{} --intervals {}{} "
      "--confidence {}",
      a.ogden_terms, a.signs, fmt::join(a.prony_rates, ","), a.tension_range, a.base, a.starts,
      a.max_evaluations, a.thin_percent, a.combine, a.bounds ? " --bounds" : "", a.intervals,
      a.intervals == "bootstrap" ? fmt::format(" --resamples {} --seed {}", a.resamples, a.seed)
                                 : "",
      a.confidence);
}

/// Writes one set's material file, curves, report and plot; false when the plot failed.
bool write_set(const FitArgs& a, SetFit& s, std::size_t n_sr, std::size_t n_dt) {
  s.fit.parameters.source = fmt::format(
      "dermadyn fit qlv ({}) on {} relaxation and {} tension curves{}; density, Poisson ratio "
      "and the damage block (switched off until `dermadyn fit damage`) from {}",
      s.which, n_sr, n_dt,
      a.combine == "corridor" || s.which != "average"
          ? fmt::format(", fitted to the corridor's {}", s.which == "average" ? "mean" : s.which)
          : " at once, each curve of a family with equal weight",
      a.base);
  std::vector<CurveReport> errors;
  std::vector<PlottedCurve> curves;
  for (std::size_t i = 0; i < s.fit.curves.size(); ++i) {
    const fit::CurveFit& c = s.fit.curves[i];
    errors.push_back({c.path, c.nrmse, c.points, c.searched_points});
    curves.emplace_back(i < s.sr.size() ? &s.sr[i] : &s.dt[i - s.sr.size()], &c.model_stress_MPa);
  }
  fmt::print("fit qlv ({}): {} evaluations; objective {:.4g}\n", s.which, s.fit.evaluations,
             s.fit.objective);
  write_result(s.out, "qlv", options_text(a), material::QlvOgdenDamage(s.fit.parameters), errors,
               s.wall_s, curves, uncertainty_yaml(s.fit.uncertainty));
  print_intervals(s.fit.uncertainty, a.prony_rates);
  write_report(s.out, {s.which, options_text(a), s.wall_s, a.prony_rates}, s.fit, errors);
  fmt::print("wrote {}.report.md\n", s.out);
  return a.no_plots ||
         run_plot_script(a.python, "plot_fit.py", {"--out", s.out + ".png", s.out + ".curves"},
                         "the material file and the report");
}

} // namespace

int run_qlv(const FitArgs& a) {
  const auto start = Clock::now();
  const fit::QlvFitOptions o = qlv_options(a);
  const std::vector<fit::LabCurve> sr = read_all(a.relaxation, fit::Family::relaxation);
  const std::vector<fit::LabCurve> dt = read_all(a.tension, fit::Family::tension);
  check_specimen_options(a, sr.size(), dt.size());
  const fit::Combine combine = a.combine == "all" ? fit::Combine::all : fit::Combine::corridor_mean;
  std::vector<SetFit> sets;
  if (combine == fit::Combine::all) {
    sets.push_back({a.out, "average", sr, dt, {}});
  }
  if (combine == fit::Combine::corridor_mean || a.bounds) {
    const fit::SpecimenCorridor k_sr = fit::relaxation_corridor(sr);
    const fit::SpecimenCorridor k_dt = fit::tension_corridor(dt);
    if (combine == fit::Combine::corridor_mean) {
      sets.push_back({a.out, "average", {k_sr.average}, {k_dt.average}, {}});
    }
    if (a.bounds) {
      sets.push_back({with_suffix(a.out, "-upper"), "upper bound", {k_sr.upper}, {k_dt.upper}, {}});
      sets.push_back({with_suffix(a.out, "-lower"), "lower bound", {k_sr.lower}, {k_dt.lower}, {}});
    }
  }
  bool plots_ok = true;
  for (SetFit& s : sets) {
    const auto t0 = s.which == "average" ? start : Clock::now();
    s.fit = fit::fit_qlv(s.sr, s.dt, o);
    if (s.which == "average" && a.intervals == "bootstrap") {
      s.fit.uncertainty = fit::bootstrap_qlv(sr, dt, o, s.fit, a.resamples, a.seed, combine);
    }
    s.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    plots_ok = write_set(a, s, sr.size(), dt.size()) && plots_ok;
  }
  return plots_ok ? 0 : 1;
}

} // namespace dermadyn::apps
