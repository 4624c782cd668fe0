#include "setups/tension_summary.hpp"

#include <cmath>

namespace dermadyn::setups {

SummaryEntries tension_summary(const std::vector<double>& times_ms,
                               const std::vector<TensionPoint>& points) {
  double peak = 0.0;
  double at_peak = 1.0;
  double failure_stretch = NAN;
  double failure_time = NAN;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const TensionPoint& p = points[i];
    if (p.eng_stress_MPa > peak) {
      peak = p.eng_stress_MPa;
      at_peak = p.stretch;
    }
    if (std::isnan(failure_stretch) && p.eroded > 0.0) {
      failure_stretch = p.stretch;
      failure_time = times_ms[i];
    }
  }
  return {{"failed", std::isnan(failure_stretch) ? 0.0 : 1.0},
          {"failure_stretch", failure_stretch},
          {"failure_time_ms", failure_time},
          {"peak_eng_stress_MPa", peak},
          {"stretch_at_peak", at_peak}};
}

} // namespace dermadyn::setups
