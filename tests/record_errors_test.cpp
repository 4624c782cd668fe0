// Errors a record carries whole (issue 27's intervals; a systematic error's share of the
// linearised covariance is in uncertainty_test.cpp, beside the line it uses): the local
// residual variance of a record whose noise changes, the errors a curve file declares (and a
// bad one named), a stretch error's curve, the largest tangent of a record that starts at rest,
// the thinned means of a decay without their curvature bias, and the markers' gauge length
// from a record's rest.
#include "data/reduce.hpp"
#include "fit/lab_curve.hpp"
#include "fit/record_errors.hpp"
#include "fit/tangent.hpp"
#include "fit/uncertainty.hpp"
#include "io/input_error.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <unistd.h>

namespace dermadyn::fit {
namespace {

std::vector<double> white(std::size_t n, double sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> w(0.0, sigma);
  std::vector<double> e(n);
  for (double& v : e) {
    v = w(rng);
  }
  return e;
}

TEST(RecordErrors, TheLocalVarianceFollowsANoiseLevelThatChanges) {
  std::vector<double> r = white(40000, 1.0, 3);
  for (std::size_t i = 20000; i < r.size(); ++i) {
    r[i] *= 3.0; // a hold at a high stretch: the noisier half
  }
  const std::vector<double> local = local_variance(r);
  ASSERT_EQ(local.size(), r.size());
  EXPECT_NEAR(local[1000], 1.0, 0.1);
  EXPECT_NEAR(local[39000], 9.0, 0.9);
  EXPECT_NEAR(residual_statistics(r).variance, 5.0, 0.2); // what one variance would give both
  EXPECT_EQ(local_variance(std::vector<double>(8, 2.0)), std::vector<double>(8, 4.0));
}

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("dermadyn_record_errors_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST(RecordErrors, ACurveFileDeclaresItsErrorsAndABadOneIsNamed) {
  const std::string rows = "time_ms,stretch,true_stress_MPa\n0,1,0\n1,1.1,0.4\n2,1.2,0.9\n";
  const LabCurve c =
      read_lab_curve(write("declared.csv", "# a lab's note\n# stretch_scale_sd: 0.00035\n"
                                           "# stress_scale_sd: 0.004  \n" +
                                               rows)
                         .string(),
                     Family::tension);
  EXPECT_DOUBLE_EQ(c.errors.stretch_scale_sd, 0.00035);
  EXPECT_DOUBLE_EQ(c.errors.stress_scale_sd, 0.004);
  EXPECT_EQ(c.errors.extension_scale_sd, 0.0);
  EXPECT_EQ(
      read_lab_curve(write("none.csv", rows).string(), Family::tension).errors.stress_scale_sd,
      0.0);
  for (const char* bad : {"-0.1", "0.3 %", "", "2"}) {
    try {
      (void)read_lab_curve(
          write("bad.csv", "# note\n# stress_scale_sd: " + std::string(bad) + "\n" + rows).string(),
          Family::tension);
      FAIL() << bad;
    } catch (const io::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.csv:2: key 'stress_scale_sd'"), std::string::npos)
          << e.what();
    }
  }
}

TEST(RecordErrors, AGaugeLengthErrorScalesTheStretchAndTheTrueStressWithIt) {
  LabCurve c{"c", Family::tension, {0, 1, 2}, {1.0, 1.2, 1.5}, {0.0, 1.0, 3.0}};
  const LabCurve s = with_record_error(c, RecordErrorKind::stretch_scale, 0.01);
  EXPECT_DOUBLE_EQ(s.stretch[0], 1.0);
  EXPECT_DOUBLE_EQ(s.stretch[2], 1.5 * 1.01);
  EXPECT_DOUBLE_EQ(s.true_stress_MPa[2], 3.0 * 1.01); // F lambda / A0
  const LabCurve x = with_record_error(c, RecordErrorKind::extension_scale, 0.01);
  EXPECT_DOUBLE_EQ(x.stretch[1], 1.0 + 0.2 * 1.01);
  const LabCurve a = with_record_error(c, RecordErrorKind::stress_scale, 0.01);
  EXPECT_DOUBLE_EQ(a.stretch[2], 1.5);
  EXPECT_DOUBLE_EQ(a.true_stress_MPa[1], 1.01);
}

TEST(RecordErrors, TheLargestTangentOfARecordThatStartsAtRestIsOnItsLoading) {
  // 1,000 samples at rest (stretch exactly 1, the load cell's noise), then a pull whose
  // stiffness peaks at stretch 1.4: the first samples that move, over a sliver of stretch, must
  // not pass for the stiffest.
  const std::vector<double> noise = white(1400, 0.02, 5);
  std::vector<double> stretch;
  std::vector<double> stress;
  for (std::size_t i = 0; i < 1400; ++i) {
    const double lambda = i < 1000 ? 1.0 : 1.0 + 0.6 * double(i - 1000) / 400.0;
    const double e = lambda - 1.0;
    stretch.push_back(lambda);
    stress.push_back((e < 0.4 ? 100.0 * e * e * e : 6.4 + 4.8 * (e - 0.4)) + noise[i]);
  }
  const std::size_t at = max_tangent_index(stretch, stress);
  EXPECT_NEAR(stretch[at], 1.4, 0.04) << at;
}

TEST(RecordErrors, ThinnedMeansOfANoisyDecayHaveNoCurvatureBias) {
  // Relaxation after a step: sigma(t) = 0.5 + 0.5 exp(-t / 20 ms), sampled at 5 kHz for 2 s
  // with white noise 0.002. The means of the thinned record, at their mean times, against the
  // decay there: their bias, averaged over the points, is well inside their own noise.
  LabCurve c{"decay", Family::relaxation, {}, {}, {}};
  const std::vector<double> noise = white(10001, 0.002, 11);
  for (std::size_t i = 0; i <= 10000; ++i) {
    const double t = 0.2 * double(i);
    c.time_ms.push_back(t);
    c.stretch.push_back(i == 0 ? 1.0 : 1.2);
    c.true_stress_MPa.push_back((i == 0 ? 0.0 : 0.5 + 0.5 * std::exp(-t / 20.0)) + noise[i]);
  }
  const LabCurve thin = thinned(c, 1e-3);
  ASSERT_LT(thin.time_ms.size(), 1000U);
  double bias = 0.0;
  double count = 0.0;
  for (std::size_t i = 2; i + 2 < thin.time_ms.size(); ++i) {
    const double t = thin.time_ms[i];
    if (t > 100.0) {
      break; // the decay's curved part
    }
    bias += thin.true_stress_MPa[i] - (0.5 + 0.5 * std::exp(-t / 20.0));
    count += 1.0;
  }
  ASSERT_GT(count, 5.0);
  EXPECT_LT(std::abs(bias / count), 0.15 * 0.002) << count << " points";
}

} // namespace
} // namespace dermadyn::fit

