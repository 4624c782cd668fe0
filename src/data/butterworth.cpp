#include "data/butterworth.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <stdexcept>

namespace dermadyn::data {

Sections butterworth_lowpass(int order, double cutoff_hz, double sample_rate_hz) {
  if (order < 1 || order > 20) {
    throw std::invalid_argument(
        fmt::format("--butterworth: expected an order from 1 to 20, found {}", order));
  }
  if (!(cutoff_hz > 0.0 && cutoff_hz < 0.5 * sample_rate_hz)) {
    throw std::invalid_argument(
        fmt::format("--cutoff-hz: expected a frequency in (0, {:g}) Hz (below Nyquist), found {:g}",
                    0.5 * sample_rate_hz, cutoff_hz));
  }
  const double k = std::tan(std::numbers::pi * cutoff_hz / sample_rate_hz);
  Sections sections;
  for (int pair = 1; pair <= order / 2; ++pair) {
    const double zeta = std::sin(std::numbers::pi * (2.0 * pair - 1.0) / (2.0 * order));
    const double n = 1.0 + 2.0 * zeta * k + k * k;
    const double b0 = k * k / n;
    sections.push_back(
        {b0, 2.0 * b0, b0, 2.0 * (k * k - 1.0) / n, (1.0 - 2.0 * zeta * k + k * k) / n});
  }
  if (order % 2 == 1) {
    sections.push_back({k / (1.0 + k), k / (1.0 + k), 0.0, (k - 1.0) / (k + 1.0), 0.0});
  }
  return sections;
}

std::vector<double> zero_phase_lowpass(const std::vector<double>& x, double sample_rate_hz,
                                       int order, double cutoff_hz) {
  const double design_hz = cutoff_hz / std::pow(std::sqrt(2.0) - 1.0, 1.0 / order);
  if (order < 2 || order % 2 != 0 || !(design_hz < 0.5 * sample_rate_hz)) {
    throw std::invalid_argument(
        fmt::format("zero-phase low pass: expected an even order >= 2 and a cut-off whose single "
                    "pass ({:.4g} Hz) is below the Nyquist frequency {:.4g} Hz, found order {} "
                    "and {} Hz",
                    design_hz, 0.5 * sample_rate_hz, order, cutoff_hz));
  }
  const Sections s = butterworth_lowpass(order / 2, design_hz, sample_rate_hz);
  return filter_phaseless(s, x, butterworth_padding(cutoff_hz, sample_rate_hz));
}

std::size_t butterworth_padding(double cutoff_hz, double sample_rate_hz) {
  const double ten_ms = 0.010 * sample_rate_hz;
  const double periods = 4.0 * sample_rate_hz / cutoff_hz;
  return static_cast<std::size_t>(std::ceil(std::max(ten_ms, periods)));
}

} // namespace dermadyn::data
