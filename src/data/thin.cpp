#include "data/thin.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dermadyn::data {
namespace {

/// Whether every sample strictly between i and j is within each channel's tolerance of the
/// chord from i to j.
bool chord_holds(const std::vector<double>& t, const std::vector<ThinChannel>& channels,
                 std::size_t i, std::size_t j) {
  const double span = t[j] - t[i];
  for (const ThinChannel& c : channels) {
    const std::vector<double>& v = *c.values;
    const double slope = (v[j] - v[i]) / span;
    for (std::size_t k = i + 1; k < j; ++k) {
      if (!(std::abs(v[k] - (v[i] + slope * (t[k] - t[i]))) <= c.tolerance)) {
        return false;
      }
    }
  }
  return true;
}

} // namespace

std::vector<std::size_t> thin(const std::vector<double>& time,
                              const std::vector<ThinChannel>& channels) {
  const std::size_t n = time.size();
  for (const ThinChannel& c : channels) {
    if (c.values == nullptr || c.values->size() != n || !(c.tolerance > 0.0)) {
      throw std::invalid_argument("thin: every channel as long as the time, tolerance > 0");
    }
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (!(time[i] > time[i - 1])) {
      throw std::invalid_argument("thin: time must increase strictly");
    }
  }
  std::vector<std::size_t> kept;
  if (n == 0) {
    return kept;
  }
  std::size_t i = 0;
  kept.push_back(0);
  while (i + 1 < n) {
    // The farthest j whose chord holds: double the step while it holds, then bisect between
    // the last step that held and the first that did not.
    std::size_t good = i + 1; // a chord of neighbours drops nothing
    std::size_t step = 2;
    std::size_t bad = n; // one past the last sample: no chord beyond it
    while (i + step < n) {
      if (!chord_holds(time, channels, i, i + step)) {
        bad = i + step;
        break;
      }
      good = i + step;
      step *= 2;
    }
    if (bad == n && good != n - 1 && chord_holds(time, channels, i, n - 1)) {
      good = n - 1;
    } else {
      while (bad - good > 1) {
        const std::size_t mid = good + (bad - good) / 2;
        if (chord_holds(time, channels, i, mid)) {
          good = mid;
        } else {
          bad = mid;
        }
      }
    }
    kept.push_back(good);
    i = good;
  }
  return kept;
}

double thinning_error(const std::vector<double>& time, const std::vector<double>& values,
                      const std::vector<std::size_t>& kept) {
  double worst = 0.0;
  for (std::size_t s = 0; s + 1 < kept.size(); ++s) {
    const std::size_t i = kept[s];
    const std::size_t j = kept[s + 1];
    const double slope = (values[j] - values[i]) / (time[j] - time[i]);
    for (std::size_t k = i + 1; k < j; ++k) {
      worst = std::max(worst, std::abs(values[k] - (values[i] + slope * (time[k] - time[i]))));
    }
  }
  return worst;
}

} // namespace dermadyn::data
