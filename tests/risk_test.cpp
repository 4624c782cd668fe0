// The merged injury risk function: the censored Weibull AFT fit against closed forms and known
// parameters, and the risk function over a synthetic study (issue 28).
#include "fit/weibull_aft.hpp"
#include "io/input_error.hpp"
#include "study/risk.hpp"
#include "study/study_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <random>

namespace dermadyn {
namespace {

using fit::CensoredThreshold;

/// An exact Weibull sample at the quantiles (i - 1/2) / n of scale lambda and shape k.
std::vector<CensoredThreshold> exact_sample(int n, double lambda, double k) {
  std::vector<CensoredThreshold> out;
  for (int i = 0; i < n; ++i) {
    const double u = (i + 0.5) / n;
    const double t = lambda * std::pow(-std::log1p(-u), 1.0 / k);
    out.push_back({t, t, {1.0}});
  }
  return out;
}

TEST(WeibullAft, MatchesTheClosedFormMaximumLikelihoodOfAnExactSample) {
  const std::vector<CensoredThreshold> data = exact_sample(200, 2.0, 3.0);
  // Independently: the shape solves sum t^k ln t / sum t^k - 1/k - mean ln t = 0 (bisection),
  // then lambda = (mean t^k)^(1/k).
  const auto g = [&](double k) {
    double a = 0.0, b = 0.0, c = 0.0;
    for (const CensoredThreshold& t : data) {
      a += std::pow(t.lo, k) * std::log(t.lo);
      b += std::pow(t.lo, k);
      c += std::log(t.lo);
    }
    return a / b - 1.0 / k - c / double(data.size());
  };
  double lo = 0.5, hi = 10.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) > 0.0 ? hi : lo) = mid;
  }
  const double k = 0.5 * (lo + hi);
  double mean = 0.0;
  for (const CensoredThreshold& t : data) {
    mean += std::pow(t.lo, k) / double(data.size());
  }
  const double lambda = std::pow(mean, 1.0 / k);
  const fit::AftFit f = fit::fit_weibull_aft(data);
  EXPECT_NEAR(std::exp(f.beta[0]), lambda, 1e-6 * lambda);
  EXPECT_NEAR(std::exp(-f.log_sigma), k, 1e-5 * k);
  EXPECT_EQ(f.parameters, 2);
  EXPECT_NEAR(f.aic, 4.0 - 2.0 * f.log_likelihood, 1e-12);
}

TEST(WeibullAft, CovarianceFollowsTheExtremeValueAsymptotics) {
  // For n exact observations Var(mu) = 1.1087 sigma^2 / n and Var(sigma) = 0.6079 sigma^2 / n
  // (the extreme-value distribution's information; Lawless 2003, sec. 5.2).
  const int n = 2000;
  const fit::AftFit f = fit::fit_weibull_aft(exact_sample(n, 2.0, 3.0));
  const double sigma = std::exp(f.log_sigma);
  EXPECT_NEAR(f.covariance(0, 0) * n / (sigma * sigma), 1.1087, 0.06);
  EXPECT_NEAR(f.covariance(1, 1) * n, 0.6079, 0.04); // of ln sigma: Var(sigma) / sigma^2
}

TEST(WeibullAft, AnIntervalsProbabilityIsTheDifferenceOfTheCdf) {
  const double mu = 0.4, sigma = 0.3;
  const double p = std::exp(fit::aft_log_probability({1.2, 1.9, {1.0}}, mu, sigma));
  EXPECT_NEAR(p, fit::aft_cdf(1.9, mu, sigma) - fit::aft_cdf(1.2, mu, sigma), 1e-14);
  EXPECT_NEAR(std::exp(fit::aft_log_probability({0.0, 1.9, {1.0}}, mu, sigma)),
              fit::aft_cdf(1.9, mu, sigma), 1e-14);
  EXPECT_NEAR(std::exp(fit::aft_log_probability({1.2, INFINITY, {1.0}}, mu, sigma)),
              1.0 - fit::aft_cdf(1.2, mu, sigma), 1e-14);
  EXPECT_NEAR(fit::aft_cdf(fit::aft_quantile(0.37, mu, sigma), mu, sigma), 0.37, 1e-14);
}

