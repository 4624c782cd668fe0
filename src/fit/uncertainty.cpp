#include "fit/uncertainty.hpp"

#include "fit/eigen_dense.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <limits>
#include <stdexcept>

namespace dermadyn::fit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool admissible(const std::vector<double>& r, std::size_t n) {
  return r.size() == n &&
         std::all_of(r.begin(), r.end(), [](double v) { return std::isfinite(v); });
}

/// dr/dx_j by central differences, one-sided where x_j +- h leaves the bounds; empty when the
/// law cannot follow at any of the points needed.
std::vector<double> jacobian_column(const LinearisedProblem& p, const std::vector<double>& r0,
                                    std::size_t j) {
  const double h = p.step[j];
  const bool up = p.x[j] + h <= p.upper[j];
  const bool down = p.x[j] - h >= p.lower[j];
  std::vector<double> plus = p.x;
  std::vector<double> minus = p.x;
  plus[j] += up ? h : 0.0;
  minus[j] -= down ? h : 0.0;
  const std::vector<double> rp = up ? p.residuals(plus) : r0;
  const std::vector<double> rm = down ? p.residuals(minus) : r0;
  const double span = plus[j] - minus[j];
  if (span <= 0.0 || !admissible(rp, r0.size()) || !admissible(rm, r0.size())) {
    return {};
  }
  std::vector<double> column(r0.size());
  for (std::size_t i = 0; i < r0.size(); ++i) {
    column[i] = (rp[i] - rm[i]) / span;
  }
  return column;
}

/// Values x, standard errors, Wald intervals x +- z SE clipped to [lower, upper] (at a bound:
/// one-sided from it) and correlations from a covariance (NaN rows stay NaN).
Uncertainty from_covariance(const Eigen::MatrixXd& v, const std::vector<double>& x,
                            const std::vector<std::string>& names, const std::vector<double>& lower,
                            const std::vector<double>& upper, double z) {
  Uncertainty out;
  const auto n = static_cast<std::size_t>(v.rows());
  for (std::size_t j = 0; j < n; ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    const double se = v(jj, jj) >= 0.0 ? std::sqrt(v(jj, jj)) : kNaN;
    const double lo = std::isfinite(se) ? std::max(lower[j], x[j] - z * se) : kNaN;
    const double hi = std::isfinite(se) ? std::min(upper[j], x[j] + z * se) : kNaN;
    out.parameters.push_back({names[j], x[j], se, lo, hi});
  }
  out.correlation.assign(n, std::vector<double>(n, kNaN));
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t k = 0; k < n; ++k) {
      const double sj = out.parameters[j].standard_error;
      const double sk = out.parameters[k].standard_error;
      if (std::isfinite(sj) && std::isfinite(sk) && sj > 0.0 && sk > 0.0) {
        out.correlation[j][k] =
            v(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k)) / (sj * sk);
      }
    }
  }
  return out;
}

