#include "data/reduce.hpp"

#include "data/butterworth.hpp"
#include "data/cfc_filter.hpp"
#include "data/noise_sd.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace dermadyn::data {
namespace {

/// The sample rate of a uniformly sampled record (the reader checks the sampling).
double sample_rate_hz(const std::vector<double>& time_ms) {
  return 1000.0 * double(time_ms.size() - 1) / (time_ms.back() - time_ms.front());
}

std::vector<double> low_pass(const std::vector<double>& x, double fs_hz, const ReduceFilter& f) {
  switch (f.kind) {
  case ReduceFilter::Kind::cfc:
    return cfc_filter(x, fs_hz, parse_cfc(f.cfc_class));
  case ReduceFilter::Kind::butterworth:
    return zero_phase_lowpass(x, fs_hz, f.order, f.cutoff_hz);
  default:
    return x;
  }
}

/// The samples a filter spreads a change over: a period of its cut-off (the CFC pair's -3 dB
/// point is 1.667 CFC Hz); 1 without a filter.
std::size_t filter_spread(double fs_hz, const ReduceFilter& f) {
  switch (f.kind) {
  case ReduceFilter::Kind::cfc:
    return static_cast<std::size_t>(std::ceil(fs_hz / (1.667 * f.cfc_class)));
  case ReduceFilter::Kind::butterworth:
    return static_cast<std::size_t>(std::ceil(fs_hz / f.cutoff_hz));
  default:
    return 1;
  }
}

void refuse_geometry(const SpecimenGeometry& g, bool markers) {
  if (!(g.width_mm > 0.0) || !(g.thickness_mm > 0.0) || (!markers && !(g.gauge_length_mm > 0.0))) {
    throw RecordError{
        0, fmt::format("the specimen's {} must be positive (found {}, {}, {} mm)",
                       markers ? "width and thickness" : "gauge length, width and thickness",
                       g.gauge_length_mm, g.width_mm, g.thickness_mm)};
  }
}

} // namespace

