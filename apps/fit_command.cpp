/// dermadyn fit — calibrates the skin law (or a simulant, an animal tissue) the way the source
/// did (reference data `skin_tension_experiments.fitting_method`, ch. 5 and 6): QLV-Ogden terms
/// on stress-relaxation and tension curves, then damage, then the compression term; and the
/// Weibull injury-response function of ch. 8. Each fit writes a material file that `dermadyn
/// point` and `dermadyn run` read as is, with a provenance block, and the data and model
/// curves next to it (OUT.curves/*.csv, plotted by scripts/plot_fit.py).
///
///   dermadyn fit synthesize --material skin-average --noise-percent 2 --out data
///   dermadyn fit qlv --relaxation data/relaxation.csv --tension data/tension.csv --out qlv.yaml
///   dermadyn fit damage --tension data/tension.csv --params qlv.yaml --out skin.yaml
///   dermadyn fit compression --compression data/compression.csv --params skin.yaml --out c.yaml
///   dermadyn fit weibull --points risk.csv --x energy_density_J_cm2 --y damage
///   dermadyn new sam-relaxation > relax.yaml &&
///     dermadyn fit muscle --case relax.yaml --stiffening-alpha -20 --out m.yaml

#include "apps/commands.hpp"
#include "apps/fit_common.hpp"
#include "calibrate/muscle_fit.hpp"
#include "fit/compression_fit.hpp"
#include "fit/damage_fit.hpp"
#include "fit/qlv_fit.hpp"
#include "fit/synthesize.hpp"
#include "fit/weibull_fit.hpp"
#include "io/material_file.hpp"
#include "io/output_file.hpp"
#include "io/table_csv.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fmt/chrono.h>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <memory>

namespace dermadyn::apps {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

int run_damage(const FitArgs& a) {
  const auto start = Clock::now();
  const fit::LabCurve dt = fit::read_lab_curve(a.one_tension, fit::Family::tension);
  fit::DamageFit f = fit::fit_damage(dt, skin_parameters(a.params, "--params"));
  f.parameters.source += fmt::format("; damage: dermadyn fit damage on {}", dt.path);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  const auto& d = f.parameters.damage;
  fmt::print("fit damage: lam* {:.4g} (largest tangent at {:.4g}), D1 {:.4g}, D2 {:.4g}, "
             "failure stretch {:.4g}; N-RMSE {:.2f} % without damage, {:.2f} % with\n",
             d.initiation_stretch, f.tangent_initiation_stretch, d.d1, d.d2, d.failure_stretch,
             100.0 * f.nrmse_without_damage, 100.0 * f.nrmse_with_damage);
  write_result(a.out, "damage", "--params " + a.params, material::QlvOgdenDamage(f.parameters),
               {{dt.path, f.nrmse_with_damage, dt.time_ms.size()}}, wall,
               {{&dt, &f.model_stress_MPa}});
  return 0;
}

int run_compression(const FitArgs& a) {
  const auto start = Clock::now();
  const fit::LabCurve c = fit::read_lab_curve(a.compression, fit::Family::compression);
  fit::CompressionFit f = fit::fit_compression(c, skin_parameters(a.params, "--params"),
                                               {a.starts, a.max_evaluations, 1e-8});
  f.parameters.source += fmt::format("; compression term: dermadyn fit compression on {}", c.path);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  const material::OgdenTerm& t = f.parameters.ogden.terms.back();
  fmt::print("fit compression: mu {:.4g} MPa, alpha {:.4g} ({} evaluations)\n", t.mu_MPa, t.alpha,
             f.evaluations);
  write_result(a.out, "compression",
               fmt::format("--params {} --starts {} --max-evaluations {}", a.params, a.starts,
                           a.max_evaluations),
               material::QlvOgdenDamage(f.parameters), {{c.path, f.nrmse, c.time_ms.size()}}, wall,
               {{&c, &f.model_stress_MPa}});
  return 0;
}

int run_weibull(const FitArgs& a) {
  const io::Table t = io::read_table(a.points, {{a.x_column, a.y_column}, "", 3, true});
  const fit::WeibullFit w = fit::fit_weibull(t.column(a.x_column), t.column(a.y_column));
  fmt::print("fit weibull: P = 1 - exp(-(x / {:.6g})^{:.6g}); RMSE {:.4g}, R^2 {:.6f}, {} "
             "points\n",
             w.scale, w.shape, w.rmse, w.r2, w.points);
  if (!a.out.empty()) {
    io::write_file(
        a.out,
        fmt::format("{{\n  \"scale\": {:.10g},\n  \"shape\": {:.10g},\n  \"rmse\": {:.6g},\n"
                    "  \"r2\": {:.8g},\n  \"points\": {},\n  \"x\": \"{}\",\n  \"y\": \"{}\"\n}}\n",
                    w.scale, w.shape, w.rmse, w.r2, w.points, a.x_column, a.y_column));
    fmt::print("wrote {}\n", a.out);
  }
  return 0;
}

int run_synthesize(const FitArgs& a) {
  const material::Material m = io::resolve_material(a.material);
  const fit::SynthOptions o{a.noise_percent, a.seed, 40, 1000};
  fs::create_directories(a.out);
  for (const auto& [name, curve] : {std::pair{"relaxation", fit::synthetic_relaxation(m, o)},
                                    std::pair{"tension", fit::synthetic_tension(m, o)},
                                    std::pair{"compression", fit::synthetic_compression(m, o)}}) {
    const fs::path path = fs::path(a.out) / (std::string(name) + ".csv");
    io::write_table(path, {"time_ms", "stretch", "true_stress_MPa"},
                    {curve.time_ms, curve.stretch, curve.true_stress_MPa});
    fmt::print("wrote {} ({} points)\n", path.string(), curve.time_ms.size());
  }
  return 0;
}

} // namespace

