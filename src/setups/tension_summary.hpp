#pragma once
/// @file tension_summary.hpp
/// Summary keys shared by the tension set-ups: failure stretch and time (first erosion), peak
/// engineering stress and the stretch there.

#include "setups/setup.hpp"

namespace dermadyn::setups {

/// What the summary reads of each history row.
struct TensionPoint {
  double stretch;
  double eng_stress_MPa;
  double eroded; ///< eroded elements (0: none yet)
};

[[nodiscard]] SummaryEntries tension_summary(const std::vector<double>& times_ms,
                                             const std::vector<TensionPoint>& points);

} // namespace dermadyn::setups
