#include "study/study.hpp"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace dermadyn::study {

std::vector<double> StudyDefinition::velocities_m_s() const {
  std::vector<double> v;
  const double span = velocity_max_m_s - velocity_min_m_s;
  const auto steps = static_cast<long>(std::floor(span / velocity_step_m_s + 1e-9));
  for (long i = 0; i <= steps; ++i) {
    v.push_back(velocity_min_m_s + double(i) * velocity_step_m_s);
  }
  return v;
}

std::string case_id(const StudyDefinition& study, const CaseSpec& c) {
  return fmt::format("{}/m{}g/v{}ms", study.configurations.at(std::size_t(c.configuration)).name,
                     c.mass_g, c.velocity_m_s);
}

namespace {

/// The source's ch. 8 impactor: a 0.68 calibre (8.636 mm radius) rigid sphere or flat cylinder.
constexpr double source_radius_mm = 8.636;

Configuration pm(std::string name, const char* impactor, const char* skin) {
  return {std::move(name),
          {{"region", "pectoralis-major"},
           {"impactor", impactor},
           {"impactor_radius_mm", "8.636"},
           {"material", skin}},
          source_radius_mm,
          0};
}

} // namespace

std::vector<std::string> builtin_configuration_names() {
  return {"baseline",        "pm-cylinder", "pm-sphere-upper",
          "pm-sphere-lower", "eo-sphere",   "ra-sphere"};
}

Configuration builtin_configuration(const std::string& name) {
  if (name == "baseline") {
    return pm(name, "sphere", "skin-average");
  }
  if (name == "pm-cylinder") {
    return pm(name, "cylinder", "skin-average");
  }
  if (name == "pm-sphere-upper") {
    return pm(name, "sphere", "skin-upper");
  }
  if (name == "pm-sphere-lower") {
    return pm(name, "sphere", "skin-lower");
  }
  if (name == "eo-sphere" || name == "ra-sphere") {
    Configuration c = pm(name, "sphere", "skin-average");
    c.case_keys[0].second = name == "eo-sphere" ? "external-oblique" : "rectus-abdominis";
    return c;
  }
  throw std::invalid_argument(fmt::format("a built-in configuration: one of {}, or all",
                                          fmt::join(builtin_configuration_names(), ", ")));
}

std::vector<double> source_masses_g() {
  return {1, 3, 5, 10, 20, 40};
}

std::vector<std::pair<std::string, std::string>> study_case_defaults() {
  // The fully integrated element in every tissue: with the one-point element the hourglass
  // energy is 0.6-0.9 of the internal energy in these impacts and the light impactors'
  // thresholds come out 1.8 times higher. 1.5 mm in the plane and 0.75 mm through the depth:
  // every threshold within 4.6 m/s of a 0.75 mm mesh's and within 3.4 m/s of the 1 mm mesh's
  // (1 mm through the depth: 5.1 m/s from the 0.75 mm mesh's at 1 g), while 2 mm in the plane
  // or through the depth moves some by 7-17 m/s (docs/notes/study-mesh-sensitivity.md).
  // Muscle elements at least 3 mm thick: the nearly incompressible muscle no longer sets the
  // stable step, a heavy impactor's case takes half the cycles, and the thresholds move by at
  // most 2.3 m/s against the graded muscle. Outside the fine region the adipose and muscle are
  // one-point with the stiffness hourglass form (a fifth of the cost, the same brackets,
  // hourglass energy at most 1.6 % of internal); the skin, which carries the edge-stretch
  // check, stays selective. Subcycling up to 4 steps: the skin and adipose away from the
  // impactor step two to four of the muscle's steps; the baseline search's thresholds stay
  // within 0.4 m/s of the single step's, with 30 % less case time (docs/performance.md).
  return {{"mesh_size_mm", "1.5"},
          {"thickness_size_mm", "0.75"},
          {"muscle_element_thickness_mm", "3"},
          {"far_field_one_point", "adipose,muscle"},
          {"hourglass_form", "stiffness"},
          {"field_interval_ms", "0"},
          {"element_formulation", "selective-reduced"},
          {"formulation_blocks", "all"},
          {"subcycle_max", "4"}};
}

} // namespace dermadyn::study
