#pragma once
/// @file reduce.hpp
/// Raw tension records to stress-stretch curves, as the source's ch. 3 reduced its dogbone
/// tests: force from the load cell and either the crosshead (grip) displacement or two tracked
/// gauge markers, the specimen's gauge length, width and thickness; the load cell and the
/// displacement low-passed by one zero-phase filter (so neither lags the other); stretch,
/// engineering and true stress. Units mm, ms, N, MPa (the reader converts declared units).

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace dermadyn::data {

/// A specimen's reference geometry.
struct SpecimenGeometry {
  double gauge_length_mm = 0.0; ///< crosshead records: the length the stretch is taken over
  double width_mm = 0.0;
  double thickness_mm = 0.0;
  /// The SDs of those measurements (a caliper's, a thickness gauge's), 0 where not declared:
  /// errors common to the whole record, which the fit propagates (fit/record_errors.hpp).
  double gauge_length_sd_mm = 0.0;
  double width_sd_mm = 0.0;
  double thickness_sd_mm = 0.0;
};

/// A raw record: time, force and either a displacement or two marker positions per sample.
/// Marker positions may be NaN (a tracking dropout); everything else is finite.
struct RawRecord {
  std::vector<double> time_ms;
  std::vector<double> force_N;
  std::vector<double> displacement_mm; ///< crosshead travel from the start (or empty)
  std::vector<double> marker_a_mm;     ///< marker positions along the pull (or empty)
  std::vector<double> marker_b_mm;
};

/// The low pass applied to force and displacement alike (zero phase).
struct ReduceFilter {
  enum class Kind { none, cfc, butterworth };
  Kind kind = Kind::none;
  int cfc_class = 0;      ///< SAE J211 channel class (60, 180, 600, 1000)
  int order = 0;          ///< Butterworth poles in effect (even: order/2 each way)
  double cutoff_hz = 0.0; ///< Butterworth -3 dB point
};

struct ReduceOptions {
  ReduceFilter filter;
  /// Longest marker dropout (NaN run, in samples) bridged by linear interpolation; longer ones,
  /// and any at the record's ends, are refused.
  std::size_t max_dropout_samples = 25;
  /// Consecutive samples at the record's largest force that count as a clipped load cell.
  std::size_t clip_samples = 3;
};

/// What the reduction changed in the record, each said in a line.
struct ReduceNote {
  std::size_t first_row; ///< 0-based data rows
  std::size_t last_row;
  std::string what;
};

struct ReducedCurve {
  std::vector<double> time_ms;
  std::vector<double> stretch; ///< current over initial gauge length
  std::vector<double> force_N; ///< filtered
  std::vector<double> eng_stress_MPa;
  std::vector<double> true_stress_MPa; ///< force over the current section, incompressible
  double initial_gauge_mm = 0.0;       ///< the length the stretch is taken over (marker_gauge())
  double initial_gauge_sd_mm = 0.0;    ///< its standard error (declared, for a crosshead)
  std::size_t rest_samples = 0;        ///< markers: the samples of the record's rest, at stretch 1
  std::vector<ReduceNote> notes;
};

/// The markers' gauge length and its standard error.
struct MarkerGauge {
  double length_mm;
  double sd_mm;
  std::size_t rest_samples; ///< 0: no rest found
};

/// The gauge length from the markers' raw separation (dropouts bridged) and the same filtered:
/// - a record that starts at rest (16 samples or more before the filtered separation moves
///   5 noise SDs from its first value, less the filter's spread, `guard` samples): the mean
///   raw separation over the rest, with SE = its SD / sqrt(samples) (tracking noise
///   uncorrelated from frame to frame);
/// - otherwise the filtered separation at the first sample, with SE = the raw separation's
///   noise SD (a zero-phase filter with odd extension keeps the end sample's noise).
/// The noise SD is data::noise_sd of the raw separation.
[[nodiscard]] MarkerGauge marker_gauge(const std::vector<double>& raw,
                                       const std::vector<double>& filtered, std::size_t guard);

/// The relative SDs of the errors a record carries whole, each a measurement made once (GUM
/// type B), 0 where not known: `data reduce` writes them as '#' lines above a curve's header
/// (`# stretch_scale_sd: 0.00035`, kRecordScaleErrorKeys), and the fit reads them back
/// (fit::LabCurve::errors) and propagates them (fit/record_errors.hpp).
struct RecordScaleErrors {
  double stretch_scale_sd = 0.0;   ///< lambda read as lambda (1 + e): the markers' gauge length
  double extension_scale_sd = 0.0; ///< lambda - 1 read as (lambda - 1)(1 + e): a set gauge length
  double stress_scale_sd = 0.0;    ///< stress read as stress (1 + e): the section (w t)
};

/// Each error's key, as a curve file's '#' lines and metrics.json name it, and its field.
inline constexpr std::array<std::pair<std::string_view, double RecordScaleErrors::*>, 3>
    kRecordScaleErrorKeys{{{"stretch_scale_sd", &RecordScaleErrors::stretch_scale_sd},
                           {"extension_scale_sd", &RecordScaleErrors::extension_scale_sd},
                           {"stress_scale_sd", &RecordScaleErrors::stress_scale_sd}}};

/// The record's errors: the gauge length's SE over its length (as a scale of the stretch,
/// markers, or of the extension lambda - 1, crosshead) and the section's,
/// hypot(sd_w / w, sd_t / t).
[[nodiscard]] RecordScaleErrors record_scale_errors(const ReducedCurve& curve,
                                                    const SpecimenGeometry& geometry, bool markers);

/// A bad record: `row` is the 0-based data row the problem starts at (the reader adds the
/// file and its line).
class RecordError : public std::runtime_error {
public:
  RecordError(std::size_t first_row, const std::string& what)
      : std::runtime_error(what), row(first_row) {}
  std::size_t row;
};

/// Bridges the NaN runs of `values` (at most `max_run` samples, not at an end) by linear
/// interpolation in `time_ms`; returns a note per run bridged. Throws RecordError for a longer
/// run or one at an end.
std::vector<ReduceNote> bridge_dropouts(const std::vector<double>& time_ms,
                                        std::vector<double>& values, std::size_t max_run,
                                        const std::string& name);

/// Throws RecordError when the largest |force| is held for `samples` or more consecutive
/// samples (a load cell at the end of its range: the peak is not in the record).
void refuse_clipped(const std::vector<double>& force_N, std::size_t samples);

/// Reduces `record` (time strictly increasing, uniformly sampled when filtered, at least three
/// samples) of a specimen of `geometry`. Stretch: crosshead, 1 + d / gauge_length_mm; markers,
/// (b - a) over marker_gauge() (exactly 1 over the rest). Engineering stress F / (w t); true stress
/// F lambda / (w t) (the volume kept, as the skin laws' near-incompressibility has it).
/// Throws RecordError for dropouts it cannot bridge, a clipped load cell, a filter the sample
/// rate cannot carry (a cut-off at or above the Nyquist frequency), and a geometry or gauge
/// that is not positive.
[[nodiscard]] ReducedCurve reduce(RawRecord record, const SpecimenGeometry& geometry,
                                  const ReduceOptions& options);

} // namespace dermadyn::data
