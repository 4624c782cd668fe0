// Parameter uncertainty (fit/uncertainty, fit/specimens): the residual statistics against AR(1)
// noise of known autocorrelation time, the Wald intervals against ordinary least squares' closed
// form, their coverage under correlated noise (and the naive intervals' failure there), the
// bootstrap's percentiles, the specimens' corridors, and the QLV fit's intervals holding the
// set it was synthesized from.
#include "fit/qlv_fit.hpp"
#include "fit/specimens.hpp"
#include "fit/synthesize.hpp"
#include "fit/uncertainty.hpp"
#include "material/material.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace dermadyn::fit {
namespace {

/// AR(1) noise e_k = rho e_{k-1} + sqrt(1 - rho^2) sigma w_k: stationary variance sigma^2,
/// integrated autocorrelation time (1 + rho) / (1 - rho).
std::vector<double> ar1(std::size_t n, double rho, double sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> w(0.0, 1.0);
  std::vector<double> e(n);
  double prev = sigma * w(rng);
  for (std::size_t k = 0; k < n; ++k) {
    prev = rho * prev + std::sqrt(1.0 - rho * rho) * sigma * w(rng);
    e[k] = prev;
  }
  return e;
}

TEST(Uncertainty, ResidualStatisticsFindTheAutocorrelationTimeOfAr1Noise) {
  const ResidualStatistics white = residual_statistics(ar1(100000, 0.0, 2.0, 1));
  EXPECT_NEAR(white.variance, 4.0, 0.1);
  EXPECT_NEAR(white.correlation_samples, 1.0, 0.25);
  const ResidualStatistics red = residual_statistics(ar1(100000, 0.8, 2.0, 2));
  EXPECT_NEAR(red.correlation_samples, 9.0, 0.2 * 9.0); // (1 + 0.8) / (1 - 0.8)
  EXPECT_EQ(residual_statistics(std::vector<double>(10, 1.0)).correlation_samples, 1.0);
}

TEST(Uncertainty, NormalQuantileIsTheTwoSidedOne) {
  EXPECT_NEAR(normal_quantile(0.95), 1.959963985, 1e-8);
  EXPECT_NEAR(normal_quantile(0.6826894921), 1.0, 1e-8);
  EXPECT_THROW((void)normal_quantile(1.0), std::invalid_argument);
}

/// y = p0 + p1 x on x = 0..n-1, with residuals of the trial line against `y`.
LinearisedProblem line_problem(const std::vector<double>& y, double variance) {
  LinearisedProblem p;
  p.residuals = [y](const std::vector<double>& q) {
    std::vector<double> r(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) {
      r[i] = q[0] + q[1] * static_cast<double>(i) - y[i];
    }
    return r;
  };
  p.objective_weight.assign(y.size(), 1.0);
  p.score_variance.assign(y.size(), variance);
  p.lower = {-1e9, -1e9};
  p.upper = {1e9, 1e9};
  p.step = {1e-3, 1e-3};
  p.names = {"intercept", "slope"};
  return p;
}

/// The least-squares line through y.
std::vector<double> ols(const std::vector<double>& y) {
  const auto n = static_cast<double>(y.size());
  double sx = 0.0;
  double sy = 0.0;
  double sxx = 0.0;
  double sxy = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const auto x = static_cast<double>(i);
    sx += x;
    sy += y[i];
    sxx += x * x;
    sxy += x * y[i];
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return {(sy - slope * sx) / n, slope};
}

/// p0 + p1 i for i = 0..n-1 with white noise of SD sigma.
std::vector<double> noisy_line(std::size_t n, double sigma, std::uint64_t seed, double p0,
                               double p1) {
  std::vector<double> y = ar1(n, 0.0, sigma, seed);
  for (std::size_t i = 0; i < n; ++i) {
    y[i] += p0 + p1 * static_cast<double>(i);
  }
  return y;
}

TEST(Uncertainty, WaldIntervalsOfALineAreOrdinaryLeastSquaresClosedForm) {
  const std::vector<double> y = noisy_line(50, 0.3, 5, 1.0, 0.5);
  LinearisedProblem p = line_problem(y, 0.09);
  p.x = ols(y);
  const Uncertainty u = linearised_intervals(p, 0.95);
  // Var(slope) = sigma^2 / Sxx, Var(intercept) = sigma^2 sum x^2 / (n Sxx).
  const double n = 50.0;
  const double sxx = n * (n * n - 1.0) / 12.0;
  const double sum_x2 = (n - 1.0) * n * (2.0 * n - 1.0) / 6.0;
  EXPECT_NEAR(u.parameters[1].standard_error, std::sqrt(0.09 / sxx), 1e-9);
  EXPECT_NEAR(u.parameters[0].standard_error, std::sqrt(0.09 * sum_x2 / (n * sxx)), 1e-9);
  EXPECT_NEAR(u.parameters[1].upper - u.parameters[1].value, 1.959963985 * std::sqrt(0.09 / sxx),
              1e-9);
  // corr(intercept, slope) = -mean x / sqrt(mean x^2).
  EXPECT_NEAR(u.correlation[0][1], -24.5 / std::sqrt(sum_x2 / n), 1e-9);
  EXPECT_DOUBLE_EQ(u.correlation[0][0], 1.0);
}

TEST(Uncertainty, AScaleErrorOfTheDataAddsItsShareInQuadrature) {
  // y = p0 + p1 x read with its scale wrong by e (SD 1 %, a section measured once): the
  // least-squares line moves by e (p0, p1), so each SE^2 gains (0.01 p_j)^2 over the noise's.
  const std::vector<double> y = noisy_line(40, 0.05, 7, 2.0, 0.5);
  LinearisedProblem p = line_problem(y, 0.0025);
  p.x = ols(y);
  const Uncertainty noise_only = linearised_intervals(p, 0.95);
  SystematicError scale{"scale", {}};
  for (const double v : y) {
    scale.residual_step.push_back(-0.01 * v); // r = model - y (1 + e)
  }
  p.systematic = {scale};
  const Uncertainty both = linearised_intervals(p, 0.95);
  for (std::size_t j = 0; j < 2; ++j) {
    const double shift = 0.01 * p.x[j];
    const double se0 = noise_only.parameters[j].standard_error;
    EXPECT_NEAR(both.parameters[j].standard_error, std::sqrt(se0 * se0 + shift * shift), 1e-9);
  }
  EXPECT_NE(both.method.find("1 systematic error(s)"), std::string::npos) << both.method;
  p.systematic[0].residual_step.pop_back();
  EXPECT_THROW((void)linearised_intervals(p, 0.95), std::invalid_argument);
}

TEST(Uncertainty, IntervalsHoldTheTruthUnderCorrelatedNoiseAndNaiveOnesDoNot) {
  int covered = 0;
  int covered_naive = 0;
  const int seeds = 200;
  for (int s = 0; s < seeds; ++s) {
    std::vector<double> y = ar1(2000, 0.9, 0.2, 100 + static_cast<std::uint64_t>(s));
    for (std::size_t i = 0; i < y.size(); ++i) {
      y[i] += 1.0 + 0.001 * static_cast<double>(i);
    }
    const std::vector<double> x = ols(y);
    std::vector<double> r(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) {
      r[i] = x[0] + x[1] * static_cast<double>(i) - y[i];
    }
    const ResidualStatistics st = residual_statistics(r);
    for (const double tau : {st.correlation_samples, 1.0}) {
      LinearisedProblem p = line_problem(y, st.variance * tau);
      p.x = x;
      const ParameterInterval slope = linearised_intervals(p, 0.95).parameters[1];
      const bool in = slope.lower <= 0.001 && 0.001 <= slope.upper;
      (tau == 1.0 ? covered_naive : covered) += in ? 1 : 0;
    }
  }
  EXPECT_GE(covered, 0.88 * seeds);      // 95 % nominal; batch means is a little short of it
  EXPECT_LT(covered_naive, 0.6 * seeds); // tau = 19: the naive intervals are 4.4 times too narrow
  std::printf("AR(1) rho 0.9: intervals with tau hold the slope in %d of %d, naive ones %d\n",
              covered, seeds, covered_naive);
}

TEST(Uncertainty, GaussNewtonFinishesALeastSquaresMinimumAndRespectsBounds) {
  std::vector<double> y = ar1(40, 0.0, 0.1, 9);
  for (std::size_t i = 0; i < y.size(); ++i) {
    y[i] += 2.0 - 0.05 * static_cast<double>(i);
  }
  LinearisedProblem p = line_problem(y, 0.01);
  const auto sse = [&p](const std::vector<double>& q) {
    double s = 0.0;
    for (const double r : p.residuals(q)) {
      s += r * r;
    }
    return s;
  };
  p.x = {1.5, 0.0}; // far from the minimum: one step of a linear problem reaches it
  const std::vector<double> x = gauss_newton_polish(p, sse, 5);
  const std::vector<double> exact = ols(y);
  EXPECT_NEAR(x[0], exact[0], 1e-7);
  EXPECT_NEAR(x[1], exact[1], 1e-9);
  // With the slope bounded below at 0 and started there, it stays; the intercept moves to the
  // mean, and its interval at the slope's bound is one-sided.
  p.lower = {-1e9, 0.0};
  p.x = {0.0, 0.0};
  const std::vector<double> held = gauss_newton_polish(p, sse, 5);
  EXPECT_EQ(held[1], 0.0);
  double mean = 0.0;
  for (const double v : y) {
    mean += v / static_cast<double>(y.size());
  }
  EXPECT_NEAR(held[0], mean, 1e-7);
  p.x = held;
  const ParameterInterval slope = linearised_intervals(p, 0.95).parameters[1];
  EXPECT_EQ(slope.lower, 0.0);
  EXPECT_GT(slope.upper, 0.0);
}

TEST(Uncertainty, ADirectionTheDataDoNotDetermineLeavesNaN) {
  LinearisedProblem p;
  p.residuals = [](const std::vector<double>& q) { // only q0 + q1 matters; q2 is a line's slope
    std::vector<double> r;
    for (int i = 0; i < 20; ++i) {
      r.push_back(q[0] + q[1] + q[2] * i - 0.1 * ((i * 7) % 5));
    }
    return r;
  };
  p.objective_weight.assign(20, 1.0);
  p.score_variance.assign(20, 0.01);
  p.x = {0.1, 0.1, 0.0};
  p.lower = {-1, -1, -1};
  p.upper = {1, 1, 1};
  p.step = {1e-4, 1e-4, 1e-4};
  p.names = {"a", "b", "c"};
  const Uncertainty u = linearised_intervals(p, 0.95);
  EXPECT_TRUE(std::isnan(u.parameters[0].standard_error));
  EXPECT_TRUE(std::isnan(u.parameters[1].standard_error));
  EXPECT_TRUE(std::isfinite(u.parameters[2].standard_error));
}

TEST(Uncertainty, BootstrapPercentilesAndSpread) {
  std::vector<std::vector<double>> samples;
  for (int k = 0; k <= 100; ++k) {
    samples.push_back({static_cast<double>(k), 2.0 * k + (k % 2)});
  }
  const Uncertainty u = bootstrap_intervals(samples, {50.0, 100.0}, {"a", "b"}, 0.9);
  EXPECT_DOUBLE_EQ(u.parameters[0].lower, 5.0); // the 5th and 95th percentiles of 0..100
  EXPECT_DOUBLE_EQ(u.parameters[0].upper, 95.0);
  EXPECT_NEAR(u.parameters[0].standard_error, std::sqrt(101.0 * 102.0 / 12.0), 1e-9);
  EXPECT_NEAR(u.correlation[0][1], 1.0, 1e-3);
  EXPECT_THROW((void)bootstrap_intervals({{1.0}}, {1.0}, {"a"}, 0.95), std::invalid_argument);
}

LabCurve scaled(const LabCurve& c, double stress_factor, double time_factor) {
  LabCurve out = c;
  for (double& s : out.true_stress_MPa) {
    s *= stress_factor;
  }
  for (double& t : out.time_ms) {
    t *= time_factor;
  }
  return out;
}

TEST(Specimens, CorridorsAreTheMeanAndItsBounds) {
  const material::Material law = material::builtin("skin-average");
  const LabCurve sr = synthetic_relaxation(law, {0.0, 1, 40, 1000});
  const SpecimenCorridor r = relaxation_corridor({scaled(sr, 0.9, 1.0), scaled(sr, 1.1, 1.0)});
  const std::size_t i = sr.time_ms.size() / 2;
  EXPECT_EQ(r.average.time_ms.size(), sr.time_ms.size());
  EXPECT_NEAR(r.average.true_stress_MPa[i], sr.true_stress_MPa[i], 1e-12);
  // Two curves at 0.9 s and 1.1 s: SD = 0.1 s sqrt 2.
  EXPECT_NEAR(r.upper.true_stress_MPa[i] - r.average.true_stress_MPa[i],
              0.1 * std::sqrt(2.0) * sr.true_stress_MPa[i], 1e-12);
  const LabCurve dt = synthetic_tension(law, {0.0, 1, 40, 1000});
  const SpecimenCorridor t = tension_corridor({dt, dt}, 50);
  ASSERT_EQ(t.average.time_ms.size(), t.average.stretch.size());
  EXPECT_NEAR(t.average.time_ms.back(), dt.time_ms.back(), 1e-9); // time carried along
  EXPECT_NEAR(t.upper.true_stress_MPa[30], t.average.true_stress_MPa[30], 1e-12); // SD 0
  EXPECT_THROW((void)tension_corridor({}), std::invalid_argument);
}

TEST(Uncertainty, TheQlvFitsIntervalsHoldTheSetItWasSynthesizedFrom) {
  const material::Material truth = material::builtin("skin-average");
  const auto& p = std::get<material::QlvOgdenDamage>(truth).parameters();
  const std::vector<double> x_true{
      p.ogden.terms[0].mu_MPa, p.ogden.terms[0].alpha, p.prony.terms[0].g, p.prony.terms[1].g,
      p.prony.terms[2].g,      p.prony.terms[3].g,     p.prony.terms[4].g};
  QlvFitOptions o;
  o.base = p;
  o.search = {2, 3000, 1e-8};
  const SynthOptions noise{2.0, 3, 40, 1000};
  const QlvFit q =
      fit_qlv({synthetic_relaxation(truth, noise)}, {synthetic_tension(truth, noise)}, o);
  ASSERT_EQ(q.uncertainty.parameters.size(), 7U);
  int inside = 0;
  for (std::size_t j = 0; j < 7; ++j) {
    const ParameterInterval& e = q.uncertainty.parameters[j];
    std::printf("%-10s %.5g [%.5g, %.5g] truth %.5g\n", e.name.c_str(), e.value, e.lower, e.upper,
                x_true[j]);
    EXPECT_TRUE(std::isfinite(e.standard_error)) << e.name;
    inside += e.lower <= x_true[j] && x_true[j] <= e.upper ? 1 : 0;
  }
  EXPECT_GE(inside, 6);
  EXPECT_EQ(q.uncertainty.parameters[0].name, "mu_1_MPa");
  EXPECT_LT(q.uncertainty.correlation[0][1], -0.5); // Ogden mu and alpha trade off
}

} // namespace
} // namespace dermadyn::fit
