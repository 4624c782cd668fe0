#include "calibrate/muscle_fit.hpp"

#include "cases/case_runner.hpp"
#include "io/material_file.hpp"
#include "mesh/size_limit.hpp"
#include "point/driver.hpp"
#include "solver/run_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <omp.h>
#include <stdexcept>
#include <yaml-cpp/yaml.h>

namespace dermadyn::calibrate {
namespace {

/// The muscle of the form's variable x (one_term: alpha; stiffening: the second term's share).
material::OgdenPronyParameters muscle_at(const MuscleFitSpec& spec, double x) {
  return spec.form == MuscleForm::one_term
             ? scaled_to_point(spec.start, x, spec)
             : stiffened_to_point(spec.start, spec.stiffening_alpha, x, spec);
}

/// What the fit will cost, from its first run's model: the FE runs' size and time at the
/// first step, and that time for spec.max_runs runs.
std::string cost_line(const MuscleFitSpec& spec, const solver::Model& model) {
  const solver::RunEstimate e = solver::estimate_run(model);
  const int threads = spec.threads > 0 ? spec.threads : omp_get_max_threads();
  const double step = solver::first_step_ms(model);
  const double cycles = solver::RunEstimate::cycles(model.controls.end_time_ms, step);
  const double run_s = cycles * e.seconds_per_cycle(threads);
  return fmt::format("fit muscle: each FE run {:.0f} elements, about {:.2g} GiB, first step "
                     "{:.3g} ms: about {:.0f} cycles to t = {:g} ms, about {} on {} thread(s); "
                     "at most {} runs: about {}\n",
                     e.elements, e.memory_bytes / mesh::kGiB, step, cycles,
                     model.controls.end_time_ms, solver::readable_duration(run_s), threads,
                     spec.max_runs, solver::readable_duration(run_s * spec.max_runs));
}

/// One FE evaluation: the case with the muscle replaced, the ramp and spec.hold_ms, no fields.
MuscleFitRun evaluate(const MuscleFitSpec& spec, double x, int index, std::ostream& progress) {
  MuscleFitRun out{};
  const material::OgdenPronyParameters p = muscle_at(spec, x);
  out.alpha = p.ogden.terms.front().alpha;
  out.mu_MPa = p.ogden.terms.front().mu_MPa;
  out.share = spec.form == MuscleForm::stiffening ? x : 0.0;
  out.mu2_MPa = p.ogden.terms.size() > 1 ? p.ogden.terms[1].mu_MPa : 0.0;
  out.point_stress_MPa = point_compression_stress(p, spec.compression, spec.rate_per_s);
  const std::filesystem::path dir = spec.work_dir / fmt::format("run_{}", index);
  std::filesystem::create_directories(dir);
  const std::filesystem::path muscle = std::filesystem::absolute(dir / "muscle.yaml");
  std::ofstream(muscle) << io::material_yaml(material::OgdenProny(p));
  YAML::Node c = YAML::LoadFile(spec.case_file);
  // Material files of the case stay found: paths made absolute from the case's folder.
  const std::filesystem::path case_dir =
      std::filesystem::absolute(std::filesystem::path(spec.case_file)).parent_path();
  for (const char* key : {"material", "adipose_material"}) {
    const std::string name = c[key].as<std::string>();
    if (name.ends_with(".yaml") || name.ends_with(".yml")) {
      c[key] = (case_dir / name).lexically_normal().string();
    }
  }
  c["muscle_material"] = muscle.string();
  c["hold_ms"] = fmt::format("{}", spec.hold_ms);
  c["field_interval_ms"] = "0";
  const std::filesystem::path case_path = dir / "case.yaml";
  std::ofstream(case_path) << c << '\n';
  cases::LoadedCase loaded = cases::load_case(case_path.string());
  if (index == 0) {
    progress << cost_line(spec, loaded.run.model) << std::flush;
  }
  std::ofstream log(dir / "run.log");
  const cases::CaseOutcome o = cases::run_case(loaded, dir, spec.threads, log);
  if (o.end.reason == solver::RunEnd::Reason::failed) {
    throw std::runtime_error(
        fmt::format("muscle fit: run {} (variable {}) failed: {}", index, x, o.end.message));
  }
  out.peak_force_N = cases::summary_number(o.summary, "peak_force_N");
  out.skin_failed = cases::summary_number(o.summary, "skin_failed") == 1.0; // a JSON boolean
  out.wall_s = o.wall_s;
  progress << fmt::format("run {}: alpha {:.4g}, mu {:.4g} MPa{}, point stress {:.4g} MPa, "
                          "peak force {:.4g} N ({:.1f} s)\n",
                          index, out.alpha, out.mu_MPa,
                          spec.form == MuscleForm::stiffening
                              ? fmt::format(" + share {:.4g} (mu2 {:.4g} MPa, alpha2 {:g})",
                                            out.share, out.mu2_MPa, spec.stiffening_alpha)
                              : "",
                          out.point_stress_MPa, out.peak_force_N, out.wall_s)
           << (out.skin_failed ? "  (a skin element eroded: the peak is the intact block's)\n" : "")
           << std::flush;
  return out;
}

/// Index of the run whose peak force is nearest the target.
std::size_t nearest(const std::vector<MuscleFitRun>& runs, double target_N) {
  const auto it = std::min_element(runs.begin(), runs.end(), [&](const auto& x, const auto& y) {
    return std::abs(x.peak_force_N - target_N) < std::abs(y.peak_force_N - target_N);
  });
  return static_cast<std::size_t>(it - runs.begin());
}

} // namespace

double point_compression_stress(const material::OgdenPronyParameters& p, double compression,
                                double rate_per_s) {
  const double end_ms = compression / rate_per_s * 1.0e3;
  const point::PointRun run =
      point::run_history(material::OgdenProny(p), point::Lateral::free_uniaxial, {0.0, end_ms},
                         {1.0, 1.0 - compression}, 0.001);
  if (!run.error.empty() || run.rows.size() < 2) {
    throw std::runtime_error("muscle fit: point compression failed: " + run.error);
  }
  return run.rows.back().true_stress_MPa;
}

material::OgdenPronyParameters scaled_to_point(material::OgdenPronyParameters p, double alpha,
                                               const MuscleFitSpec& spec) {
  p.ogden.terms.front() = {1.0, alpha};
  const double unit = point_compression_stress(p, spec.compression, spec.rate_per_s);
  p.ogden.terms.front().mu_MPa = spec.target_stress_MPa / std::abs(unit);
  return p;
}

material::OgdenPronyParameters stiffened_to_point(material::OgdenPronyParameters p, double alpha2,
                                                  double share, const MuscleFitSpec& spec) {
  // The first term alone scaled to the point target; then the second term's modulus that
  // raises the pair's point stress to target / (1 - share), by secant steps (the stress is
  // affine in mu_2 but for the pair's small volume change); finally both moduli scaled by
  // (1 - share), which meets the target exactly (the stress is homogeneous of degree one in
  // the mu's) and leaves the first term alone (1 - share) of it. A term's stress is not taken
  // alone: a steep term by itself has a bulk modulus of its own that its stress rivals.
  p.ogden.terms.resize(1); // a start set's own second term is replaced, not kept
  p = scaled_to_point(p, p.ogden.terms.front().alpha, spec);
  const double target = spec.target_stress_MPa / (1.0 - share);
  const auto residual = [&](double mu2) {
    material::OgdenPronyParameters q = p;
    q.ogden.terms = {p.ogden.terms.front(), {mu2, alpha2}};
    return std::abs(point_compression_stress(q, spec.compression, spec.rate_per_s)) - target;
  };
  // A first guess from the incompressible uniaxial closed form, at the instantaneous modulus.
  const double lam = 1.0 - spec.compression;
  double m0 = -share * spec.target_stress_MPa /
              std::abs(std::pow(lam, alpha2) - std::pow(lam, -0.5 * alpha2));
  double m1 = 2.0 * m0;
  double r0 = residual(m0);
  double r1 = residual(m1);
  for (int k = 0; k < 30 && std::abs(r1) > 1e-13 * target && r1 != r0; ++k) {
    const double m2 = m1 - r1 * (m1 - m0) / (r1 - r0);
    m0 = m1;
    r0 = r1;
    m1 = m2;
    r1 = residual(m1);
  }
  p.ogden.terms = {p.ogden.terms.front(), {m1, alpha2}};
  for (material::OgdenTerm& t : p.ogden.terms) {
    t.mu_MPa *= 1.0 - share;
  }
  return p;
}

MuscleFitResult fit_muscle(const MuscleFitSpec& spec, std::ostream& progress) {
  const bool stiffening = spec.form == MuscleForm::stiffening;
  if (stiffening ? spec.start.ogden.terms.empty() : spec.start.ogden.terms.size() != 1) {
    throw std::invalid_argument(fmt::format(
        "muscle fit: expected a start set with {} Ogden term, found {}{}",
        stiffening ? "at least one" : "one", spec.start.ogden.terms.size(),
        stiffening ? ""
                   : " (fit a two-term set with --stiffening-alpha, or --start a one-term set)"));
  }
  if (!stiffening && !(spec.alpha_lo > 0.0 && spec.alpha_hi > spec.alpha_lo)) {
    throw std::invalid_argument(
        fmt::format("muscle fit: expected 0 < alpha_lo < alpha_hi, found {} and {}", spec.alpha_lo,
                    spec.alpha_hi));
  }
  if (stiffening && !(spec.stiffening_alpha < 0.0 && spec.share_lo > 0.0 &&
                      spec.share_hi > spec.share_lo && spec.share_hi < 1.0)) {
    throw std::invalid_argument(fmt::format(
        "muscle fit: expected stiffening alpha < 0 and 0 < share_lo < share_hi < 1, found {}, "
        "{} and {}",
        spec.stiffening_alpha, spec.share_lo, spec.share_hi));
  }
  if (YAML::LoadFile(spec.case_file)["setup"].as<std::string>("") != "sam-relaxation") {
    throw std::invalid_argument(
        fmt::format("muscle fit: {}: expected a sam-relaxation case (dermadyn new sam-relaxation)",
                    spec.case_file));
  }
  MuscleFitResult result;
  int index = 0;
  // The search variable: alpha, or the log of the share (spanning decades).
  const auto to_x = [&](double y) { return stiffening ? std::exp(y) : y; };
  const auto run = [&](double y) {
    result.runs.push_back(evaluate(spec, to_x(y), index++, progress));
    return result.runs.back().peak_force_N - spec.target_peak_force_N;
  };
  double a = stiffening ? std::log(spec.share_lo) : spec.alpha_lo;
  double b = stiffening ? std::log(spec.share_hi) : spec.alpha_hi;
  double fa = run(a);
  double fb = run(b);
  result.bracketed = fa * fb <= 0.0;
  // Illinois regula falsi: the end kept has its residual halved (Dowell & Jarratt 1971).
  while (result.bracketed && index < spec.max_runs) {
    const MuscleFitRun& best = result.runs[nearest(result.runs, spec.target_peak_force_N)];
    if (std::abs(best.peak_force_N - spec.target_peak_force_N) <=
        spec.tolerance * spec.target_peak_force_N) {
      break;
    }
    const double c = b - fb * (b - a) / (fb - fa);
    const double fc = run(c);
    if (fc * fb < 0.0) {
      a = b;
      fa = fb;
    } else {
      fa *= 0.5;
    }
    b = c;
    fb = fc;
  }
  result.best = nearest(result.runs, spec.target_peak_force_N);
  const MuscleFitRun& best = result.runs[result.best];
  result.converged = std::abs(best.peak_force_N - spec.target_peak_force_N) <=
                     spec.tolerance * spec.target_peak_force_N;
  result.parameters = muscle_at(spec, stiffening ? best.share : best.alpha);
  return result;
}

} // namespace dermadyn::calibrate