TEST(WeibullAft, RecoversCovariateEffectsFromBracketedAndCensoredThresholds) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const std::vector<double> beta{1.0, 0.5, -0.3};
  const double sigma = 0.2;
  std::vector<CensoredThreshold> data;
  int censored = 0;
  for (int i = 0; i < 400; ++i) {
    const std::vector<double> x{1.0, double(i % 2), -1.0 + 2.0 * uniform(rng)};
    const double mu = beta[0] * x[0] + beta[1] * x[1] + beta[2] * x[2];
    const double t = std::exp(mu + sigma * std::log(-std::log1p(-uniform(rng))));
    if (t > 5.0) { // never failed up to 5: right-censored
      data.push_back({5.0, INFINITY, x});
      ++censored;
      continue;
    }
    const double lo = 0.25 * std::floor(t / 0.25); // a study's velocity step
    data.push_back({lo, lo + 0.25, x});
  }
  EXPECT_GT(censored, 10);
  const fit::AftFit f = fit::fit_weibull_aft(data);
  for (std::size_t j = 0; j < beta.size(); ++j) {
    const double se = std::sqrt(f.covariance(Eigen::Index(j), Eigen::Index(j)));
    EXPECT_NEAR(f.beta[j], beta[j], 3.5 * se) << "beta " << j;
  }
  const double se = std::sqrt(f.covariance(3, 3));
  EXPECT_NEAR(f.log_sigma, std::log(sigma), 3.5 * se);
}

TEST(WeibullAft, RefusesBadThresholds) {
  EXPECT_THROW((void)fit::fit_weibull_aft({}), std::invalid_argument);
  EXPECT_THROW((void)fit::fit_weibull_aft({{2.0, 1.0, {1.0}}}), std::invalid_argument);
  EXPECT_THROW((void)fit::fit_weibull_aft({{1.0, 2.0, {1.0}}, {1.0, 2.0, {1.0, 3.0}}}),
               std::invalid_argument);
}

// ---- the risk function over a synthetic study ----

/// Two configurations of the built-in study (pectoral and abdomen spheres) with thresholds
/// from a known law: v*(m) = 60 m^-0.35 on the pectoral, 70 m^-0.2 on the abdomen, bracketed
/// on the study's 5 m/s grid.
struct Synthetic {
  study::StudyDefinition study;
  std::vector<study::Threshold> thresholds;
};

double true_threshold(int configuration, double mass_g) {
  return configuration == 0 ? 60.0 * std::pow(mass_g, -0.35) : 70.0 * std::pow(mass_g, -0.2);
}

Synthetic synthetic(std::vector<double> masses, int configurations = 2) {
  Synthetic s;
  s.study.source = "synthetic";
  s.study.masses_g = std::move(masses);
  s.study.configurations = {study::builtin_configuration("baseline")};
  if (configurations > 1) {
    s.study.configurations.push_back(study::builtin_configuration("ra-sphere"));
  }
  for (int k = 0; k < configurations; ++k) {
    const double r = s.study.configurations[std::size_t(k)].impactor_radius_mm;
    for (const double m : s.study.masses_g) {
      const double v = true_threshold(k, m);
      const double hi = 5.0 * std::ceil(v / 5.0);
      s.thresholds.push_back({k, m, study::sectional_density_g_cm2(m, r),
                              study::ThresholdStatus::found, hi - 5.0, hi,
                              study::energy_density_J_cm2(m, hi, r), NAN, NAN, NAN, 30});
    }
  }
  return s;
}

