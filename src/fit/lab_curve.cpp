#include "fit/lab_curve.hpp"

#include "data/thin.hpp"
#include "io/input_error.hpp"
#include "io/table_csv.hpp"
#include "point/driver.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <limits>

namespace dermadyn::fit {

LabCurve read_lab_curve(const std::string& path, Family family) {
  const io::Table t = io::read_table(path, {{"time_ms", "stretch"}, "time_ms", 3});
  const bool cauchy = t.has("true_stress_MPa");
  if (!cauchy && !t.has("true_stress_incompressible_MPa")) {
    throw io::InputError(path, 1, "true_stress_MPa",
                         "a column 'true_stress_MPa' (axial Cauchy stress) or "
                         "'true_stress_incompressible_MPa' (F lambda / A0, as dermadyn data reduce "
                         "writes)",
                         fmt::format("columns {}", fmt::join(t.names, ", ")));
  }
  LabCurve c{path, family, t.column("time_ms"), t.column("stretch"),
             t.column(cauchy ? "true_stress_MPa" : "true_stress_incompressible_MPa")};
  c.measure = cauchy ? StressMeasure::cauchy : StressMeasure::incompressible;
  if (std::abs(c.stretch.front() - 1.0) > 1e-9) {
    throw io::InputError(path, 2, "stretch", "the first row at stretch 1 (the unloaded specimen)",
                         fmt::format("{}", c.stretch.front()));
  }
  c.stretch.front() = 1.0;
  const double t0 = c.time_ms.front();
  for (double& t : c.time_ms) {
    t -= t0;
  }
  for (std::size_t i = 0; i < c.stretch.size(); ++i) {
    if (!(c.stretch[i] > 0.0)) {
      throw io::InputError(path, static_cast<int>(i) + 2, "stretch", "a positive stretch",
                           fmt::format("{}", c.stretch[i]));
    }
  }
  return c;
}

std::vector<double> replay(const material::Material& material, const LabCurve& curve) {
  const point::PointRun run =
      point::run_history(material, point::Lateral::free_uniaxial, curve.time_ms, curve.stretch);
  std::vector<double> stress;
  if (!run.error.empty()) {
    return stress; // the law could not follow the history
  }
  const bool cauchy = curve.measure == StressMeasure::cauchy;
  for (const point::PointRow& r : run.rows) {
    stress.push_back(cauchy ? r.true_stress_MPa : r.true_stress_MPa * r.J);
  }
  return stress;
}

double nrmse(const std::vector<double>& model, const std::vector<double>& reference) {
  if (model.size() < reference.size() || reference.empty()) {
    return std::numeric_limits<double>::infinity();
  }
  double sse = 0.0;
  double mean = 0.0;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    sse += (model[i] - reference[i]) * (model[i] - reference[i]);
    mean += std::abs(reference[i]);
  }
  const auto n = static_cast<double>(reference.size());
  return std::sqrt(sse / n) / (mean / n);
}

namespace {

/// A record's noise SD from its second differences at lag L, robustly: 1.4826 median
/// |v[i+L] - 2 v[i] + v[i-L]| / sqrt 6 (noise of SD s, uncorrelated at lag L, gives such
/// differences of SD s sqrt 6; a smooth signal's are near 0). The larger of lags 1 and 16, as a
/// filtered record's noise is correlated over a few samples and its lag-1 differences small.
double noise_sd(const std::vector<double>& v) {
  double sd = 0.0;
  for (const std::size_t lag : {std::size_t{1}, std::size_t{16}}) {
    if (v.size() < 2 * lag + 1) {
      continue;
    }
    std::vector<double> d2(v.size() - 2 * lag);
    for (std::size_t i = 0; i < d2.size(); ++i) {
      d2[i] = std::abs(v[i + 2 * lag] - 2.0 * v[i + lag] + v[i]);
    }
    const auto mid = d2.begin() + static_cast<std::ptrdiff_t>(d2.size() / 2);
    std::nth_element(d2.begin(), mid, d2.end());
    sd = std::max(sd, 1.4826 * *mid / std::sqrt(6.0));
  }
  return sd;
}

/// Steps of one size (within 1 %): a sampled record, not a model's output.
bool uniformly_sampled(const std::vector<double>& t) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    lo = std::min(lo, t[i] - t[i - 1]);
    hi = std::max(hi, t[i] - t[i - 1]);
  }
  return t.size() > 2 && hi <= 1.01 * lo;
}

} // namespace