namespace dermadyn::data {
namespace {

TEST(RecordErrors, TheMarkersGaugeLengthIsTheirMeanAtRestWithItsStandardError) {
  // 500 samples at rest, then a pull at 8 um a sample; the separation's noise 7 um.
  const std::size_t n = 1500;
  std::mt19937_64 rng(17);
  std::normal_distribution<double> w(0.0, 0.007);
  std::vector<double> raw(n);
  for (std::size_t i = 0; i < n; ++i) {
    raw[i] = 20.0 + (i < 500 ? 0.0 : 0.008 * double(i - 500)) + w(rng);
  }
  std::vector<double> smooth(n); // a stand-in for the filtered separation: 9-sample means
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i >= 4 ? i - 4 : 0;
    const std::size_t hi = std::min(n - 1, i + 4);
    double s = 0.0;
    for (std::size_t k = lo; k <= hi; ++k) {
      s += raw[k];
    }
    smooth[i] = s / double(hi - lo + 1);
  }
  const MarkerGauge g = marker_gauge(raw, smooth, 10);
  EXPECT_GT(g.rest_samples, 450U);
  EXPECT_LE(g.rest_samples, 500U);
  EXPECT_NEAR(g.sd_mm, 0.007 / std::sqrt(double(g.rest_samples)), 0.2 * g.sd_mm);
  EXPECT_NEAR(g.length_mm, 20.0, 4.0 * g.sd_mm);
  // Pulled from the first sample: no rest, the first filtered value and the raw noise.
  std::vector<double> pulled(raw.begin() + 500, raw.end());
  std::vector<double> pulled_smooth(smooth.begin() + 500, smooth.end());
  const MarkerGauge p = marker_gauge(pulled, pulled_smooth, 10);
  EXPECT_EQ(p.rest_samples, 0U);
  EXPECT_DOUBLE_EQ(p.length_mm, pulled_smooth.front());
  EXPECT_NEAR(p.sd_mm, 0.007, 0.0015);
}

} // namespace
} // namespace dermadyn::data