/// A^+ of the unit-diagonal-scaled A over the parameters not `held` (their rows and columns
/// zero), with the parameters involved in a direction the data do not determine marked.
Eigen::MatrixXd scaled_pseudo_inverse(const Eigen::MatrixXd& a, const std::vector<bool>& held,
                                      std::vector<bool>& undetermined) {
  std::vector<Eigen::Index> free;
  for (std::size_t j = 0; j < held.size(); ++j) {
    if (!held[j]) {
      free.push_back(static_cast<Eigen::Index>(j));
    }
  }
  const auto m = static_cast<Eigen::Index>(free.size());
  Eigen::MatrixXd inverse = Eigen::MatrixXd::Zero(a.rows(), a.cols());
  if (m == 0) {
    return inverse;
  }
  Eigen::MatrixXd sub(m, m);
  for (Eigen::Index j = 0; j < m; ++j) {
    for (Eigen::Index k = 0; k < m; ++k) {
      sub(j, k) = a(free[static_cast<std::size_t>(j)], free[static_cast<std::size_t>(k)]);
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(sub);
  const Eigen::VectorXd& lambda = eig.eigenvalues();
  const double cut = 1e-10 * lambda.cwiseAbs().maxCoeff();
  Eigen::MatrixXd sub_inverse = Eigen::MatrixXd::Zero(m, m);
  for (Eigen::Index k = 0; k < m; ++k) {
    const Eigen::VectorXd u = eig.eigenvectors().col(k);
    if (lambda(k) > cut) {
      sub_inverse += u * u.transpose() / lambda(k);
      continue;
    }
    for (Eigen::Index j = 0; j < m; ++j) {
      if (std::abs(u(j)) > 1e-3) {
        undetermined[static_cast<std::size_t>(free[static_cast<std::size_t>(j)])] = true;
      }
    }
  }
  for (Eigen::Index j = 0; j < m; ++j) {
    for (Eigen::Index k = 0; k < m; ++k) {
      inverse(free[static_cast<std::size_t>(j)], free[static_cast<std::size_t>(k)]) =
          sub_inverse(j, k);
    }
  }
  return inverse;
}

void check_lengths(const LinearisedProblem& p) {
  const std::size_t n = p.x.size();
  if (p.lower.size() != n || p.upper.size() != n || p.step.size() != n || p.names.size() != n ||
      p.objective_weight.size() != p.score_variance.size()) {
    throw std::invalid_argument("linearised_intervals: expected inputs of equal lengths");
  }
  for (const SystematicError& e : p.systematic) {
    if (e.residual_step.size() != p.objective_weight.size()) {
      throw std::invalid_argument("linearised_intervals: expected a systematic error's "
                                  "residual steps as many as the points");
    }
  }
}

/// The residuals at the minimum and their Jacobian.
struct Linear {
  bool admissible = false;
  Eigen::VectorXd r;
  Eigen::MatrixXd jac;
  std::vector<bool> undetermined; ///< no admissible difference for the parameter
};

Linear linearise(const LinearisedProblem& p) {
  Linear lin;
  const std::vector<double> r0 = p.residuals(p.x);
  lin.admissible = admissible(r0, p.objective_weight.size());
  if (!lin.admissible) {
    return lin;
  }
  const auto n = static_cast<Eigen::Index>(p.x.size());
  lin.r = Eigen::Map<const Eigen::VectorXd>(r0.data(), static_cast<Eigen::Index>(r0.size()));
  lin.jac.resize(static_cast<Eigen::Index>(r0.size()), n);
  lin.undetermined.assign(p.x.size(), false);
  for (Eigen::Index j = 0; j < n; ++j) {
    const std::vector<double> column = jacobian_column(p, r0, static_cast<std::size_t>(j));
    lin.undetermined[static_cast<std::size_t>(j)] = column.empty();
    for (Eigen::Index i = 0; i < lin.jac.rows(); ++i) {
      lin.jac(i, j) = column.empty() ? 0.0 : column[static_cast<std::size_t>(i)];
    }
  }
  return lin;
}

/// Parameters at (within 1e-9 of the range of) a bound.
std::vector<bool> at_bound(const LinearisedProblem& p) {
  std::vector<bool> active(p.x.size());
  for (std::size_t j = 0; j < p.x.size(); ++j) {
    const double tol = 1e-9 * (p.upper[j] - p.lower[j]);
    active[j] = p.x[j] - p.lower[j] <= tol || p.upper[j] - p.x[j] <= tol;
  }
  return active;
}

/// A (info) and B (score) over the parameters not `held`, scaled to unit diagonal by d, and
/// the parameters they cannot determine marked.
struct Normal {
  Eigen::MatrixXd inverse; ///< of the scaled A (pseudo-inverse; zero rows for held ones)
  Eigen::MatrixXd score;   ///< scaled B
  Eigen::VectorXd d;
  std::vector<bool> undetermined;
};

Normal normal_equations(const Linear& lin, const LinearisedProblem& p,
                        const std::vector<bool>& held) {
  const auto n = lin.jac.cols();
  Eigen::MatrixXd jac = lin.jac;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (held[static_cast<std::size_t>(j)]) {
      jac.col(j).setZero();
    }
  }
  const Eigen::Map<const Eigen::VectorXd> a(p.objective_weight.data(), jac.rows());
  const Eigen::Map<const Eigen::VectorXd> b(p.score_variance.data(), jac.rows());
  Normal ne;
  ne.undetermined = lin.undetermined;
  const Eigen::MatrixXd info = jac.transpose() * a.asDiagonal() * jac;
  ne.d = info.diagonal().cwiseSqrt();
  for (Eigen::Index j = 0; j < n; ++j) {
    if (!(ne.d(j) > 0.0)) {
      ne.undetermined[static_cast<std::size_t>(j)] = !held[static_cast<std::size_t>(j)];
      ne.d(j) = 1.0;
    }
  }
  const Eigen::MatrixXd dinv = ne.d.asDiagonal().inverse();
  ne.inverse = scaled_pseudo_inverse(dinv * info * dinv, held, ne.undetermined);
  ne.score = dinv * (jac.transpose() * b.asDiagonal() * jac) * dinv;
  return ne;
}

/// -A^+ J^T W g over the parameters not `held` (zero for those and the undetermined): the
/// first-order change of the minimum when the residuals change by g.
Eigen::VectorXd minimum_change(const Linear& lin, const LinearisedProblem& p, const Normal& ne,
                               const std::vector<bool>& held, const Eigen::VectorXd& g) {
  const Eigen::Map<const Eigen::VectorXd> a(p.objective_weight.data(), lin.jac.rows());
  Eigen::MatrixXd jac = lin.jac;
  for (Eigen::Index j = 0; j < jac.cols(); ++j) {
    if (held[static_cast<std::size_t>(j)] || ne.undetermined[static_cast<std::size_t>(j)]) {
      jac.col(j).setZero();
    }
  }
  const Eigen::MatrixXd dinv = ne.d.asDiagonal().inverse();
  return -(dinv * ne.inverse * dinv) * (jac.transpose() * (a.asDiagonal() * g));
}

/// The sandwich covariance of the parameters not `held` (NaN for the undetermined ones; zero
/// for the held ones).
Eigen::MatrixXd sandwich(const Linear& lin, const LinearisedProblem& p,
                         const std::vector<bool>& held) {
  const Normal ne = normal_equations(lin, p, held);
  const Eigen::MatrixXd dinv = ne.d.asDiagonal().inverse();
  Eigen::MatrixXd v = dinv * (ne.inverse * ne.score * ne.inverse) * dinv;
  for (const SystematicError& e : p.systematic) {
    const Eigen::Map<const Eigen::VectorXd> g(e.residual_step.data(), lin.jac.rows());
    const Eigen::VectorXd s = minimum_change(lin, p, ne, held, g);
    v += s * s.transpose();
  }
  for (Eigen::Index j = 0; j < v.rows(); ++j) {
    if (ne.undetermined[static_cast<std::size_t>(j)]) {
      v.row(j).setConstant(kNaN);
      v.col(j).setConstant(kNaN);
    }
  }
  return v;
}

/// The Gauss-Newton step -A^+ J^T W r over the parameters not `held` (zero for those).
Eigen::VectorXd gauss_newton_step(const Linear& lin, const LinearisedProblem& p,
                                  const std::vector<bool>& held) {
  return minimum_change(lin, p, normal_equations(lin, p, held), held, lin.r);
}

} // namespace

