#include "fit/specimens.hpp"

#include "data/corridor.hpp"
#include "data/interpolate.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <random>
#include <stdexcept>
#include <vector>

namespace dermadyn::fit {
namespace {

void check_some(const std::vector<LabCurve>& curves, const char* what) {
  if (curves.empty()) {
    throw std::invalid_argument(fmt::format("{} corridor: expected at least one curve", what));
  }
  for (const LabCurve& c : curves) {
    if (c.measure != curves.front().measure) {
      throw std::invalid_argument(fmt::format(
          "{} corridor: expected curves of one stress measure, found {} (Cauchy true_stress_MPa) "
          "and {} (true_stress_incompressible_MPa) of another",
          what, curves.front().path, c.path));
    }
  }
}

LabCurve curve_of(const std::string& path, const LabCurve& like, std::vector<double> t,
                  std::vector<double> stretch, std::vector<double> stress) {
  return {path, like.family, std::move(t), std::move(stretch), std::move(stress), {}, like.measure};
}

} // namespace

SpecimenCorridor relaxation_corridor(const std::vector<LabCurve>& curves) {
  check_some(curves, "relaxation");
  double end = curves.front().time_ms.back();
  for (const LabCurve& c : curves) {
    end = std::min(end, c.time_ms.back());
  }
  std::vector<double> t;
  for (const double v : curves.front().time_ms) {
    if (v <= end) {
      t.push_back(v);
    }
  }
  const auto n = static_cast<double>(curves.size());
  std::vector<double> stretch(t.size(), 0.0);
  std::vector<double> mean(t.size(), 0.0);
  std::vector<std::vector<double>> stress;
  for (const LabCurve& c : curves) {
    const std::vector<double> s = data::interpolate_all(c.time_ms, c.stretch, t);
    stress.push_back(data::interpolate_all(c.time_ms, c.true_stress_MPa, t));
    for (std::size_t i = 0; i < t.size(); ++i) {
      stretch[i] += s[i] / n;
      mean[i] += stress.back()[i] / n;
    }
  }
  std::vector<double> upper(t.size());
  std::vector<double> lower(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    double ss = 0.0;
    for (const std::vector<double>& s : stress) {
      ss += (s[i] - mean[i]) * (s[i] - mean[i]);
    }
    const double sd = curves.size() > 1 ? std::sqrt(ss / (n - 1.0)) : 0.0;
    upper[i] = mean[i] + sd;
    lower[i] = mean[i] - sd;
  }
  return {curve_of("relaxation-corridor-mean", curves.front(), t, stretch, mean),
          curve_of("relaxation-corridor-upper", curves.front(), t, stretch, upper),
          curve_of("relaxation-corridor-lower", curves.front(), t, stretch, lower)};
}

SpecimenCorridor tension_corridor(const std::vector<LabCurve>& curves,
                                  std::size_t points_per_part) {
  check_some(curves, "tension");
  std::vector<data::XyCurve> xy;
  for (const LabCurve& c : curves) {
    xy.push_back({c.stretch, c.true_stress_MPa, c.time_ms});
  }
  const data::Corridor k = data::arc_length_corridor(xy, points_per_part);
  const auto as_curve = [&curves](const char* path, const data::XyCurve& c) {
    return curve_of(path, curves.front(), c.t, c.x, c.y);
  };
  return {as_curve("tension-corridor-mean", k.average), as_curve("tension-corridor-upper", k.upper),
          as_curve("tension-corridor-lower", k.lower)};
}

QlvFit fit_specimens(const std::vector<LabCurve>& sr, const std::vector<LabCurve>& dt,
                     const QlvFitOptions& options, Combine combine) {
  if (combine == Combine::all) {
    return fit_qlv(sr, dt, options);
  }
  return fit_qlv({relaxation_corridor(sr).average}, {tension_corridor(dt).average}, options);
}

Uncertainty bootstrap_qlv(const std::vector<LabCurve>& sr, const std::vector<LabCurve>& dt,
                          const QlvFitOptions& options, const QlvFit& fit, int resamples,
                          std::uint64_t seed, Combine combine) {
  if (sr.size() < 3 || dt.size() < 3 || resamples < 10) {
    throw std::invalid_argument(fmt::format(
        "bootstrap over specimens: expected at least 3 relaxation and 3 tension curves and 10 "
        "resamples, found {}, {} and {}",
        sr.size(), dt.size(), resamples));
  }
  std::mt19937_64 rng(seed);
  const auto draw = [&rng](const std::vector<LabCurve>& from) {
    std::vector<LabCurve> out;
    for (std::size_t i = 0; i < from.size(); ++i) {
      out.push_back(from[rng() % from.size()]);
    }
    return out;
  };
  std::vector<std::pair<std::vector<LabCurve>, std::vector<LabCurve>>> draws;
  for (int b = 0; b < resamples; ++b) {
    std::vector<LabCurve> r = draw(sr);
    draws.emplace_back(std::move(r), draw(dt));
  }
  QlvFitOptions local = options;
  local.base = fit.parameters; // the full fit's minimum is the one start
  local.search.starts = 0;
  std::vector<std::vector<double>> samples(draws.size());
  const auto count = static_cast<std::ptrdiff_t>(draws.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::ptrdiff_t b = 0; b < count; ++b) {
    const auto i = static_cast<std::size_t>(b);
    try {
      samples[i] = fit_specimens(draws[i].first, draws[i].second, local, combine).x;
    } catch (const std::exception&) { // nothing may leave the parallel region
      samples[i].clear();
    }
  }
  std::erase_if(samples, [](const std::vector<double>& s) { return s.empty(); });
  return bootstrap_intervals(
      samples, fit.x, qlv_parameter_names(options.ogden_terms, options.prony_rates_per_s.size()),
      options.confidence);
}

} // namespace dermadyn::fit
