// Calibration: round trips from the built-in sets through synthetic noisy curves, the damage
// and compression fits, the Weibull fit, and the pieces they stand on.
#include "fit/compression_fit.hpp"
#include "fit/damage_fit.hpp"
#include "fit/qlv_fit.hpp"
#include "fit/synthesize.hpp"
#include "fit/tangent.hpp"
#include "fit/weibull_fit.hpp"
#include "io/input_error.hpp"
#include "point/driver.hpp"
#include "test_support.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <random>

namespace dermadyn::fit {
namespace {

material::QlvOgdenDamageParameters parameters(const char* name) {
  return std::get<material::QlvOgdenDamage>(material::builtin(name)).parameters();
}

/// The clean curve `noisy` was made from (same history, no noise).
LabCurve clean(const material::Material& law, const LabCurve& noisy) {
  LabCurve c = noisy;
  c.true_stress_MPa = replay(law, noisy);
  return c;
}

TEST(Fit, HaltonPointsFillTheUnitCube) {
  EXPECT_EQ(halton(1, 2), (std::vector<double>{0.5, 1.0 / 3.0}));
  EXPECT_EQ(halton(2, 2), (std::vector<double>{0.25, 2.0 / 3.0}));
}

TEST(Fit, MinimizeFindsAConstrainedMinimum) {
  // min (x - 2)^2 + (y - 2)^2 subject to x + y <= 2: (1, 1).
  Problem p;
  p.objective = [](const std::vector<double>& x) {
    return (x[0] - 2) * (x[0] - 2) + (x[1] - 2) * (x[1] - 2);
  };
  p.lower = {-5, -5};
  p.upper = {5, 5};
  p.inequalities = {[](const std::vector<double>& x) { return x[0] + x[1] - 2.0; }};
  const Minimum m = minimize(p, {4, 500, 1e-10});
  EXPECT_NEAR(m.x[0], 1.0, 1e-4);
  EXPECT_NEAR(m.x[1], 1.0, 1e-4);
}

TEST(Fit, NonnegativeQuadraticRecoversCoefficients) {
  std::vector<double> x, y;
  for (int i = 0; i <= 10; ++i) {
    x.push_back(0.01 * i);
    y.push_back(3.0 * x.back() + 5.0 * x.back() * x.back());
  }
  const auto [a, b] = nonnegative_quadratic(x, y);
  EXPECT_NEAR(a, 3.0, 1e-10);
  EXPECT_NEAR(b, 5.0, 1e-9);
  for (double& v : y) {
    v = -v; // decreasing data: both coefficients pinned at zero
  }
  const auto [a0, b0] = nonnegative_quadratic(x, y);
  EXPECT_EQ(a0, 0.0);
  EXPECT_EQ(b0, 0.0);
}

TEST(Fit, MaxTangentOfACleanDamagedCurveIsNearLamStar) {
  const material::Material law = material::builtin("skin-average");
  const LabCurve dt = synthetic_tension(law, {0.0, 1, 40, 1000});
  const std::size_t i = max_tangent_index(dt.stretch, dt.true_stress_MPa);
  EXPECT_NEAR(dt.stretch[i], 1.47, 0.015);
}

TEST(Fit, QlvAndDamageRoundTripFromTheAverageSet) {
  const material::Material truth = material::builtin("skin-average");
  const SynthOptions noise{2.0, 7, 40, 1000};
  const LabCurve sr = synthetic_relaxation(truth, noise);
  const LabCurve dt = synthetic_tension(truth, noise);
  QlvFitOptions o;
  o.base = parameters("skin-average");
  o.search = {4, 3000, 1e-8};
  const auto start = std::chrono::steady_clock::now();
  const QlvFit q = fit_qlv({sr}, {dt}, o);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("fit qlv: %d evaluations in %.2f s; mu %.4g alpha %.4g; G %.3g %.3g %.3g %.3g %.3g\n",
              q.evaluations, seconds, q.parameters.ogden.terms[0].mu_MPa,
              q.parameters.ogden.terms[0].alpha, q.parameters.prony.terms[0].g,
              q.parameters.prony.terms[1].g, q.parameters.prony.terms[2].g,
              q.parameters.prony.terms[3].g, q.parameters.prony.terms[4].g);
  const material::Material fitted = material::QlvOgdenDamage(q.parameters);
  // Against the clean curves: relaxation whole, tension up to lam* (the fitted part).
  test::Worst sr_error("round trip skin-average: relaxation N-RMSE vs the clean curve");
  sr_error.add(nrmse(replay(fitted, sr), clean(truth, sr).true_stress_MPa));
  EXPECT_LT(nrmse(replay(fitted, sr), clean(truth, sr).true_stress_MPa), 0.03);
  const LabCurve head = truncated(dt, q.curves[1].points - 1);
  test::Worst dt_error("round trip skin-average: tension to lam* N-RMSE vs the clean curve");
  dt_error.add(nrmse(replay(fitted, head), clean(truth, head).true_stress_MPa));
  EXPECT_LT(nrmse(replay(fitted, head), clean(truth, head).true_stress_MPa), 0.03);

  const DamageFit d = fit_damage(dt, q.parameters);
  std::printf("fit damage: lam* %.4g D1 %.4g D2 %.4g lam_f %.4g\n",
              d.parameters.damage.initiation_stretch, d.parameters.damage.d1,
              d.parameters.damage.d2, d.parameters.damage.failure_stretch);
  test::Worst d1("round trip skin-average: D1 relative error");
  d1.relative(d.parameters.damage.d1, 3.189);
  EXPECT_NEAR(d.parameters.damage.d1, 3.189, 0.1 * 3.189);
  material::QlvOgdenDamageParameters damaged = d.parameters;
  damaged.switches.erosion = false;
  test::Worst full("round trip skin-average: whole tension curve N-RMSE with damage");
  const double e =
      nrmse(replay(material::QlvOgdenDamage(damaged), dt), clean(truth, dt).true_stress_MPa);
  full.add(e);
  EXPECT_LT(e, 0.03);
}

TEST(Fit, CompressionTermRoundTripFromTheAverageCSet) {
  // Compression data from skin-average-c; the term is fitted to skin-average's tensile terms.
  const material::Material truth = material::builtin("skin-average-c");
  const LabCurve c = synthetic_compression(truth, {2.0, 3, 40, 400});
  const CompressionFit f = fit_compression(c, parameters("skin-average"), {4, 2000, 1e-8});
  const material::OgdenTerm& t = f.parameters.ogden.terms.back();
  std::printf("fit compression: mu %.4g alpha %.4g (table 10: -1.089, 1.872)\n", t.mu_MPa, t.alpha);
  test::Worst error("round trip skin-average-c: compression N-RMSE vs the clean curve");
  const double e =
      nrmse(replay(material::QlvOgdenDamage(f.parameters), c), clean(truth, c).true_stress_MPa);
  error.add(e);
  EXPECT_LT(e, 0.03);
  EXPECT_EQ(f.parameters.ogden.terms.size(), 2u);
  EXPECT_THROW((void)fit_compression(synthetic_tension(truth, {0, 1, 40, 50}),
                                     parameters("skin-average"), {1, 10, 1e-6}),
               std::invalid_argument);
}

TEST(Fit, ReadLabCurveRefusesACurveNotStartingUnloaded) {
  const auto path = std::filesystem::temp_directory_path() / "dermadyn_fit_bad_start.csv";
  std::ofstream(path) << "time_ms,stretch,true_stress_MPa\n0,1.05,0.2\n1,1.1,0.4\n2,1.2,0.9\n";
  try {
    (void)read_lab_curve(path.string(), Family::tension);
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":2: key 'stretch': expected the first row at stretch 1"),
              std::string::npos)
        << e.what();
  }
}

