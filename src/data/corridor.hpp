#pragma once
/// @file corridor.hpp
/// Average, upper and lower bound curves of a set of stress-stretch curves by arc-length
/// normalisation with a pivot at the UTS.

#include <cstddef>
#include <vector>

namespace dermadyn::data {

/// One curve (x = stretch, y = engineering stress); x need not be monotonic.
struct XyCurve {
  std::vector<double> x;
  std::vector<double> y;
  /// A channel carried along (e.g. time): resampled at the same arc-length points and averaged,
  /// but not part of the arc length; empty: none (it must be empty for every curve or none).
  std::vector<double> t = {};
};

/// The corridor, point by point: the resampled curves' mean, standard deviations (sample,
/// n - 1; zero for a single curve) and bounds. upper = (mean_x - sd_x, mean_y + sd_y): the
/// lower-stretch, upper-stress limit; lower = (mean_x + sd_x, mean_y - sd_y). The bounds carry
/// the mean of t.
struct Corridor {
  XyCurve average;
  XyCurve upper;
  XyCurve lower;
  std::vector<double> sd_x;
  std::vector<double> sd_y;
  bool post_uts = false; ///< true when the part after the UTS was included
};

/// Corridor of `curves` (each at least two points): each curve is split at its UTS (first
/// maximum of y) into the loading part and the part after; each part is resampled at
/// `points_per_part` equal steps of normalised arc length (the arc length of the curve drawn
/// with x divided by the mean x extent and y by the mean y extent over all curves, divided by
/// the part's length), and the curves' points of equal index are averaged. The part after the
/// UTS is used only when every curve has one (at least one point past its UTS); its first
/// point, the pivot, is not repeated. Throws std::invalid_argument for no curves, a curve of
/// fewer than two points, points_per_part < 2, or t on some curves only or of another length.
[[nodiscard]] Corridor arc_length_corridor(const std::vector<XyCurve>& curves,
                                           std::size_t points_per_part = 100);

} // namespace dermadyn::data