struct MuscleArgs {
  calibrate::MuscleFitSpec spec;
  std::string start = "muscle";
  std::string out;
};

int run_muscle(MuscleArgs a) {
  const material::Material start = io::resolve_material(a.start);
  const auto* law = std::get_if<material::OgdenProny>(&start);
  if (law == nullptr) {
    throw std::invalid_argument(
        fmt::format("fit muscle: --start {}: expected an ogden-prony material, found law {}",
                    a.start, material::law_key(start)));
  }
  a.spec.start = law->parameters();
  a.spec.work_dir = a.out + ".runs";
  const auto t0 = Clock::now();
  const calibrate::MuscleFitResult r = calibrate::fit_muscle(a.spec, std::cout);
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  material::OgdenPronyParameters p = r.parameters;
  const calibrate::MuscleFitRun& best = r.runs[r.best];
  const bool stiffening = a.spec.form == calibrate::MuscleForm::stiffening;
  p.source = fmt::format(
      "inverse FE (dermadyn fit muscle{}): {:.4g} MPa true stress at {:g} % compression, {:g} /s "
      "(material point) and a {:.4g} N peak force in {} (run: {:.4g} N); start set {}",
      stiffening ? fmt::format(", stiffening term alpha2 {:g}", a.spec.stiffening_alpha) : "",
      a.spec.target_stress_MPa, 100.0 * a.spec.compression, a.spec.rate_per_s,
      a.spec.target_peak_force_N, a.spec.case_file, best.peak_force_N, a.start);
  std::string text = io::material_yaml(material::OgdenProny(p));
  text += fmt::format("provenance:  # how this file was made\n  tool: \"dermadyn fit muscle\"\n"
                      "  date: \"{}\"\n  case: \"{}\"\n  bracketed: {}\n  converged: {}\n"
                      "  wall_s: {:.4g}\n  runs:\n",
                      utc_now(), escaped(a.spec.case_file), r.bracketed, r.converged, wall);
  std::vector<std::vector<double>> columns(7);
  for (const calibrate::MuscleFitRun& run : r.runs) {
    text += fmt::format("    - {{alpha: {:.6g}, mu_MPa: {:.6g}, share: {:.6g}, mu2_MPa: {:.6g}, "
                        "point_stress_MPa: {:.6g}, peak_force_N: {:.6g}, wall_s: {:.3g}}}\n",
                        run.alpha, run.mu_MPa, run.share, run.mu2_MPa, run.point_stress_MPa,
                        run.peak_force_N, run.wall_s);
    const std::array<double, 7> values{run.alpha,   run.mu_MPa,           run.share,
                                       run.mu2_MPa, run.point_stress_MPa, run.peak_force_N,
                                       run.wall_s};
    for (std::size_t i = 0; i < values.size(); ++i) {
      columns[i].push_back(values[i]);
    }
  }
  io::write_file(a.out, text);
  io::write_table(
      a.spec.work_dir / "runs.csv",
      {"alpha", "mu_MPa", "share", "mu2_MPa", "point_stress_MPa", "peak_force_N", "wall_s"},
      columns);
  fmt::print("muscle: alpha {:.4g}, mu {:.4g} MPa{}; peak force {:.4g} N (target {:.4g} N) "
             "after {} runs in {:.1f} s; wrote {} and {}/runs.csv\n",
             p.ogden.terms.front().alpha, p.ogden.terms.front().mu_MPa,
             stiffening ? fmt::format(" + alpha2 {:g}, mu2 {:.4g} MPa (share {:.4g})",
                                      p.ogden.terms[1].alpha, p.ogden.terms[1].mu_MPa, best.share)
                        : "",
             best.peak_force_N, a.spec.target_peak_force_N, r.runs.size(), wall, a.out,
             a.spec.work_dir.string());
  if (!r.bracketed) {
    fmt::print(stderr,
               "dermadyn: warning: the target {:.4g} N is not between the peak forces at {} {} "
               "and {}: the nearest end is kept; widen {}\n",
               a.spec.target_peak_force_N, stiffening ? "share" : "alpha",
               stiffening ? a.spec.share_lo : a.spec.alpha_lo,
               stiffening ? a.spec.share_hi : a.spec.alpha_hi,
               stiffening ? "--share-min/--share-max" : "--alpha-min/--alpha-max");
    return 1;
  }
  if (!r.converged) {
    fmt::print(stderr, "dermadyn: warning: not within {} % of the target after {} runs\n",
               100.0 * a.spec.tolerance, r.runs.size());
    return 1;
  }
  return 0;
}

