#pragma once
/// @file lab_curve.hpp
/// A measured (or synthetic) uniaxial lab curve: the loading history (time, stretch) that the
/// fit replays through the material-point driver, and the true stress to match.

#include "data/reduce.hpp"
#include "material/material.hpp"

#include <string>
#include <vector>

namespace dermadyn::fit {

enum class Family { relaxation, tension, compression };

/// What a curve's stress is: the axial Cauchy stress (force over the current section: the point
/// driver's true_stress_MPa), or force times stretch over the original section, F lambda / A0
/// (the lab's "true stress" under an assumed constant volume: `dermadyn data reduce`'s
/// true_stress_incompressible_MPa). The law is compressible (nu 0.435: J = 1.05 at lam 1.47), so
/// the two differ by J, and the replay gives the model's stress in the curve's own measure
/// (sigma, or sigma J = P lambda).
enum class StressMeasure { cauchy, incompressible };

struct LabCurve {
  std::string path;
  Family family;
  std::vector<double> time_ms; ///< from 0
  std::vector<double> stretch; ///< from 1
  std::vector<double> true_stress_MPa;
  /// The samples of the record each point stands for once thinned (half the gap, in samples,
  /// to each kept neighbour): the fit's sums weight each point by it, so that they stay sums
  /// over the record. Empty: every point is one sample.
  std::vector<double> weight = {};
  StressMeasure measure = StressMeasure::cauchy;
  /// The errors its record carries whole, as its file declares them (0: not declared).
  data::RecordScaleErrors errors = {};
  /// The weight of point i.
  [[nodiscard]] double weight_of(std::size_t i) const { return weight.empty() ? 1.0 : weight[i]; }
};

/// Curves of more points than this are thinned before a fit (thinned()).
inline constexpr std::size_t kThinAbove = 2000;

/// The points of `curve` its piecewise-linear interpolation needs to keep every dropped point
/// within `fraction` of the curve's stretch range (in stretch) and of its largest |stress| (in
/// stress) (data::thin), with their weights. A uniformly sampled curve (a lab's record) whose
/// noise (data::noise_sd) is more than a third of a bound is noisy: it is thinned on its
/// 17-sample moving means, within 3 noise SDs of those means where that is more (so that the
/// points go where the signal bends, not where a sample's noise crosses the bound), and each
/// point but the first and last is the mean (time, stretch, stress) of the samples it stands
/// for, less its curvature bias f'' var(t) / 2, so that their noise averages out; a clean
/// record, and a curve of uneven steps (a model's output), keeps its samples as they are. `curve`
/// itself when it has at most kThinAbove points or `fraction` is 0.
[[nodiscard]] LabCurve thinned(const LabCurve& curve, double fraction);

/// Reads a CSV with the point driver's columns `time_ms,stretch,true_stress_MPa` (others are
/// ignored), or `time_ms,stretch,true_stress_incompressible_MPa` (`dermadyn data reduce`'s: the
/// curve's measure is then StressMeasure::incompressible). Time must increase; the first row must
/// be at stretch 1 (the unloaded specimen); times are shifted to start at 0. The '#' lines above
/// the header may declare the record's errors (data::kRecordScaleErrorKeys: `# stress_scale_sd:
/// 0.003`, a relative SD, 0 or more); other comments are ignored. Throws io::InputError naming
/// file, line and column (or key).
[[nodiscard]] LabCurve read_lab_curve(const std::string& path, Family family);

/// The axial stress of `material` replayed along the curve's history (uniaxial: lateral
/// stresses solved to zero), in the curve's measure (Cauchy sigma, or sigma J), one per point;
/// shorter if the law cannot follow the path.
[[nodiscard]] std::vector<double> replay(const material::Material& material, const LabCurve& curve);

/// Normalised root-mean-square error RMSE / mean(|reference|) over the common points (the
/// reference data's N-RMSE); +inf when the model stopped early.
[[nodiscard]] double nrmse(const std::vector<double>& model, const std::vector<double>& reference);

/// The points of `curve` up to and including index `last` (with their weights).
[[nodiscard]] LabCurve truncated(const LabCurve& curve, std::size_t last);

} // namespace dermadyn::fit
