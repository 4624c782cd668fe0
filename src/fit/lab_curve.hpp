#pragma once
/// @file lab_curve.hpp
/// A measured (or synthetic) uniaxial lab curve: the loading history (time, stretch) that the
/// fit replays through the material-point driver, and the true stress to match.

#include "material/material.hpp"

#include <string>
#include <vector>

namespace dermadyn::fit {

enum class Family { relaxation, tension, compression };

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
  /// The weight of point i.
  [[nodiscard]] double weight_of(std::size_t i) const { return weight.empty() ? 1.0 : weight[i]; }
};

/// Curves of more points than this are thinned before a fit (thinned()).
inline constexpr std::size_t kThinAbove = 2000;

/// The points of `curve` its piecewise-linear interpolation needs to keep every dropped point
/// within `fraction` of the curve's stretch range (in stretch) and of its largest |stress| (in
/// stress) (data::thin), with their weights; `curve` itself when it has at most kThinAbove
/// points or `fraction` is 0.
[[nodiscard]] LabCurve thinned(const LabCurve& curve, double fraction);

/// Reads a CSV with the point driver's columns `time_ms,stretch,true_stress_MPa` (others are
/// ignored). Time must increase; the first row must be at stretch 1 (the unloaded specimen);
/// times are shifted to start at 0. Throws io::InputError naming file, line and column.
[[nodiscard]] LabCurve read_lab_curve(const std::string& path, Family family);

/// The axial true stress of `material` replayed along the curve's history (uniaxial: lateral
/// stresses solved to zero), one value per point; shorter if the law cannot follow the path.
[[nodiscard]] std::vector<double> replay(const material::Material& material, const LabCurve& curve);

/// Normalised root-mean-square error RMSE / mean(|reference|) over the common points (the
/// reference data's N-RMSE); +inf when the model stopped early.
[[nodiscard]] double nrmse(const std::vector<double>& model, const std::vector<double>& reference);

/// The points of `curve` up to and including index `last` (with their weights).
[[nodiscard]] LabCurve truncated(const LabCurve& curve, std::size_t last);

} // namespace dermadyn::fit
