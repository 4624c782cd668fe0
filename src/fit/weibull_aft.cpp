#include "fit/weibull_aft.hpp" // brings fit/eigen_dense.hpp first

#include "fit/optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace dermadyn::fit {
namespace {

void check(const std::vector<CensoredThreshold>& data) {
  if (data.empty()) {
    throw std::invalid_argument("Weibull AFT: expected at least one threshold, found none");
  }
  for (std::size_t i = 0; i < data.size(); ++i) {
    const CensoredThreshold& t = data[i];
    if (t.x.size() != data.front().x.size() || t.x.empty()) {
      throw std::invalid_argument(
          fmt::format("Weibull AFT: threshold {}: expected {} covariates, found {}", i + 1,
                      data.front().x.size(), t.x.size()));
    }
    if (!(t.lo >= 0.0) || !(t.hi >= t.lo) || (t.lo == 0.0 && t.hi == 0.0)) {
      throw std::invalid_argument(
          fmt::format("Weibull AFT: threshold {}: expected 0 <= lo <= hi, hi > 0, found ({}, {}]",
                      i + 1, t.lo, t.hi));
    }
    for (const double v : t.x) {
      if (!std::isfinite(v)) {
        throw std::invalid_argument(
            fmt::format("Weibull AFT: threshold {}: expected finite covariates", i + 1));
      }
    }
  }
}

/// Centring and scaling of the covariate columns after the intercept.
struct Scaling {
  std::vector<double> mean;
  std::vector<double> scale;
};

Scaling scaling(const std::vector<CensoredThreshold>& data) {
  const std::size_t p = data.front().x.size();
  Scaling s{std::vector<double>(p, 0.0), std::vector<double>(p, 1.0)};
  for (std::size_t j = 1; j < p; ++j) {
    double sum = 0.0;
    double squares = 0.0;
    for (const CensoredThreshold& t : data) {
      sum += t.x[j];
      squares += t.x[j] * t.x[j];
    }
    const double n = double(data.size());
    s.mean[j] = sum / n;
    const double var = std::max(0.0, squares / n - s.mean[j] * s.mean[j]);
    s.scale[j] = var > 0.0 ? std::sqrt(var) : 1.0;
  }
  return s;
}

/// A starting point: least squares of ln(a point in each interval) on the scaled covariates.
std::vector<double> start(const std::vector<CensoredThreshold>& data, const Scaling& s) {
  const std::size_t p = s.mean.size();
  Eigen::MatrixXd X(data.size(), p);
  Eigen::VectorXd y(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    const CensoredThreshold& t = data[i];
    for (std::size_t j = 0; j < p; ++j) {
      X(Eigen::Index(i), Eigen::Index(j)) = j == 0 ? 1.0 : (t.x[j] - s.mean[j]) / s.scale[j];
    }
    const double point = t.lo == 0.0        ? 0.7 * t.hi
                         : std::isinf(t.hi) ? 1.4 * t.lo
                                            : 0.5 * (t.lo + t.hi);
    y(Eigen::Index(i)) = std::log(point);
  }
  const Eigen::VectorXd b = X.colPivHouseholderQr().solve(y);
  const double rms = std::sqrt((X * b - y).squaredNorm() / double(data.size()));
  std::vector<double> x(b.data(), b.data() + b.size());
  x.push_back(std::log(std::clamp(rms, 0.05, 2.0)));
  return x;
}

} // namespace

double aft_log_probability(const CensoredThreshold& t, double mu, double sigma) {
  const auto ez = [&](double v) { return std::exp((std::log(v) - mu) / sigma); };
  if (t.lo == t.hi) { // exact: the density
    const double z = (std::log(t.lo) - mu) / sigma;
    return z - std::exp(z) - std::log(sigma * t.lo);
  }
  if (std::isinf(t.hi)) { // right-censored: S(lo)
    return -ez(t.lo);
  }
  if (t.lo == 0.0) { // left-censored: 1 - S(hi)
    return std::log(-std::expm1(-ez(t.hi)));
  }
  // S(lo) - S(hi) = S(lo) (1 - exp(-(e^z_hi - e^z_lo)))
  const double a = ez(t.lo);
  return -a + std::log(-std::expm1(-(ez(t.hi) - a)));
}

