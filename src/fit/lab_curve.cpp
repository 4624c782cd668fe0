#include "fit/lab_curve.hpp"

#include "data/noise_sd.hpp"
#include "data/thin.hpp"
#include "io/input_error.hpp"
#include "io/table_csv.hpp"
#include "point/driver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <limits>

namespace dermadyn::fit {

namespace {

/// The record's errors its file declares in '#' lines of the form `key: value`.
data::RecordScaleErrors record_errors(const io::Table& t) {
  data::RecordScaleErrors e;
  for (const auto& [text, line] : t.comments) {
    for (const auto& [key, field] : data::kRecordScaleErrorKeys) {
      const std::string prefix = std::string(key) + ":";
      if (text.rfind(prefix, 0) != 0) {
        continue;
      }
      const std::string found = text.substr(prefix.size());
      char* end = nullptr;
      double& value = e.*field;
      value = std::strtod(found.c_str(), &end);
      if (end == found.c_str() || end[std::strspn(end, " \t")] != '\0' || !(value >= 0.0) ||
          !(value < 1.0)) {
        throw io::InputError(t.path, line, std::string(key),
                             "a relative standard deviation from 0 to below 1", "'" + found + "'");
      }
    }
  }
  return e;
}

} // namespace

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
  c.errors = record_errors(t);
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

/// Centred means over 17 samples (fewer at the ends).
std::vector<double> moving_mean(const std::vector<double>& v) {
  const std::size_t n = v.size();
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    prefix[i + 1] = prefix[i] + v[i];
  }
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i >= 8 ? i - 8 : 0;
    const std::size_t hi = std::min(n - 1, i + 8);
    out[i] = (prefix[hi + 1] - prefix[lo]) / static_cast<double>(hi - lo + 1);
  }
  return out;
}

/// A window's mean of a curved signal is not its value at the mean time: f(t) + f'' var(t) / 2
/// (a decay's start, convex, reads high by up to a noise SD at the thinning's 3-SD bound, and
/// the same way at every hold: 10 seeds of noisy stress put g_3 0.7 %, 3.5 SEs, above its true
/// value). Each mean whose neighbours are means too takes off f'' var(t) / 2, with f'' the
/// second divided difference of the three means (the uncorrected ones), in both channels.
void remove_curvature_bias(LabCurve& c, const std::vector<double>& time_variance) {
  const std::vector<double>& t = c.time_ms;
  for (std::vector<double>* v : {&c.stretch, &c.true_stress_MPa}) {
    const std::vector<double> y = *v;
    for (std::size_t s = 2; s + 2 < t.size(); ++s) {
      const double left = (y[s] - y[s - 1]) / (t[s] - t[s - 1]);
      const double right = (y[s + 1] - y[s]) / (t[s + 1] - t[s]);
      const double curvature = 2.0 * (right - left) / (t[s + 1] - t[s - 1]);
      (*v)[s] -= 0.5 * curvature * time_variance[s];
    }
  }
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
  const double stretch_bound = fraction * std::max(*hi - *lo, 1e-12);
  const double stress_bound = fraction * std::max(peak, 1e-12);
  const bool noisy = record && (3.0 * data::noise_sd(curve.stretch) > stretch_bound ||
                                3.0 * data::noise_sd(curve.true_stress_MPa) > stress_bound);
  // A noisy record is thinned on its moving means (the points go where the signal bends, not
  // where a sample's noise crosses the bound, which biased the means), within 3 noise SDs of
  // those means.
  const std::vector<double> stretch = noisy ? moving_mean(curve.stretch) : curve.stretch;
  const std::vector<double> stress =
      noisy ? moving_mean(curve.true_stress_MPa) : curve.true_stress_MPa;
  const double stretch_tol = std::max(stretch_bound, noisy ? 3.0 * data::noise_sd(stretch) : 0.0);
  const double stress_tol = std::max(stress_bound, noisy ? 3.0 * data::noise_sd(stress) : 0.0);
  const std::vector<std::size_t> kept =
      data::thin(curve.time_ms, {{&stretch, stretch_tol}, {&stress, stress_tol}});
  LabCurve c{curve.path, curve.family, {}, {}, {}, {}, curve.measure, curve.errors};
  std::vector<double> time_variance(kept.size(), 0.0); // of each mean's samples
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
    double spread = 0.0;
    for (std::size_t i = first; i <= last; ++i) {
      spread += (curve.time_ms[i] - c.time_ms.back()) * (curve.time_ms[i] - c.time_ms.back());
    }
    time_variance[s] = spread / static_cast<double>(last - first + 1);
  }
  if (noisy) {
    remove_curvature_bias(c, time_variance);
  }
  return c;
}

} // namespace dermadyn::fit
