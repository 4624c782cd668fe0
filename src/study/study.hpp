#pragma once
/// @file study.hpp
/// An impact study (source ch. 8): configurations (a body region, an impactor, a skin set, each
/// a set of sam-impact case keys) crossed with impactor masses and velocities, run either as the
/// whole matrix or as a threshold search (secant or bisection on velocity per mass). Cases are
/// named by stable ids ("baseline/m40g/v12.5ms") so a results store can tell which are done.

#include <string>
#include <utility>
#include <vector>

namespace dermadyn::study {

enum class Mode { matrix, threshold };

/// How a threshold search picks its next velocity (study key `threshold_search`). Both end
/// with the threshold bracketed within the tolerance; they differ in how many cases that takes
/// (docs/performance.md: on the built-in study 483 s of cases against 546 s).
enum class SearchMethod {
  /// The default. Aims at an estimate of the threshold: the secant through the two highest
  /// runs near failure that did not fail, on their max damage against velocity, to the
  /// damage at failure; or the impact energy the lowest failing run had spent at its failure,
  /// where it stands (secant_search.cpp). A bisection step whenever two steps did not halve
  /// the bracket bounds it at twice the bisection's count.
  secant,
  bisection, ///< the midpoint of the bracket every step (the search of stores before secant)
};

/// One column of the study: a name and the sam-impact keys that differ from the set-up's
/// defaults (text, already checked against the set-up's declarations).
struct Configuration {
  std::string name;
  std::vector<std::pair<std::string, std::string>> case_keys;
  double impactor_radius_mm; ///< for sectional and energy densities
  int line = 0;              ///< where it stands in the study file (0: built in)
};

struct StudyDefinition {
  std::string source; ///< the study file's path (messages), or "built-in"
  Mode mode = Mode::threshold;
  std::vector<double> masses_g;
  double velocity_min_m_s = 5.0;
  double velocity_max_m_s = 150.0;
  double velocity_step_m_s = 5.0;
  double tolerance_m_s = 1.0; ///< threshold mode: bracket width at which the search stops
  SearchMethod search = SearchMethod::secant; ///< threshold mode: how the search moves
  /// sam-impact keys for every configuration (a configuration's own keys win).
  std::vector<std::pair<std::string, std::string>> case_keys;
  std::vector<Configuration> configurations;

  /// The matrix velocities min, min + step, ..., max.
  [[nodiscard]] std::vector<double> velocities_m_s() const;
};

/// One simulation of the study.
struct CaseSpec {
  int configuration; ///< index into StudyDefinition::configurations
  double mass_g;
  double velocity_m_s;
};

/// "CONFIG/mMASSg/vVELOCITYms" with the shortest exact decimal of each number.
[[nodiscard]] std::string case_id(const StudyDefinition& study, const CaseSpec& c);

/// The `end` of a case that did not run to an answer (out of memory, a full disk): stored so
/// that the report lists it, and run again when the study is resumed.
inline constexpr const char* kErrorEnd = "error";

/// What a study keeps of one case run (the sam-impact summary keys, timing and status).
struct CaseResult {
  bool ok = true;      ///< false: a numerical failure, or an error (end kErrorEnd; see message)
  std::string message; ///< the run's end message
  bool failed = false; ///< skin failed (first erosion): open skin injury
  double max_damage = 0.0;
  double failure_time_ms = 0.0; ///< NaN when not failed
  double max_skin_displacement_mm = 0.0;
  double edge_max_stretch = 1.0;
  double peak_force_N = 0.0;
  double impactor_rebound_m_s = 0.0;
  double hourglass_to_internal = 0.0; ///< before any erosion: a quality check (< 0.1)
  double energy_balance_error = 0.0;  ///< the largest, relative to the total
  std::string end;                    ///< the summary's end reason
  long cycles = 0;
  long elements = 0;
  double wall_s = 0.0;
};

/// Names of the six built-in configurations of the source's ch. 8, in its order.
[[nodiscard]] std::vector<std::string> builtin_configuration_names();
/// Throws std::invalid_argument naming the known ones.
[[nodiscard]] Configuration builtin_configuration(const std::string& name);
/// The source's masses: 1, 3, 5, 10, 20, 40 g.
[[nodiscard]] std::vector<double> source_masses_g();
/// sam-impact keys every built-in study sets for all configurations: the study mesh (1.5 mm in
/// the plane, 0.75 mm through the depth), no VTU fields, the selectively reduced element in every
/// block.
[[nodiscard]] std::vector<std::pair<std::string, std::string>> study_case_defaults();

} // namespace dermadyn::study
