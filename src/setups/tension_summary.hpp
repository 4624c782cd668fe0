#pragma once
/// @file tension_summary.hpp
/// Summary keys shared by the tension set-ups: failure stretch and time (first erosion), peak
/// engineering stress and the stretch there.

#include "setups/setup.hpp"

namespace dermadyn::setups {

/// Column indices of the probe rows the summary reads.
struct TensionColumns {
  std::size_t stretch;
  std::size_t eng_stress;
  std::size_t eroded;
};

[[nodiscard]] SummaryEntries tension_summary(const std::vector<double>& times_ms,
                                             const std::vector<std::vector<double>>& rows,
                                             TensionColumns columns);

} // namespace dermadyn::setups