TEST(Fit, WeibullRecoversScaleAndShape) {
  std::vector<double> x, y;
  for (int i = 1; i <= 30; ++i) {
    x.push_back(2.0 * i);
    y.push_back(weibull_cdf(x.back(), 25.0, 3.0));
  }
  const WeibullFit w = fit_weibull(x, y);
  EXPECT_NEAR(w.scale, 25.0, 1e-6);
  EXPECT_NEAR(w.shape, 3.0, 1e-6);
  EXPECT_GT(w.r2, 0.999999);
  EXPECT_THROW((void)fit_weibull({1, 2}, {0.1, 0.2}), std::invalid_argument);
  EXPECT_THROW((void)fit_weibull({1, 2, 3}, {0.1, 1.2, 0.3}), std::invalid_argument);
}

} // namespace
} // namespace dermadyn::fit

namespace dermadyn::fit {
namespace {

/// A 5 kHz relaxation record of `law`: a ramp at 2 /s to 1.2, held 20 s (100,101 points).
LabCurve full_rate_relaxation(const material::Material& law) {
  LabCurve c{"relaxation", Family::relaxation, {}, {}, {}};
  for (std::size_t i = 0; i <= 100100; ++i) {
    const double t = 0.2 * double(i);
    c.time_ms.push_back(t);
    c.stretch.push_back(1.0 + 0.2 * std::min(t / 100.0, 1.0));
  }
  c.true_stress_MPa = replay(law, c);
  return c;
}

TEST(FitThinning, TheWeightedSumsOfAThinnedRecordAreTheRecordsSums) {
  const material::Material truth = material::builtin("skin-average");
  const LabCurve full = full_rate_relaxation(truth);
  const LabCurve thin = thinned(full, 1e-3);
  ASSERT_LT(thin.time_ms.size(), 200U) << "of " << full.time_ms.size();
  double weights = 0.0;
  for (std::size_t i = 0; i < thin.time_ms.size(); ++i) {
    weights += thin.weight_of(i);
  }
  EXPECT_NEAR(weights, double(full.time_ms.size()), 1e-6);
  // The fit's objective for another law: its weighted sum over the thinned record replayed is
  // the sum over every sample of the record, within a few per cent.
  const material::Material other = material::builtin("skin-upper");
  const auto sse = [](const LabCurve& c, const std::vector<double>& model) {
    double s = 0.0;
    for (std::size_t i = 0; i < model.size(); ++i) {
      s += c.weight_of(i) * (model[i] - c.true_stress_MPa[i]) * (model[i] - c.true_stress_MPa[i]);
    }
    return s;
  };
  const double on_full = sse(full, replay(other, full));
  const double on_thin = sse(thin, replay(other, thin));
  EXPECT_NEAR(on_thin / on_full, 1.0, 0.03) << on_thin << " against " << on_full;
  EXPECT_EQ(thinned(full, 0.0).time_ms.size(), full.time_ms.size()); // 0: every point
}

TEST(FitThinning, ANoisyRecordThinsToMeansThatAverageItsNoise) {
  const material::Material truth = material::builtin("skin-average");
  const LabCurve clean = full_rate_relaxation(truth);
  LabCurve noisy = clean;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.002); // 0.2 % of a 1 MPa peak, as a load cell's
  for (double& s : noisy.true_stress_MPa) {
    s += noise(rng);
  }
  // At 0.1 % of the peak the bound is below the noise: sampling would keep most points. Each
  // bound is at least 3 noise SDs, so it keeps few, and each is the mean of its samples.
  const LabCurve thin = thinned(noisy, 1e-3);
  ASSERT_LT(thin.time_ms.size(), clean.time_ms.size() / 20) << "of " << clean.time_ms.size();
  const std::vector<double> model = replay(truth, thin);
  double worst = 0.0; // the means' error in noise SDs of a mean of their samples
  for (std::size_t i = 1; i + 1 < thin.time_ms.size(); ++i) {
    const double sd_mean = 0.002 / std::sqrt(thin.weight_of(i));
    worst = std::max(worst, std::abs(thin.true_stress_MPa[i] - model[i]) / std::max(sd_mean, 2e-4));
  }
  EXPECT_LT(worst, 6.0);
}

TEST(Fit, ACurveInTheIncompressibleMeasureIsReplayedAsSigmaJ) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "dermadyn_fit_incompressible_measure.csv").string();
  {
    std::ofstream f(path);
    f << "time_ms,stretch,true_stress_incompressible_MPa\n0,1,0\n1,1.2,1\n2,1.4,4\n";
  }
  const LabCurve c = read_lab_curve(path, Family::tension);
  EXPECT_EQ(c.measure, StressMeasure::incompressible);
  const material::Material law = material::builtin("skin-average");
  const point::PointRun run =
      point::run_history(law, point::Lateral::free_uniaxial, c.time_ms, c.stretch);
  const std::vector<double> model = replay(law, c);
  ASSERT_EQ(model.size(), run.rows.size());
  EXPECT_DOUBLE_EQ(model.back(), run.rows.back().true_stress_MPa * run.rows.back().J);
  EXPECT_GT(run.rows.back().J, 1.04); // nu 0.435: the two measures differ by 4.5 % at 1.4
  LabCurve cauchy = c;
  cauchy.measure = StressMeasure::cauchy;
  EXPECT_DOUBLE_EQ(replay(law, cauchy).back(), run.rows.back().true_stress_MPa);
}

} // namespace
} // namespace dermadyn::fit
