#pragma once
/// @file analysis.hpp
/// The source's ch. 8 analyses of a study's results: the failure threshold per impactor mass
/// (velocity, kinetic-energy density and momentum density against sectional density), the
/// velocity of damage initiation, the failure displacement, and the Weibull injury response
/// (normalised damage against impactor energy density). Densities use the impactor's
/// presented area pi r^2: 1 g on the 8.636 mm radius gives 0.427 g/cm^2.

#include "fit/weibull_fit.hpp"
#include "study/study.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace dermadyn::study {

/// Presented area pi r^2 in cm^2.
[[nodiscard]] double presented_area_cm2(double radius_mm);
[[nodiscard]] double sectional_density_g_cm2(double mass_g, double radius_mm);
/// 0.5 m v^2 / A in J/cm^2 (g, m/s, mm).
[[nodiscard]] double energy_density_J_cm2(double mass_g, double velocity_m_s, double radius_mm);
/// m v / A in N s/cm^2.
[[nodiscard]] double momentum_density_Ns_cm2(double mass_g, double velocity_m_s, double radius_mm);

/// One case with its study coordinates, as the analyses read it.
struct CaseRow {
  int configuration;
  double mass_g;
  double velocity_m_s;
  CaseResult result;
};

/// Every result of the study's configurations and masses, in configuration, mass, velocity
/// order (cases of other studies in the same store are left out).
[[nodiscard]] std::vector<CaseRow> study_rows(const StudyDefinition& study,
                                              const std::map<std::string, CaseResult>& results);

enum class ThresholdStatus {
  found,      ///< fails at hi, not at lo (the bracket)
  below_min,  ///< fails at every velocity run, the lowest included
  above_max,  ///< no failure at any velocity run
  incomplete, ///< no results yet
  error       ///< a run stopped on a numerical failure
};
[[nodiscard]] const char* status_key(ThresholdStatus s);

struct Threshold {
  int configuration;
  double mass_g;
  double sectional_density_g_cm2;
  ThresholdStatus status;
  double lo_m_s;                  ///< highest velocity below hi that did not fail (NaN: none)
  double hi_m_s;                  ///< lowest velocity that failed (NaN: none): the threshold
  double energy_density_J_cm2;    ///< at hi
  double momentum_density_Ns_cm2; ///< at hi
  double failure_displacement_mm; ///< max skin displacement of the case at hi
  double initiation_m_s;          ///< lowest velocity with max damage > 0 (NaN: none)
  int cases;
};

/// Per configuration and mass, from every case run (matrix or bisection alike).
[[nodiscard]] std::vector<Threshold> thresholds(const StudyDefinition& study,
                                                const std::vector<CaseRow>& rows);

/// A configuration's threshold velocity (m/s) at a sectional density (g/cm^2): linear in
/// log(sectional density) between the masses that bracket it; NaN outside the study's masses.
[[nodiscard]] double threshold_velocity_at(const std::vector<Threshold>& ts, int configuration,
                                           double sectional_density_g_cm2);

/// Normalised damage of one case: 1 when the skin failed, else its max damage over the largest
/// max damage of the configuration's cases.
struct ResponsePoint {
  double energy_density_J_cm2;
  double normalised_damage;
};

struct InjuryResponse {
  int configuration;
  std::vector<ResponsePoint> points;
  std::optional<fit::WeibullFit> fit; ///< none with fewer than 3 points or no damage at all
  std::string note;                   ///< why there is no fit
};

[[nodiscard]] std::vector<InjuryResponse> injury_responses(const StudyDefinition& study,
                                                           const std::vector<CaseRow>& rows);

/// A less-lethal munition of table 13 (one row per end of a published range).
struct Munition {
  std::string name;
  double radius_mm;
  double mass_g;
  double velocity_m_s;
};
[[nodiscard]] std::vector<Munition> less_lethal_munitions();

/// Literature thresholds of the reference data, as energy-density bands or points.
struct LiteratureThreshold {
  std::string source;
  std::string what;
  double energy_density_lo_J_cm2; ///< band (lo == hi for a single value); NaN: not given
  double energy_density_hi_J_cm2;
  double sectional_density_g_cm2; ///< NaN: not given (a band across all)
  double velocity_m_s;            ///< NaN: not given
  /// Where a band without its own sectional density belongs: the projectile it was measured
  /// with, from table 13 (Bir et al.'s 12-gauge rubber round, 9.25 mm, 5.8 g); NaN: unknown.
  double projectile_sectional_density_g_cm2 = NAN;
};
[[nodiscard]] std::vector<LiteratureThreshold> literature_thresholds();

} // namespace dermadyn::study
