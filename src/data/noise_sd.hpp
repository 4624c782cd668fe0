#pragma once
/// @file noise_sd.hpp
/// A sampled record's noise level, robustly, from its second differences.

#include <vector>

namespace dermadyn::data {

/// 1.4826 median |v[i+L] - 2 v[i] + v[i-L]| / sqrt 6 (noise of SD s, uncorrelated at lag L,
/// gives such differences of SD s sqrt 6; a smooth signal's are near 0), the larger of lags 1
/// and 16, as a filtered record's noise is correlated over a few samples and its lag-1
/// differences small. 0 for fewer than 3 samples.
[[nodiscard]] double noise_sd(const std::vector<double>& v);

} // namespace dermadyn::data
