#pragma once
/// @file qlv_fit.hpp
/// The source's QLV-Ogden calibration (reference data `skin_tension_experiments
/// .fitting_method`): Ogden mu_j, alpha_j and Prony G_i at fixed rates fitted at once to
/// stress-relaxation (SR) and dynamic tension (DT) curves by weighted least squares,
/// w_k = max(sum sigma_SR, sum sigma_DT) / sum sigma_k, under sum mu_j alpha_j > 0,
/// 0 <= G_i <= 1, sum G_i <= 1, each curve replayed through the material-point driver
/// (uniaxial, lateral stress zero) along its own measured history.

#include "fit/lab_curve.hpp"
#include "fit/optimizer.hpp"
#include "fit/uncertainty.hpp"
#include "material/qlv_ogden_damage.hpp"

namespace dermadyn::fit {

enum class SignRule { free, mu_positive, alpha_positive, all_positive, all_negative };

/// Parses "free", "mu-positive", ...; throws std::invalid_argument listing the choices.
[[nodiscard]] SignRule parse_signs(const std::string& text);

enum class TensionRange {
  max_tangent, ///< each DT curve up to its largest tangent stiffness (lam*): undamaged
  all          ///< whole curves, as the source did (damage then biases the QLV terms)
};

struct QlvFitOptions {
  int ogden_terms = 1;
  SignRule signs = SignRule::free;
  std::vector<double> prony_rates_per_s{0.1, 1.0, 10.0, 100.0, 1000.0};
  TensionRange tension_range = TensionRange::max_tangent;
  /// Poisson ratio, density and damage block of the result (damage switched off).
  material::QlvOgdenDamageParameters base;
  SearchOptions search;
  /// The search runs on each curve thinned to this fraction of its ranges (thinned(): curves
  /// of more than kThinAbove points; 0: every point); the reports are on every point.
  double thin_fraction = 1e-3;
  /// Each curve of a family weighs the same in the fit (its points' weights scaled by the
  /// family's mean sample count over the curve's): n specimens count equally whatever their
  /// lengths. false: every sample counts the same (a long record outweighs a short one).
  bool equal_curve_weights = true;
  /// The level of the parameters' intervals (linearised; see uncertainty.hpp).
  double confidence = 0.95;
};

struct CurveFit {
  std::string path;
  Family family;
  std::size_t points; ///< points fitted (of the record: the N-RMSE is over all of them)
  double nrmse;       ///< of the fitted points
  std::vector<double> model_stress_MPa;
  std::size_t searched_points = 0; ///< the points the search replayed (thinned)
};

struct QlvFit {
  material::QlvOgdenDamageParameters parameters;
  std::vector<CurveFit> curves;
  double objective;
  int evaluations;
  /// Intervals and correlations of the searched vector, in the order mu_1..mu_N,
  /// alpha_1..alpha_N, g_1..g_P (names "mu_1_MPa", "alpha_1", "g_1", ...): linearised.
  Uncertainty uncertainty;
  std::vector<double> x; ///< the searched vector at the minimum, in that order
};

/// The names of the searched vector for `ogden_terms` terms and `prony_terms` rates.
[[nodiscard]] std::vector<std::string> qlv_parameter_names(int ogden_terms,
                                                           std::size_t prony_terms);

/// Throws std::invalid_argument without curves of both families, for fewer than 1 or more
/// than 4 Ogden terms, or no Prony rates.
[[nodiscard]] QlvFit fit_qlv(const std::vector<LabCurve>& relaxation,
                             const std::vector<LabCurve>& tension, const QlvFitOptions& options);

} // namespace dermadyn::fit