ResidualStatistics residual_statistics(std::span<const double> r) {
  const std::size_t n = r.size();
  double ss = 0.0;
  for (const double v : r) {
    ss += v * v;
  }
  const double variance = n > 0 ? ss / static_cast<double>(n) : 0.0;
  if (n < 16 || variance <= 0.0) {
    return {variance, 1.0};
  }
  const auto b = static_cast<std::size_t>(std::sqrt(static_cast<double>(n)));
  const std::size_t batches = n / b;
  double sum_means2 = 0.0;
  for (std::size_t k = 0; k < batches; ++k) {
    double s = 0.0;
    for (std::size_t i = k * b; i < (k + 1) * b; ++i) {
      s += r[i];
    }
    const double mean = s / static_cast<double>(b);
    sum_means2 += mean * mean;
  }
  const double tau = static_cast<double>(b) * sum_means2 / static_cast<double>(batches) / variance;
  return {variance, std::max(1.0, tau)};
}

std::vector<double> local_variance(std::span<const double> r) {
  const std::size_t n = r.size();
  if (n < 16) {
    const double variance = residual_statistics(r).variance;
    return std::vector<double>(n, variance);
  }
  const auto b = static_cast<std::size_t>(std::sqrt(static_cast<double>(n)));
  const std::size_t batches = n / b;
  const auto batch_of = [&](std::size_t i) { return std::min(i / b, batches - 1); };
  std::vector<double> sum(batches, 0.0);
  std::vector<double> count(batches, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    sum[batch_of(i)] += r[i] * r[i];
    count[batch_of(i)] += 1.0;
  }
  std::vector<double> smoothed(batches);
  for (std::size_t k = 0; k < batches; ++k) {
    const std::size_t lo = k >= 2 ? k - 2 : 0;
    const std::size_t hi = std::min(batches - 1, k + 2);
    double s = 0.0;
    double c = 0.0;
    for (std::size_t j = lo; j <= hi; ++j) {
      s += sum[j];
      c += count[j];
    }
    smoothed[k] = s / c;
  }
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = smoothed[batch_of(i)];
  }
  return out;
}

