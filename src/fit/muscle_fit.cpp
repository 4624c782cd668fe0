#include "fit/muscle_fit.hpp"

#include "io/case_runner.hpp"
#include "io/material_file.hpp"
#include "point/driver.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <yaml-cpp/yaml.h>

namespace dermadyn::fit {
namespace {

/// One FE evaluation: the case with the muscle replaced, ramp only, no fields.
MuscleFitRun evaluate(const MuscleFitSpec& spec, double alpha, int index, std::ostream& progress) {
  MuscleFitRun out{};
  const material::OgdenPronyParameters p = scaled_to_point(spec.start, alpha, spec);
  out.alpha = alpha;
  out.mu_MPa = p.ogden.terms.front().mu_MPa;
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
  c["hold_ms"] = "0";
  c["field_interval_ms"] = "0";
  const std::filesystem::path case_path = dir / "case.yaml";
  std::ofstream(case_path) << c << '\n';
  io::LoadedCase loaded = io::load_case(case_path.string());
  std::ofstream log(dir / "run.log");
  const io::CaseOutcome o = io::run_case(loaded, dir, spec.threads, log);
  if (o.end.reason == solver::RunEnd::Reason::failed) {
    throw std::runtime_error(
        fmt::format("muscle fit: run {} (alpha {}) failed: {}", index, alpha, o.end.message));
  }
  std::ifstream summary(dir / "summary.json");
  out.peak_force_N = nlohmann::json::parse(summary).at("peak_force_N").get<double>();
  out.wall_s = o.wall_s;
  progress << fmt::format("run {}: alpha {:.4g}, mu {:.4g} MPa, point stress {:.4g} MPa, peak "
                          "force {:.4g} N ({:.1f} s)\n",
                          index, alpha, out.mu_MPa, out.point_stress_MPa, out.peak_force_N,
                          out.wall_s);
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

MuscleFitResult fit_muscle(const MuscleFitSpec& spec, std::ostream& progress) {
  if (spec.start.ogden.terms.size() != 1) {
    throw std::invalid_argument(
        fmt::format("muscle fit: expected a start set with one Ogden term, found {}",
                    spec.start.ogden.terms.size()));
  }
  if (!(spec.alpha_lo > 0.0 && spec.alpha_hi > spec.alpha_lo)) {
    throw std::invalid_argument(
        fmt::format("muscle fit: expected 0 < alpha_lo < alpha_hi, found {} and {}", spec.alpha_lo,
                    spec.alpha_hi));
  }
  if (YAML::LoadFile(spec.case_file)["setup"].as<std::string>("") != "sam-relaxation") {
    throw std::invalid_argument(
        fmt::format("muscle fit: {}: expected a sam-relaxation case (dermadyn new sam-relaxation)",
                    spec.case_file));
  }
  MuscleFitResult result;
  int index = 0;
  const auto run = [&](double alpha) {
    result.runs.push_back(evaluate(spec, alpha, index++, progress));
    return result.runs.back().peak_force_N - spec.target_peak_force_N;
  };
  double a = spec.alpha_lo;
  double b = spec.alpha_hi;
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
  result.parameters = scaled_to_point(spec.start, best.alpha, spec);
  return result;
}

} // namespace dermadyn::fit