void add_fit_muscle(CLI::App* fit, Action& action) {
  auto m = std::make_shared<MuscleArgs>();
  CLI::App* c = fit->add_subcommand(
      "muscle", "inverse FE: a QLV-Ogden muscle to a material-point stress and the "
                "sam-relaxation peak force");
  c->add_option("--case", m->spec.case_file, "sam-relaxation case (dermadyn new sam-relaxation)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--start", m->start, "ogden-prony set whose Prony series, nu and density are kept")
      ->capture_default_str();
  c->add_option("--target-stress-MPa", m->spec.target_stress_MPa,
                "true compressive stress at the target compression (material point)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--compression", m->spec.compression, "compression of the point target")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 0.9));
  c->add_option("--rate-per-s", m->spec.rate_per_s, "engineering strain rate of the point target")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--target-peak-force-N", m->spec.target_peak_force_N,
                "peak force of the relaxation run")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--alpha-min", m->spec.alpha_lo, "lower bound of the Ogden exponent")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--alpha-max", m->spec.alpha_hi, "upper bound of the Ogden exponent")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--stiffening-alpha", m->spec.stiffening_alpha,
                "fit a second Ogden term of this negative exponent (the source's stiffening past "
                "the point target's compression) instead of the first term's alpha")
      ->check(CLI::Range(-100.0, -1.0))
      ->each([m](const std::string&) { m->spec.form = calibrate::MuscleForm::stiffening; });
  c->add_option("--share-min", m->spec.share_lo,
                "with --stiffening-alpha: least share of the point stress in the second term")
      ->capture_default_str()
      ->check(CLI::Range(1e-8, 0.99));
  c->add_option("--share-max", m->spec.share_hi,
                "with --stiffening-alpha: largest share of the point stress in the second term")
      ->capture_default_str()
      ->check(CLI::Range(1e-8, 0.99));
  c->add_option("--hold-ms", m->spec.hold_ms,
                "hold after the ramp in each run (the filtered peak needs a record past it)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  c->add_option("--tolerance", m->spec.tolerance, "relative tolerance on the peak force")
      ->capture_default_str()
      ->check(CLI::Range(1e-4, 0.5));
  c->add_option("--max-runs", m->spec.max_runs, "FE runs at most")
      ->capture_default_str()
      ->check(CLI::Range(2, 100));
  c->add_option("--threads", m->spec.threads, "OpenMP threads per run (0: all)")
      ->capture_default_str();
  c->add_option("--out", m->out, "the calibrated material file (.yaml); runs in OUT.runs/")
      ->required();
  c->callback([m, &action] { action = [m] { return run_muscle(*m); }; });
}

