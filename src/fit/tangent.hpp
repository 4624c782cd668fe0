#pragma once
/// @file tangent.hpp
/// The tangent stiffness of a measured stress-stretch curve: local least-squares slopes over a
/// window of stretch, so that noise does not swamp the derivative.

#include <cstddef>
#include <vector>

namespace dermadyn::fit {

/// d stress / d stretch at each point: the least-squares slope of the points with stretch in
/// [stretch_i - window, stretch_i] (trailing, at least 3 points: the nearest earlier ones when
/// fewer). Trailing, so that a kink in the curve (damage setting in) lowers the slope only at
/// and after the kink, and the largest slope stays at the kink instead of moving half a window
/// ahead of it as with a centred window.
[[nodiscard]] std::vector<double> trailing_slopes(const std::vector<double>& stretch,
                                                  const std::vector<double>& stress, double window);

/// Index of the largest trailing slope among the points up to the largest stress (the
/// loading branch) whose stretch is `window` or more above the first point's (all of them on
/// a curve that does not reach it): the damage initiation stretch lam* of the source's ch. 5.
[[nodiscard]] std::size_t max_tangent_index(const std::vector<double>& stretch,
                                            const std::vector<double>& stress,
                                            double window = 0.03);

} // namespace dermadyn::fit