LabCurve truncated(const LabCurve& curve, std::size_t last) {
  LabCurve c = curve;
  const std::size_t n = std::min(last + 1, curve.time_ms.size());
  c.time_ms.resize(n);
  c.stretch.resize(n);
  c.true_stress_MPa.resize(n);
  if (!c.weight.empty()) {
    c.weight.resize(n);
  }
  return c;
}

LabCurve thinned(const LabCurve& curve, double fraction) {
  const std::size_t n = curve.time_ms.size();
  if (n <= kThinAbove || !(fraction > 0.0)) {
    return curve;
  }
  const auto [lo, hi] = std::minmax_element(curve.stretch.begin(), curve.stretch.end());
  double peak = 0.0;
  for (const double s : curve.true_stress_MPa) {
    peak = std::max(peak, std::abs(s));
  }
  // A lab's record (uniformly sampled): a bound below its noise would keep every sample, so
  // each is at least 3 noise SDs, and where the noise set a bound each kept point is the mean
  // of the samples it stands for. A clean record, and a model's output (non-uniform steps), is
  // kept as sampled: a mean over a window that spans a ramp's end moves the loading path (the
  // 1.2 M-row bench's N-RMSE went from 2.6 to 4.0 % with means everywhere).
  const bool record = uniformly_sampled(curve.time_ms);
  const double stretch_floor = record ? 3.0 * noise_sd(curve.stretch) : 0.0;
  const double stress_floor = record ? 3.0 * noise_sd(curve.true_stress_MPa) : 0.0;
  const double stretch_bound = fraction * std::max(*hi - *lo, 1e-12);
  const double stress_bound = fraction * std::max(peak, 1e-12);
  const bool noisy = stretch_floor > stretch_bound || stress_floor > stress_bound;
  const double stretch_tol = std::max(stretch_bound, stretch_floor);
  const double stress_tol = std::max(stress_bound, stress_floor);
  const std::vector<std::size_t> kept = data::thin(
      curve.time_ms, {{&curve.stretch, stretch_tol}, {&curve.true_stress_MPa, stress_tol}});
  LabCurve c{curve.path, curve.family, {}, {}, {}, {}, curve.measure};
  for (std::size_t s = 0; s < kept.size(); ++s) {
    const std::size_t k = kept[s];
    const double before = s == 0 ? 0.5 : 0.5 * double(k - kept[s - 1]);
    const double after = s + 1 == kept.size() ? 0.5 : 0.5 * double(kept[s + 1] - k);
    c.weight.push_back(before + after);             // the weights sum to the record's n points
    if (!noisy || s == 0 || s + 1 == kept.size()) { // the ends as recorded (the first unloaded)
      c.time_ms.push_back(curve.time_ms[k]);
      c.stretch.push_back(curve.stretch[k]);
      c.true_stress_MPa.push_back(curve.true_stress_MPa[k]);
      continue;
    }
    // The mean of the samples the point stands for, so that their noise averages out.
    const std::size_t first = (kept[s - 1] + k) / 2 + 1;
    const std::size_t last = (k + kept[s + 1]) / 2;
    const auto mean = [&](const std::vector<double>& v) {
      double sum = 0.0;
      for (std::size_t i = first; i <= last; ++i) {
        sum += v[i];
      }
      return sum / static_cast<double>(last - first + 1);
    };
    c.time_ms.push_back(mean(curve.time_ms));
    c.stretch.push_back(mean(curve.stretch));
    c.true_stress_MPa.push_back(mean(curve.true_stress_MPa));
  }
  return c;
}

} // namespace dermadyn::fit
