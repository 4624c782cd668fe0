#pragma once
/// @file uncertainty.hpp
/// Confidence intervals and correlations of fitted parameters (docs/theory.md, "Parameter
/// uncertainty"):
/// - linearised at the minimum: the sandwich covariance of a weighted least-squares estimator
///   (Seber & Wild 2003, Nonlinear Regression, sec. 2.1 and 6.1), V = A^-1 B A^-1 with
///   A = sum a_i J_i^T J_i and B = sum b_i J_i^T J_i, where the objective is sum a_i r_i^2 and
///   b_i is the variance of point i's term of the score (its record's residual variance times
///   the record's integrated autocorrelation time, so that the 5,000 correlated samples of a
///   second of record do not count as 5,000 independent ones);
/// - by a bootstrap over specimens: the spread of refits to curves drawn with replacement
///   (Efron & Tibshirani 1993, ch. 6 and 13: standard errors and percentile intervals).

#include <functional>
#include <span>
#include <string>
#include <vector>

namespace dermadyn::fit {

/// One parameter's estimate and interval.
struct ParameterInterval {
  std::string name;
  double value;
  double standard_error; ///< NaN where the data do not determine the parameter
  double lower;          ///< of the interval, within the search bounds
  double upper;
};

struct Uncertainty {
  std::string method; ///< how the intervals were made, in words (written to provenance)
  double confidence = 0.95;
  std::vector<ParameterInterval> parameters;
  /// Correlation coefficients, row and column in parameter order; NaN where a standard error is.
  std::vector<std::vector<double>> correlation;
};

/// A record's residuals summarised for the covariance.
struct ResidualStatistics {
  double variance;            ///< the mean square residual, uncentred: a systematic misfit counts
  double correlation_samples; ///< integrated autocorrelation time tau, in samples, at least 1
};

/// sigma^2 = mean r^2 and tau = b * mean(batch mean^2) / sigma^2 over non-overlapping batches of
/// b = floor(sqrt(n)) samples (batch means, Flegal & Jones 2010), at least 1; tau = 1 for fewer
/// than 16 samples or zero residuals.
[[nodiscard]] ResidualStatistics residual_statistics(std::span<const double> residuals);

/// The residuals' mean square near each sample, for residuals whose size varies along the
/// record (heteroscedastic: the stretch's noise passes into the model's stress through the
/// tangent stiffness, so a hold at a high stretch is noisier than one at a low stretch): over
/// the batches of residual_statistics (b = floor(sqrt(n)) samples, the last taking the rest),
/// the mean of r^2 over the sample's batch and the two on either side. Every entry is the
/// record's mean square for fewer than 16 samples.
[[nodiscard]] std::vector<double> local_variance(std::span<const double> residuals);

/// The two-sided standard normal quantile for `confidence` (0.95: 1.95996...); throws
/// std::invalid_argument outside (0, 1).
[[nodiscard]] double normal_quantile(double confidence);

/// An error common to a whole record that no residual shows (a type-B uncertainty, GUM
/// JCGM 100:2008 sec. 4.3): a record's gauge length or section measured once.
struct SystematicError {
  std::string name;                  ///< what it is, for the method text ("sr-1: gauge length")
  std::vector<double> residual_step; ///< dr_i / de times the error's SD, one per point
};

/// A weighted least-squares problem at its minimum x.
struct LinearisedProblem {
  /// The residuals at a parameter vector, one per point, in a fixed order; a vector of another
  /// length or with a non-finite entry means the law cannot follow there.
  std::function<std::vector<double>(const std::vector<double>&)> residuals;
  std::vector<double> objective_weight; ///< a_i
  std::vector<double> score_variance;   ///< b_i
  std::vector<double> x;                ///< the minimum
  std::vector<double> lower;            ///< search bounds (intervals are clipped to them)
  std::vector<double> upper;
  std::vector<double> step; ///< finite-difference step per parameter (one-sided at a bound)
  std::vector<std::string> names;
  /// Errors common to records, independent of each other and of the noise: each adds
  /// s s^T to the covariance, s = -A^-1 J^T W g (g: its residual_step), the first-order change
  /// of the minimum for one SD of the error.
  std::vector<SystematicError> systematic = {};
};

/// Wald intervals x_j +- z sqrt(V_jj) from the sandwich covariance, with the Jacobian by central
/// differences (one-sided where a step would leave the bounds). The interval of a parameter at
/// a bound (within 1e-9 of its range) is one-sided, from the bound to z times its SE. A direction
/// of A that the data do not determine (eigenvalue below 1e-10 of the largest, after scaling A to
/// unit diagonal) leaves NaN standard errors for the parameters it involves (all of them when the
/// residuals at x are not one finite value per point). Throws std::invalid_argument for inputs of
/// unequal lengths.
[[nodiscard]] Uncertainty linearised_intervals(const LinearisedProblem& problem, double confidence);

/// Gauss-Newton steps from problem.x on the parameters not at a bound, each clipped into the
/// bounds and halved (at most 5 times) until `objective` (sum a_i r_i^2 or a multiple, +inf
/// where not admissible) decreases; at most `iterations`, stopping at the first that does not
/// help. A derivative-free search stops near the minimum, not at it: this finishes it.
[[nodiscard]] std::vector<double>
gauss_newton_polish(const LinearisedProblem& problem,
                    const std::function<double(const std::vector<double>&)>& objective,
                    int iterations);

/// Standard errors (sample SD), percentile intervals (widened to hold `x` where they would not)
/// and correlations of `samples`, one parameter vector per refit, about the full fit's `x`.
/// Throws std::invalid_argument for fewer than 2 samples or vectors of unequal lengths.
[[nodiscard]] Uncertainty bootstrap_intervals(const std::vector<std::vector<double>>& samples,
                                              const std::vector<double>& x,
                                              const std::vector<std::string>& names,
                                              double confidence);

} // namespace dermadyn::fit
