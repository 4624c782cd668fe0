#pragma once
/// @file risk.hpp
/// One injury risk function over impactor, region and skin (issue 28): a Weibull
/// accelerated-failure-time model (fit/weibull_aft.hpp) of the threshold energy density for
/// open skin injury, fitted to every configuration and mass of a study at once. Each
/// (configuration, mass) threshold is interval-censored between the study's highest velocity
/// that did not open the skin and its lowest that did (left-censored when the lowest velocity
/// run failed, right-censored when none did). The covariates carry the physics:
///   ln sectional density (g/cm^2) and its square, a flat-faced impactor (cylinder = 1), the
///   region's skin thickness and soft-tissue depth under it (adipose + muscle, mm) and a base
///   free to move (rectus abdominis), the skin set's engineering UTS at 180 /s (MPa), and ln
///   sectional density times the depth and times the UTS (the mass dependence differs by
///   region and skin: on the compliant abdomen heavy impactors need more energy), and ln
///   presented area (cm^2: the impactor's size at a given sectional density);
/// a covariate that does not vary in the study (or is a combination of others) is left out, so
/// a study of one configuration still gives a function. P(open injury | impact) = P(threshold
/// <= the impact's energy density) = 1 - exp(-(e / lambda)^k), with a 95 % interval from the
/// parameters' covariance (delta method on the linear predictor).

#include "fit/weibull_aft.hpp"
#include "study/analysis.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace dermadyn::study {

/// What the risk function needs to know of an impact besides its velocity.
struct Impact {
  double mass_g;
  double radius_mm;
  bool cylinder;
  std::string region; ///< pectoralis-major, external-oblique, rectus-abdominis
  bool base_free;     ///< the region's base free to move (rectus abdominis)
  double skin_uts_MPa;
};

/// The candidate covariates, in the order they enter the design.
[[nodiscard]] const std::vector<std::string>& risk_covariates();
/// Their values for an impact (the intercept first: 1).
[[nodiscard]] std::vector<double> covariate_values(const Impact& impact);
/// The engineering UTS of a skin set (built-in or file) in uniaxial tension at 180 /s.
[[nodiscard]] double skin_uts_MPa(const std::string& skin);
/// The impact a study's configuration describes at mass `mass_g` (its keys, the study's case
/// keys, then sam-impact's defaults).
[[nodiscard]] Impact configuration_impact(const StudyDefinition& study, int configuration,
                                          double mass_g);

struct RiskFunction {
  std::vector<std::string> columns; ///< the covariates used, "intercept" first
  fit::AftFit fit;
  /// The range each candidate covariate spans in the data (name, lo, hi): an impact outside
  /// one is extrapolation.
  std::vector<std::tuple<std::string, double, double>> ranges;
  double energy_lo_J_cm2 = 0.0; ///< the energies the study ran
  double energy_hi_J_cm2 = 0.0;
  std::string provenance; ///< the study it came from
  int configurations = 0;
};

/// Fits the merged function to the study's thresholds, leaving out configuration `leave_out`
/// if given. Throws std::invalid_argument when no threshold is usable.
[[nodiscard]] RiskFunction fit_risk(const StudyDefinition& study,
                                    const std::vector<Threshold>& thresholds,
                                    std::optional<int> leave_out = std::nullopt);

/// A probability with its 95 % interval.
struct Estimate {
  double value;
  double lo;
  double hi;
};

struct RiskAnswer {
  double energy_density_J_cm2;
  Estimate probability;
  Estimate velocity_10_m_s;
  Estimate velocity_50_m_s;
  Estimate velocity_90_m_s;
  std::vector<std::string> warnings; ///< extrapolation: which covariate, where the data end
};

[[nodiscard]] RiskAnswer risk_at(const RiskFunction& f, const Impact& impact, double velocity_m_s);

/// The fitted function as YAML (risk.yaml), and back. The reader names the file and key of a
/// problem (io::InputError).
[[nodiscard]] std::string risk_yaml(const RiskFunction& f);
[[nodiscard]] RiskFunction read_risk_yaml(const std::filesystem::path& path);

/// Leave one configuration out: each configuration's six thresholds predicted by the function
/// fitted to the others, and the per-configuration fits (and their likelihood) against the
/// merged function `merged` (fit_risk of every threshold).
struct LeaveOneOut {
  std::string configuration;
  std::vector<double> mass_g;
  std::vector<double> own_m_s;       ///< the study's bracket midpoint (NaN: none)
  std::vector<double> predicted_m_s; ///< v50 of the function without this configuration
  int within_step = 0;               ///< |predicted - own| <= the study's velocity step
};
struct RiskValidation {
  std::vector<LeaveOneOut> left_out;
  /// Each configuration fitted alone (nullopt: no thresholds, or too few for a fit).
  std::vector<std::optional<RiskFunction>> alone;
  double merged_aic;
  double separate_aic; ///< the sum over configurations fitted alone (ln SD, ln SD^2)
  double merged_log_likelihood;
  double separate_log_likelihood;
};
[[nodiscard]] RiskValidation validate_risk(const StudyDefinition& study,
                                           const std::vector<Threshold>& thresholds,
                                           const RiskFunction& merged);

} // namespace dermadyn::study