std::vector<ReduceNote> bridge_dropouts(const std::vector<double>& time_ms,
                                        std::vector<double>& values, std::size_t max_run,
                                        const std::string& name) {
  std::vector<ReduceNote> notes;
  const std::size_t n = values.size();
  std::size_t i = 0;
  while (i < n) {
    if (!std::isnan(values[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && std::isnan(values[j])) {
      ++j;
    }
    const std::size_t run = j - i;
    if (i == 0 || j == n) {
      throw RecordError{i, fmt::format("{} is missing (NaN) for {} samples at the {} of the "
                                       "record, where no interpolation can bridge it; cut the "
                                       "record to where the marker is tracked",
                                       name, run, i == 0 ? "start" : "end")};
    }
    if (run > max_run) {
      throw RecordError{i, fmt::format("{} is missing (NaN) for {} samples ({} ms), more than "
                                       "the {} bridged by interpolation",
                                       name, run, time_ms[j] - time_ms[i - 1], max_run)};
    }
    const double t0 = time_ms[i - 1];
    const double t1 = time_ms[j];
    for (std::size_t k = i; k < j; ++k) {
      const double w = (time_ms[k] - t0) / (t1 - t0);
      values[k] = values[i - 1] + w * (values[j] - values[i - 1]);
    }
    notes.push_back(
        {i, j - 1,
         fmt::format("{} dropout of {} samples bridged by linear interpolation", name, run)});
    i = j;
  }
  return notes;
}

void refuse_clipped(const std::vector<double>& force_N, std::size_t samples) {
  double peak = 0.0;
  for (const double f : force_N) {
    peak = std::max(peak, std::abs(f));
  }
  if (!(peak > 0.0)) {
    return;
  }
  std::size_t run = 0;
  for (std::size_t i = 0; i < force_N.size(); ++i) {
    run = std::abs(force_N[i]) == peak ? run + 1 : 0;
    if (run >= samples) {
      throw RecordError{i + 1 - run,
                        fmt::format("the load cell reads its largest value, {} N, for {} or more "
                                    "samples in a row: clipped at the end of its range, so the "
                                    "peak force is not in the record",
                                    peak, samples)};
    }
  }
}

MarkerGauge marker_gauge(const std::vector<double>& raw, const std::vector<double>& filtered,
                         std::size_t guard) {
  const double noise = noise_sd(raw);
  std::size_t onset = 0;
  while (onset < filtered.size() && std::abs(filtered[onset] - filtered.front()) <= 5.0 * noise) {
    ++onset;
  }
  const std::size_t rest = onset > guard ? onset - guard : 0;
  if (rest < 16) {
    return {filtered.front(), noise, 0};
  }
  double mean = 0.0;
  for (std::size_t i = 0; i < rest; ++i) {
    mean += raw[i];
  }
  mean /= static_cast<double>(rest);
  double ss = 0.0;
  for (std::size_t i = 0; i < rest; ++i) {
    ss += (raw[i] - mean) * (raw[i] - mean);
  }
  const auto m = static_cast<double>(rest);
  return {mean, std::sqrt(ss / (m - 1.0) / m), rest};
}

RecordScaleErrors record_scale_errors(const ReducedCurve& c, const SpecimenGeometry& g,
                                      bool markers) {
  RecordScaleErrors e;
  (markers ? e.stretch_scale_sd : e.extension_scale_sd) =
      c.initial_gauge_sd_mm / c.initial_gauge_mm;
  e.stress_scale_sd = std::hypot(g.width_sd_mm / g.width_mm, g.thickness_sd_mm / g.thickness_mm);
  return e;
}

ReducedCurve reduce(RawRecord record, const SpecimenGeometry& geometry,
                    const ReduceOptions& options) {
  const bool markers = record.displacement_mm.empty();
  refuse_geometry(geometry, markers);
  const std::size_t n = record.time_ms.size();
  if (n < 3) {
    throw RecordError{0, fmt::format("a record needs at least 3 samples, found {}", n)};
  }
  ReducedCurve out;
  refuse_clipped(record.force_N, options.clip_samples);
  std::vector<double> length; // crosshead: travel; markers: their separation
  if (markers) {
    for (auto* m : {&record.marker_a_mm, &record.marker_b_mm}) {
      const std::string name = m == &record.marker_a_mm ? "marker a" : "marker b";
      const std::vector<ReduceNote> notes =
          bridge_dropouts(record.time_ms, *m, options.max_dropout_samples, name);
      out.notes.insert(out.notes.end(), notes.begin(), notes.end());
    }
    length.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      length[i] = record.marker_b_mm[i] - record.marker_a_mm[i];
    }
  } else {
    length = record.displacement_mm;
  }
  const std::vector<double> raw_length = markers ? length : std::vector<double>{};
  const double fs = sample_rate_hz(record.time_ms);
  try {
    out.force_N = low_pass(record.force_N, fs, options.filter);
    length = low_pass(length, fs, options.filter);
  } catch (const std::invalid_argument& e) { // a filter the sampling cannot carry
    throw RecordError{0, fmt::format("the record, sampled at {:.6g} Hz, cannot be filtered so: {}",
                                     fs, e.what())};
  }
  const MarkerGauge g = markers
                            ? marker_gauge(raw_length, length, filter_spread(fs, options.filter))
                            : MarkerGauge{geometry.gauge_length_mm, geometry.gauge_length_sd_mm, 0};
  const double gauge = g.length_mm;
  if (!(gauge > 0.0)) {
    throw RecordError{0, fmt::format("the markers' separation at the first sample must be "
                                     "positive (marker b beyond marker a), found {} mm",
                                     gauge)};
  }
  out.initial_gauge_mm = gauge;
  out.initial_gauge_sd_mm = g.sd_mm;
  out.rest_samples = g.rest_samples;
  if (g.rest_samples > 0) {
    out.notes.push_back({0, g.rest_samples - 1,
                         fmt::format("the markers at rest: the gauge length, {:.6g} mm (SE {:.2g} "
                                     "mm), is their mean separation here, and the stretch 1",
                                     gauge, g.sd_mm)});
  }
  const double area = geometry.width_mm * geometry.thickness_mm;
  out.time_ms = std::move(record.time_ms);
  out.stretch.resize(n);
  out.eng_stress_MPa.resize(n);
  out.true_stress_MPa.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.stretch[i] = !markers             ? 1.0 + length[i] / gauge
                     : i < g.rest_samples ? 1.0
                                          : length[i] / gauge;
    out.eng_stress_MPa[i] = out.force_N[i] / area;
    out.true_stress_MPa[i] = out.eng_stress_MPa[i] * out.stretch[i];
  }
  return out;
}

} // namespace dermadyn::data
