#include "fit/tangent.hpp"

#include <algorithm>
#include <cmath>

namespace dermadyn::fit {

std::vector<double> trailing_slopes(const std::vector<double>& stretch,
                                    const std::vector<double>& stress, double window) {
  const std::size_t n = stretch.size();
  std::vector<double> slopes(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t lo = i;
    while (lo > 0 && (stretch[i] - stretch[lo - 1] <= window || i - lo < 2)) {
      --lo;
    }
    const std::size_t hi = std::max(i, std::min(n - 1, lo + 2)); // three points at the start
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const auto m = static_cast<double>(hi - lo + 1);
    for (std::size_t k = lo; k <= hi; ++k) {
      sx += stretch[k];
      sy += stress[k];
      sxx += stretch[k] * stretch[k];
      sxy += stretch[k] * stress[k];
    }
    const double d = m * sxx - sx * sx;
    slopes[i] = d > 0.0 ? (m * sxy - sx * sy) / d : 0.0;
  }
  return slopes;
}

std::size_t max_tangent_index(const std::vector<double>& stretch, const std::vector<double>& stress,
                              double window) {
  const std::size_t peak =
      static_cast<std::size_t>(std::max_element(stress.begin(), stress.end()) - stress.begin());
  const std::vector<double> slopes = trailing_slopes(stretch, stress, window);
  // Only where the trailing window spans its whole width of stretch: before that a slope rests
  // on a sliver of stretch (a record's rest at stretch 1 and its first moving samples), where
  // the noise over a tiny change of stretch would pass for stiffness.
  std::size_t first = 0;
  while (first < peak && stretch[first] - stretch.front() < window) {
    ++first;
  }
  if (stretch[first] - stretch.front() < window) {
    first = 0; // a curve shorter than one window: every point
  }
  return static_cast<std::size_t>(
      std::max_element(slopes.begin() + static_cast<std::ptrdiff_t>(first),
                       slopes.begin() + static_cast<std::ptrdiff_t>(peak) + 1) -
      slopes.begin());
}

} // namespace dermadyn::fit