double normal_quantile(double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw std::invalid_argument(
        fmt::format("confidence: expected a level in (0, 1), found {}", confidence));
  }
  // z with erf(z / sqrt 2) = confidence, by bisection (erf is monotonic; 200 halvings of
  // [0, 40] reach the double's resolution).
  double lo = 0.0;
  double hi = 40.0;
  for (int k = 0; k < 200 && hi - lo > 1e-15; ++k) {
    const double mid = 0.5 * (lo + hi);
    (std::erf(mid / std::sqrt(2.0)) < confidence ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Uncertainty linearised_intervals(const LinearisedProblem& p, double confidence) {
  check_lengths(p);
  const double z = normal_quantile(confidence);
  const auto n = static_cast<Eigen::Index>(p.x.size());
  const Linear lin = linearise(p);
  if (!lin.admissible) { // nothing to linearise: all undetermined
    Uncertainty out =
        from_covariance(Eigen::MatrixXd::Constant(n, n, kNaN), p.x, p.names, p.lower, p.upper, z);
    out.confidence = confidence;
    out.method = "linearised at the minimum: the law cannot follow the curves there";
    return out;
  }
  // Every parameter free, also one at its bound (its clipped interval is then one-sided):
  // holding it there would narrow the others' intervals to those of a fit that knows it is 0,
  // which understated the spread over 10 noise seeds up to 3.7 times (docs/theory.md
  // section 10).
  Uncertainty out = from_covariance(sandwich(lin, p, std::vector<bool>(p.x.size(), false)), p.x,
                                    p.names, p.lower, p.upper, z);
  out.confidence = confidence;
  out.method = "linearised at the minimum (Wald intervals from the sandwich covariance, each "
               "record's residual variance and autocorrelation time by batch means; one-sided "
               "from a bound a parameter is at)";
  if (!p.systematic.empty()) {
    std::vector<std::string> names;
    for (const SystematicError& e : p.systematic) {
      names.push_back(e.name);
    }
    out.method += fmt::format(", with {} systematic error(s) of records propagated to first "
                              "order: {}",
                              names.size(), fmt::join(names, "; "));
  }
  return out;
}

std::vector<double> gauss_newton_polish(const LinearisedProblem& p,
                                        const std::function<double(const std::vector<double>&)>& f,
                                        int iterations) {
  check_lengths(p);
  LinearisedProblem q = p;
  double best = f(q.x);
  for (int k = 0; k < iterations && std::isfinite(best); ++k) {
    const Linear lin = linearise(q);
    if (!lin.admissible) {
      break;
    }
    const std::vector<bool> held = at_bound(q);
    const Eigen::VectorXd step = gauss_newton_step(lin, q, held);
    bool improved = false;
    for (double scale = 1.0; scale > 0.03 && !improved; scale *= 0.5) {
      std::vector<double> trial = q.x;
      for (std::size_t j = 0; j < trial.size(); ++j) {
        trial[j] = std::clamp(trial[j] + scale * step(static_cast<Eigen::Index>(j)), q.lower[j],
                              q.upper[j]);
      }
      const double value = f(trial);
      if (value < best) {
        best = value;
        q.x = trial;
        improved = true;
      }
    }
    if (!improved) {
      break;
    }
  }
  return q.x;
}

Uncertainty bootstrap_intervals(const std::vector<std::vector<double>>& samples,
                                const std::vector<double>& x, const std::vector<std::string>& names,
                                double confidence) {
  (void)normal_quantile(confidence); // checks the level
  const std::size_t n = x.size();
  if (samples.size() < 2 || names.size() != n ||
      std::any_of(samples.begin(), samples.end(),
                  [n](const std::vector<double>& s) { return s.size() != n; })) {
    throw std::invalid_argument("bootstrap_intervals: expected at least 2 samples of the "
                                "parameter vector's length");
  }
  const auto m = static_cast<double>(samples.size());
  std::vector<double> mean(n, 0.0);
  for (const std::vector<double>& s : samples) {
    for (std::size_t j = 0; j < n; ++j) {
      mean[j] += s[j] / m;
    }
  }
  Eigen::MatrixXd v =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (const std::vector<double>& s : samples) {
    for (std::size_t j = 0; j < n; ++j) {
      for (std::size_t k = 0; k < n; ++k) {
        v(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k)) +=
            (s[j] - mean[j]) * (s[k] - mean[k]) / (m - 1.0);
      }
    }
  }
  const std::vector<double> above(n, std::numeric_limits<double>::infinity());
  const std::vector<double> below(n, -std::numeric_limits<double>::infinity());
  // The Wald intervals are replaced by the percentiles below.
  Uncertainty out = from_covariance(v, x, names, below, above, normal_quantile(confidence));
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<double> column;
    for (const std::vector<double>& s : samples) {
      column.push_back(s[j]);
    }
    std::sort(column.begin(), column.end());
    const auto at = [&](double q) { // linear interpolation between order statistics
      const double pos = q * (m - 1.0);
      const auto i = static_cast<std::size_t>(std::floor(pos));
      const std::size_t k = std::min(i + 1, column.size() - 1);
      return column[i] + (pos - static_cast<double>(i)) * (column[k] - column[i]);
    };
    out.parameters[j].lower = std::min(x[j], at(0.5 * (1.0 - confidence)));
    out.parameters[j].upper = std::max(x[j], at(0.5 * (1.0 + confidence)));
  }
  out.confidence = confidence;
  out.method = fmt::format("bootstrap over specimens ({} refits to curves drawn with "
                           "replacement; percentile intervals)",
                           samples.size());
  return out;
}

} // namespace dermadyn::fit
