#pragma once
/// @file butterworth.hpp
/// n-th order Butterworth low-pass filters: the analog prototype mapped by the bilinear
/// transform with the cut-off prewarped, as second-order sections.

#include "data/second_order_sections.hpp"

#include <vector>

namespace dermadyn::data {

/// Sections of the order-`order` low pass with its -3 dB point at `cutoff_hz` (exact, by
/// prewarping) for `sample_rate_hz`. With K = tan(pi fc / fs), each conjugate pole pair
/// k = 1..order/2 of the prototype, damping zeta_k = sin(pi (2k - 1) / (2 order)), gives
///   b = K^2 (1, 2, 1) / N, a1 = 2 (K^2 - 1) / N, a2 = (1 - 2 zeta_k K + K^2) / N,
///   N = 1 + 2 zeta_k K + K^2,
/// and an odd order adds the real pole's first-order section b = K (1, 1) / (1 + K),
/// a1 = (K - 1) / (K + 1). std::invalid_argument for order < 1 or > 20, or a cut-off not in
/// (0, fs / 2).
[[nodiscard]] Sections butterworth_lowpass(int order, double cutoff_hz, double sample_rate_hz);

/// `x` sampled at `sample_rate_hz` low-passed with zero phase and `order` poles in effect (even:
/// order/2 forward, order/2 backward, so the magnitude is |H_(order/2)|^2), its -3 dB point at
/// `cutoff_hz`: the single pass's cut-off is raised by (sqrt 2 - 1)^(-1/order), as SAE J211
/// does; ends padded by butterworth_padding(cutoff_hz). std::invalid_argument for an odd order,
/// an order below 2, or a raised cut-off not below the Nyquist frequency.
[[nodiscard]] std::vector<double> zero_phase_lowpass(const std::vector<double>& x,
                                                     double sample_rate_hz, int order,
                                                     double cutoff_hz);

/// Points padded at each end for phaseless runs: 10 ms of record and at least four periods of
/// the cut-off.
[[nodiscard]] std::size_t butterworth_padding(double cutoff_hz, double sample_rate_hz);

} // namespace dermadyn::data
