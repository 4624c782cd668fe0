#pragma once
/// @file metrics_json.hpp
/// The tension metrics as JSON, as `data metrics` and `data reduce` write them.

#include "data/tension_metrics.hpp"

#include <nlohmann/json.hpp>

namespace dermadyn::apps {

/// uts_MPa, stretch_at_uts, failure_stretch, failure_rule, strain_energy_mJ_per_mm3, e1_MPa,
/// e2_MPa.
inline nlohmann::json metrics_to_json(const data::TensionMetrics& m) {
  return {{"uts_MPa", m.uts_MPa},
          {"stretch_at_uts", m.stretch_at_uts},
          {"failure_stretch", m.failure_stretch},
          {"failure_rule", data::rule_name(m.failure_rule)},
          {"strain_energy_mJ_per_mm3", m.strain_energy_mJ_per_mm3},
          {"e1_MPa", m.e1_MPa},
          {"e2_MPa", m.e2_MPa}};
}

} // namespace dermadyn::apps