void add_fit_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<FitArgs>();
  CLI::App* fit = app.add_subcommand("fit", "Calibrate material parameters to lab curves");
  fit->require_subcommand(1);
  const auto common = [&](CLI::App* c) {
    c->add_option("--starts", a->starts, "quasi-random starting points of the search")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000));
    c->add_option("--max-evaluations", a->max_evaluations, "law replays per start")
        ->capture_default_str()
        ->check(CLI::Range(10, 10000000));
  };
  CLI::App* qlv = fit->add_subcommand(
      "qlv", "Ogden mu, alpha and Prony G to relaxation and tension curves at once");
  qlv->add_option("--relaxation", a->relaxation,
                  "stress-relaxation CSV(s): time_ms,stretch,"
                  "true_stress_MPa")
      ->required()
      ->check(CLI::ExistingFile);
  qlv->add_option("--tension", a->tension, "tension CSV(s), same columns")
      ->required()
      ->check(CLI::ExistingFile);
  qlv->add_option("--ogden-terms", a->ogden_terms, "Ogden terms")
      ->capture_default_str()
      ->check(CLI::Range(1, 4));
  qlv->add_option("--signs", a->signs,
                  "free | mu-positive | alpha-positive | all-positive | all-negative")
      ->capture_default_str();
  qlv->add_option("--prony-rates-per-s", a->prony_rates, "fixed Prony rates, 1/s")
      ->delimiter(',')
      ->capture_default_str();
  qlv->add_option("--tension-range", a->tension_range,
                  "max-tangent (each tension curve up to lam*) | all (the source's practice)")
      ->capture_default_str();
  qlv->add_option("--base", a->base, "material giving density, Poisson ratio and the damage block")
      ->capture_default_str();
  qlv->add_option("--thin-percent", a->thin_percent,
                  "the search replays each curve of over 2000 points thinned to this percentage of "
                  "its stretch range and peak stress (0: every point); reports use every point")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  qlv->add_option("--combine", a->combine,
                  "n specimens: all (every curve, each of a family with equal weight) | "
                  "corridor (the arc-length corridor's mean of each family)")
      ->capture_default_str();
  qlv->add_flag("--bounds", a->bounds,
                "also the upper- and lower-bound sets, fitted to the corridor's bounds "
                "(OUT-upper.yaml, OUT-lower.yaml; at least 2 specimens of each family)");
  qlv->add_option("--intervals", a->intervals,
                  "linearised (the sandwich covariance at the minimum) | bootstrap (over "
                  "specimens: at least 3 of each family)")
      ->capture_default_str();
  qlv->add_option("--resamples", a->resamples, "refits of the bootstrap")
      ->capture_default_str()
      ->check(CLI::Range(10, 100000));
  qlv->add_option("--seed", a->seed, "the bootstrap's draws")->capture_default_str();
  qlv->add_option("--confidence", a->confidence, "level of the intervals")
      ->capture_default_str()
      ->check(CLI::Range(0.5, 0.999));
  qlv->add_flag("--no-plots", a->no_plots, "skip OUT.png (the report and material file only)");
  qlv->add_option("--python", a->python, "the interpreter of scripts/plot_fit.py")
      ->capture_default_str();
  qlv->add_option("--out", a->out,
                  "the fitted material file (.yaml); OUT.report.md, OUT.png and OUT.curves/ "
                  "next to it")
      ->required();
  common(qlv);
  qlv->callback([a, &action] { action = [a] { return run_qlv(*a); }; });

  CLI::App* damage = fit->add_subcommand(
      "damage", "lam* and D1, D2 from a tension curve and a fitted QLV material");
  damage->add_option("--tension", a->one_tension, "tension CSV")
      ->required()
      ->check(CLI::ExistingFile);
  damage->add_option("--params", a->params, "QLV material file (dermadyn fit qlv)")->required();
  damage->add_option("--out", a->out, "the material file with damage (.yaml)")->required();
  damage->callback([a, &action] { action = [a] { return run_damage(*a); }; });

  CLI::App* compression = fit->add_subcommand(
      "compression", "one more Ogden pair to a compression curve, tensile terms held");
  compression->add_option("--compression", a->compression, "compression CSV")
      ->required()
      ->check(CLI::ExistingFile);
  compression->add_option("--params", a->params, "material file to extend")->required();
  compression->add_option("--out", a->out, "the material file with the term (.yaml)")->required();
  common(compression);
  compression->callback([a, &action] { action = [a] { return run_compression(*a); }; });

  add_fit_muscle(fit, action);

  CLI::App* weibull =
      fit->add_subcommand("weibull", "scale and shape of P = 1 - exp(-(x / lambda)^k)");
  weibull->add_option("--points", a->points, "CSV with the x and y columns")->required();
  weibull->add_option("--x", a->x_column, "column of x")->capture_default_str();
  weibull->add_option("--y", a->y_column, "column of y, in [0, 1]")->capture_default_str();
  weibull->add_option("--out", a->out, "JSON with scale, shape, RMSE, R^2");
  weibull->callback([a, &action] { action = [a] { return run_weibull(*a); }; });

  CLI::App* synth = fit->add_subcommand(
      "synthesize", "round-trip data: the source's protocols through the point driver + noise");
  synth->add_option("--material", a->material, "built-in set or FILE.yaml")->capture_default_str();
  synth->add_option("--noise-percent", a->noise_percent, "Gaussian noise, % of each stress")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  synth->add_option("--seed", a->seed, "noise seed")->capture_default_str();
  synth->add_option("--out", a->out, "folder for relaxation.csv, tension.csv, compression.csv")
      ->required();
  synth->callback([a, &action] { action = [a] { return run_synthesize(*a); }; });
}

} // namespace dermadyn::apps