TEST(RiskFunction, LeavesOutWhatTheStudyDoesNotVaryAndFindsTheThresholds) {
  const Synthetic s = synthetic({1, 3, 5, 10, 20, 40});
  const study::RiskFunction f = study::fit_risk(s.study, s.thresholds);
  const auto has = [&](const char* c) {
    return std::find(f.columns.begin(), f.columns.end(), c) != f.columns.end();
  };
  EXPECT_TRUE(has("intercept"));
  EXPECT_TRUE(has("ln_sectional_density"));
  EXPECT_FALSE(has("cylinder"));     // spheres only
  EXPECT_FALSE(has("skin_uts_MPa")); // one skin
  EXPECT_EQ(f.configurations, 2);
  for (int k = 0; k < 2; ++k) {
    for (const double m : s.study.masses_g) {
      const study::Impact impact = study::configuration_impact(s.study, k, m);
      const study::RiskAnswer a = study::risk_at(f, impact, true_threshold(k, m));
      EXPECT_NEAR(a.velocity_50_m_s.value, true_threshold(k, m), 5.0) << k << " " << m;
      EXPECT_LT(a.velocity_10_m_s.value, a.velocity_50_m_s.value);
      EXPECT_LT(a.velocity_50_m_s.value, a.velocity_90_m_s.value);
      EXPECT_LE(a.velocity_50_m_s.lo, a.velocity_50_m_s.value);
      EXPECT_GE(a.velocity_50_m_s.hi, a.velocity_50_m_s.value);
      // At its own 50 % velocity the risk is one half.
      EXPECT_NEAR(study::risk_at(f, impact, a.velocity_50_m_s.value).probability.value, 0.5, 1e-9);
      EXPECT_TRUE(a.warnings.empty()) << a.warnings.front();
    }
  }
}

TEST(RiskFunction, WarnsOutsideWhatTheStudyCovered) {
  const Synthetic s = synthetic({1, 3, 5, 10, 20, 40});
  const study::RiskFunction f = study::fit_risk(s.study, s.thresholds);
  study::Impact impact = study::configuration_impact(s.study, 0, 5.0);
  impact.cylinder = true;
  const study::RiskAnswer shape = study::risk_at(f, impact, 40.0);
  ASSERT_EQ(shape.warnings.size(), 1u);
  EXPECT_NE(shape.warnings[0].find("cylinder = 1, but the study had only 0"), std::string::npos)
      << shape.warnings[0];
  impact = study::configuration_impact(s.study, 0, 0.05); // far below the lightest, 1 g
  const study::RiskAnswer light = study::risk_at(f, impact, 100.0);
  ASSERT_FALSE(light.warnings.empty());
  EXPECT_NE(light.warnings[0].find("ln_sectional_density"), std::string::npos);
}

TEST(RiskFunction, RoundTripsThroughRiskYaml) {
  const Synthetic s = synthetic({1, 3, 5, 10, 20, 40});
  const study::RiskFunction f = study::fit_risk(s.study, s.thresholds);
  const auto path = std::filesystem::temp_directory_path() / "dermadyn_risk.yaml";
  std::ofstream(path) << study::risk_yaml(f);
  const study::RiskFunction back = study::read_risk_yaml(path);
  EXPECT_EQ(back.columns, f.columns);
  const study::Impact impact = study::configuration_impact(s.study, 1, 7.0);
  const study::RiskAnswer a = study::risk_at(f, impact, 35.0);
  const study::RiskAnswer b = study::risk_at(back, impact, 35.0);
  EXPECT_EQ(a.probability.value, b.probability.value);
  EXPECT_EQ(a.probability.lo, b.probability.lo);
  EXPECT_EQ(a.velocity_90_m_s.hi, b.velocity_90_m_s.hi);
  // A file that is not a risk function names the key.
  std::string text = study::risk_yaml(f);
  text.replace(text.find("weibull-aft"), 11, "logistic");
  std::ofstream(path) << text;
  try {
    (void)study::read_risk_yaml(path);
    ADD_FAILURE() << "read a logistic model";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.key(), "model") << e.what();
  }
}

TEST(RiskFunction, AFewCasesStillGiveAFunctionWithWideIntervals) {
  const Synthetic s = synthetic({1, 40}, 1); // one configuration, two masses
  const study::RiskFunction f = study::fit_risk(s.study, s.thresholds);
  EXPECT_EQ(f.columns, std::vector<std::string>{"intercept"});
  const study::RiskAnswer a = study::risk_at(f, study::configuration_impact(s.study, 0, 5.0), 40.0);
  EXPECT_GT(a.probability.value, 0.0);
  EXPECT_LT(a.probability.value, 1.0);
  EXPECT_GT(a.velocity_50_m_s.hi - a.velocity_50_m_s.lo, 5.0);
}

} // namespace
} // namespace dermadyn