double aft_cdf(double t, double mu, double sigma) {
  return t > 0.0 ? -std::expm1(-std::exp((std::log(t) - mu) / sigma)) : 0.0;
}

double aft_quantile(double p, double mu, double sigma) {
  return std::exp(mu + sigma * std::log(-std::log1p(-p)));
}

AftFit fit_weibull_aft(const std::vector<CensoredThreshold>& data) {
  check(data);
  const Scaling s = scaling(data);
  const std::size_t p = s.mean.size();
  // Scaled rows: the search's covariates.
  std::vector<std::vector<double>> z;
  for (const CensoredThreshold& t : data) {
    std::vector<double> row(p);
    for (std::size_t j = 0; j < p; ++j) {
      row[j] = j == 0 ? 1.0 : (t.x[j] - s.mean[j]) / s.scale[j];
    }
    z.push_back(std::move(row));
  }
  const auto nll = [&](const std::vector<double>& q) {
    const double sigma = std::exp(q[p]);
    double sum = 0.0;
    for (std::size_t i = 0; i < data.size(); ++i) {
      double mu = 0.0;
      for (std::size_t j = 0; j < p; ++j) {
        mu += z[i][j] * q[j];
      }
      sum -= aft_log_probability(data[i], mu, sigma);
    }
    return std::isfinite(sum) ? sum : 1e300;
  };
  const std::vector<double> x0 = start(data, s);
  Problem problem;
  problem.objective = nll;
  for (std::size_t j = 0; j < p; ++j) {
    problem.lower.push_back(x0[j] - 20.0);
    problem.upper.push_back(x0[j] + 20.0);
  }
  problem.lower.push_back(-7.0); // sigma from 1e-3 (a near-deterministic threshold) ...
  problem.upper.push_back(3.0);  // ... to 20
  problem.initial_guesses = {x0};
  problem.initial_step.assign(p + 1, 0.5);
  const Minimum m = minimize(problem, {4, 4000, 1e-12});
  const std::vector<double>& q = m.x;

  // Observed information: a central-difference Hessian of the negative log-likelihood.
  const std::size_t n = p + 1;
  Eigen::MatrixXd H(n, n);
  const double h = 1e-4;
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a; b < n; ++b) {
      const auto at = [&](double da, double db) {
        std::vector<double> v = q;
        v[a] += da;
        v[b] += db;
        return nll(v);
      };
      const double d = (at(h, h) - at(h, -h) - at(-h, h) + at(-h, -h)) / (4.0 * h * h);
      H(Eigen::Index(a), Eigen::Index(b)) = H(Eigen::Index(b), Eigen::Index(a)) = d;
    }
  }
  // Back to the columns' units: beta_j = q_j / s_j (j > 0), beta_0 = q_0 - sum mean_j beta_j;
  // the same linear map J carries the covariance.
  Eigen::MatrixXd J = Eigen::MatrixXd::Identity(Eigen::Index(n), Eigen::Index(n));
  for (std::size_t j = 1; j < p; ++j) {
    J(Eigen::Index(j), Eigen::Index(j)) = 1.0 / s.scale[j];
    J(0, Eigen::Index(j)) = -s.mean[j] / s.scale[j];
  }
  const Eigen::VectorXd qv = Eigen::Map<const Eigen::VectorXd>(q.data(), Eigen::Index(n));
  const Eigen::VectorXd beta = J * qv;
  AftFit fit;
  fit.beta.assign(beta.data(), beta.data() + p);
  fit.log_sigma = q[p];
  const Eigen::LLT<Eigen::MatrixXd> llt(H);
  fit.covariance =
      llt.info() == Eigen::Success
          ? Eigen::MatrixXd(J *
                            llt.solve(Eigen::MatrixXd::Identity(Eigen::Index(n), Eigen::Index(n))) *
                            J.transpose())
          : Eigen::MatrixXd::Constant(Eigen::Index(n), Eigen::Index(n), NAN);
  fit.log_likelihood = -m.value;
  fit.parameters = int(n);
  fit.observations = int(data.size());
  fit.aic = 2.0 * double(n) - 2.0 * fit.log_likelihood;
  return fit;
}

} // namespace dermadyn::fit
