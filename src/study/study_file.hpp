#pragma once
/// @file study_file.hpp
/// Study files (study.yaml): reading with checks, and the text `dermadyn new study` prints.
///
///   mode: threshold                 # matrix | threshold
///   masses_g: [1, 3, 5, 10, 20, 40]
///   velocity_min_m_s: 5             # matrix: min, min + step, ..., max; threshold: the bounds
///   velocity_max_m_s: 150
///   velocity_step_m_s: 5
///   threshold_tolerance_m_s: 1
///   threshold_search: secant        # secant | bisection (optional; secant)
///   case: {mesh_size_mm: 2}         # sam-impact keys for every configuration
///   configurations:
///     - {name: baseline, region: pectoralis-major, impactor: sphere, impactor_radius_mm: 8.636,
///        material: skin-average}
///
/// Any failure is an io::InputError with file, line, key, expected and found.

#include "study/study.hpp"

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace dermadyn::study {

/// Reads and checks a study file: unknown keys, wrong types, non-physical values and sam-impact
/// keys that the set-up refuses. Material files are made absolute, relative to the study file.
[[nodiscard]] StudyDefinition read_study(const std::string& path);

/// The complete study file for built-in configurations, every key written out with its unit
/// and meaning. `assignments` are key=value pairs: `configurations` (comma-separated built-in
/// names, or all), `mode`, `threshold_search`, `masses_g` (comma-separated), the velocity keys,
/// and any sam-impact key, which goes to the `case` map; checked like file values (file
/// "command line").
[[nodiscard]] std::string
study_yaml(const std::vector<std::pair<std::string, std::string>>& assignments);

/// The text of sam-impact key `key` for configuration `configuration`: its own value, else the
/// study's `case` value, else the set-up's default (what its case files hold).
[[nodiscard]] std::string configuration_value(const StudyDefinition& study, int configuration,
                                              std::string_view key);

/// The sam-impact case file of one case: the set-up's defaults, the study's `case` keys, the
/// configuration's keys, then the case's mass and velocity.
[[nodiscard]] std::string case_file_text(const StudyDefinition& study, const CaseSpec& c);

} // namespace dermadyn::study
