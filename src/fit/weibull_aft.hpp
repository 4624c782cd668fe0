#pragma once
/// @file weibull_aft.hpp
/// A Weibull accelerated-failure-time model fitted by maximum likelihood to censored
/// thresholds: ln T = x . beta + sigma W, W the standard (minimum) extreme-value variable, so
///   P(T <= t | x) = 1 - exp(-(t / lambda(x))^k),   lambda(x) = exp(x . beta),   k = 1 / sigma
/// (Kalbfleisch & Prentice 2002, ch. 2-3; the source's per-configuration Weibull is the model
/// without covariates). Each threshold is exact, interval-censored (between the largest value
/// that did not fail and the smallest that did: a simulation's bracket), left-censored (failed
/// at the smallest value tried) or right-censored (never failed). Covariates are centred and
/// scaled for the search and the answer transformed back; the covariance is the inverse of the
/// observed information (a central-difference Hessian of the log-likelihood).

#include "fit/eigen_dense.hpp"

#include <limits>
#include <vector>

namespace dermadyn::fit {

/// One threshold: in (lo, hi]; lo = 0: left-censored; hi = infinity: right-censored; lo = hi:
/// exact. `x` holds the covariates, the intercept first (1).
struct CensoredThreshold {
  double lo;
  double hi;
  std::vector<double> x;
};

struct AftFit {
  std::vector<double> beta; ///< one per covariate column, in the columns' units
  double log_sigma;         ///< ln sigma (sigma = 1 / Weibull shape)
  /// Covariance of (beta..., ln sigma); NaN entries when the information is not positive
  /// definite (a flat likelihood: too few distinct thresholds).
  Eigen::MatrixXd covariance;
  double log_likelihood;
  double aic; ///< 2 (parameters) - 2 log-likelihood
  int parameters;
  int observations;
};

/// ln P(threshold in its interval) for a linear predictor mu = x . beta and sigma.
[[nodiscard]] double aft_log_probability(const CensoredThreshold& t, double mu, double sigma);
/// P(T <= t) at linear predictor mu: 1 - exp(-exp((ln t - mu) / sigma)).
[[nodiscard]] double aft_cdf(double t, double mu, double sigma);
/// The p-quantile exp(mu + sigma ln(-ln(1 - p))).
[[nodiscard]] double aft_quantile(double p, double mu, double sigma);

/// Maximum likelihood over every observation (all with as many covariates, the first the
/// intercept). Throws std::invalid_argument for no observations, rows of unequal length,
/// lo > hi, lo < 0 or a non-finite covariate.
[[nodiscard]] AftFit fit_weibull_aft(const std::vector<CensoredThreshold>& data);

} // namespace dermadyn::fit
