// The test-data toolkit (src/data): tension metrics against hand values, corridors of
// identical and shifted curves, the J211 CFC filter against the J211 corridor, Butterworth step
// responses against closed forms, rank-sum p-values against published tables, N-RMSE and the
// ISO/TS 18571 rating, and the table checks that name file, line and column.
#include "data/butterworth.hpp"
#include "data/cfc_filter.hpp"
#include "data/corridor.hpp"
#include "data/interpolate.hpp"
#include "data/iso18571.hpp"
#include "data/nrmse.hpp"
#include "data/rank_sum.hpp"
#include "data/tension_metrics.hpp"
#include "io/input_error.hpp"
#include "io/table_checks.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>

namespace dermadyn::data {
namespace {

constexpr double pi = std::numbers::pi;

// ---- metrics ------------------------------------------------------------------------------

/// Piecewise linear: slope 5 MPa to (1.1, 0.5), slope 20 to (1.3, 4.5), slope 5 to the UTS
/// (1.4, 5), then a drop to 0.2 MPa at 1.45. Extra points on the first two segments give the
/// least-squares windows several points each.
TensionCurve piecewise_curve() {
  return {{1.0, 1.02, 1.05, 1.1, 1.15, 1.2, 1.25, 1.3, 1.4, 1.45},
          {0.0, 0.1, 0.25, 0.5, 1.5, 2.5, 3.5, 4.5, 5.0, 0.2},
          {}};
}

TEST(DataMetrics, PiecewiseLinearCurveMatchesHandValues) {
  const TensionMetrics m = tension_metrics(piecewise_curve());
  EXPECT_DOUBLE_EQ(m.uts_MPa, 5.0);
  EXPECT_DOUBLE_EQ(m.stretch_at_uts, 1.4);
  // E1 window [0, 0.25] MPa lies on the first segment (slope 5); E2 window [1.5, 3.5] MPa on
  // the second (slope 20).
  EXPECT_NEAR(m.e1_MPa, 5.0, 1e-12);
  EXPECT_NEAR(m.e2_MPa, 20.0, 1e-12);
  // Failure: the first point after the UTS below 10 % of it, 0.2 < 0.5 MPa at 1.45.
  EXPECT_EQ(m.failure_rule, FailureRule::stress_drop);
  EXPECT_DOUBLE_EQ(m.failure_stretch, 1.45);
  // Area by hand: 0.1*0.25 + 0.2*2.5 + 0.1*4.75 + 0.05*2.6 = 1.13 MPa.
  EXPECT_NEAR(m.strain_energy_mJ_per_mm3, 1.13, 1e-12);
}

TEST(DataMetrics, FailureRulesInOrderGivenFlagDropLast) {
  TensionCurve c = piecewise_curve();
  // Given: the area is cut at 1.35 by interpolation: 0.525 (to 1.3) + 0.05 * (4.5 + 4.75) / 2.
  const TensionMetrics given = tension_metrics(c, 1.35);
  EXPECT_EQ(given.failure_rule, FailureRule::given);
  EXPECT_NEAR(given.strain_energy_mJ_per_mm3, 0.525 + 0.05 * (4.5 + 4.75) / 2.0, 1e-12);
  c.failed = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1};
  const TensionMetrics flagged = tension_metrics(c);
  EXPECT_EQ(flagged.failure_rule, FailureRule::failed_column);
  EXPECT_DOUBLE_EQ(flagged.failure_stretch, 1.4);
  EXPECT_NEAR(flagged.strain_energy_mJ_per_mm3, 1.0, 1e-12);
  c.failed.clear();
  c.eng_stress_MPa.back() = 4.0; // no drop below 10 % of UTS: the last point
  EXPECT_EQ(tension_metrics(c).failure_rule, FailureRule::last_point);
}

TEST(DataMetrics, QuadraticCurveSlopesFromInterpolatedWindowEnds) {
  // sigma = 10 (lam - 1)^2 on 3 points only: each window has no inside points, so its ends are
  // interpolated on the chords, and the slope is the chord slope between those ends.
  const TensionCurve c{{1.0, 1.5, 2.0}, {0.0, 2.5, 10.0}, {}};
  const TensionMetrics m = tension_metrics(c);
  EXPECT_DOUBLE_EQ(m.uts_MPa, 10.0);
  EXPECT_NEAR(m.e1_MPa, 5.0, 1e-12);  // on the first chord, slope 2.5 / 0.5
  EXPECT_NEAR(m.e2_MPa, 15.0, 1e-12); // 3 and 7 MPa both on the second chord, slope 7.5 / 0.5
  EXPECT_NEAR(m.strain_energy_mJ_per_mm3, 0.5 * 1.25 + 0.5 * 6.25, 1e-12);
}

// ---- corridor -----------------------------------------------------------------------------

XyCurve tension_shape(double stress_shift, double stretch_shift) {
  XyCurve c;
  for (int i = 0; i <= 60; ++i) {
    const double lam = 1.0 + 0.01 * i;
    const double s = i <= 40 ? 50.0 * (lam - 1.0) * (lam - 1.0) : 8.0 - 0.35 * (i - 40);
    c.x.push_back(lam + stretch_shift);
    c.y.push_back(s + stress_shift);
  }
  return c;
}

TEST(DataCorridor, IdenticalCurvesGiveTheCurve) {
  const XyCurve c = tension_shape(0.0, 0.0);
  const Corridor k = arc_length_corridor({c, c, c, c}, 80);
  ASSERT_TRUE(k.post_uts);
  ASSERT_EQ(k.average.x.size(), 80u + 79u);
  double worst = 0.0;
  for (std::size_t i = 0; i < k.average.x.size(); ++i) {
    EXPECT_NEAR(k.sd_x[i], 0.0, 1e-12);
    EXPECT_NEAR(k.sd_y[i], 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(k.upper.y[i], k.average.y[i]);
    EXPECT_DOUBLE_EQ(k.lower.x[i], k.average.x[i]);
    // Every average point lies on the curve: on the loading branch (first 80) and after.
    const std::size_t split = 41;
    const XyCurve part =
        i < 80 ? XyCurve{{c.x.begin(), c.x.begin() + split}, {c.y.begin(), c.y.begin() + split}}
               : XyCurve{{c.x.begin() + 40, c.x.end()}, {c.y.begin() + 40, c.y.end()}};
    worst = std::max(worst, std::abs(interpolate(part.x, part.y, k.average.x[i]) - k.average.y[i]));
  }
  std::printf("measured: corridor of identical curves, largest distance from the curve: %.3g MPa\n",
              worst);
  EXPECT_LT(worst, 1e-12);
  EXPECT_DOUBLE_EQ(k.average.y[79], 8.0); // the pivot is the UTS
}

TEST(DataCorridor, TwoShiftedCurvesGiveTheMeanBetweenThem) {
  // Shifted by +-0.5 MPa: the scaled arc lengths are the same, so points pair up index by
  // index; the mean is the middle curve and SD = 0.5 sqrt(2) (sample SD of +-0.5).
  const Corridor k = arc_length_corridor({tension_shape(0.5, 0.0), tension_shape(-0.5, 0.0)}, 50);
  const Corridor mid = arc_length_corridor({tension_shape(0.0, 0.0)}, 50);
  for (std::size_t i = 0; i < k.average.x.size(); ++i) {
    EXPECT_NEAR(k.average.x[i], mid.average.x[i], 1e-12);
    EXPECT_NEAR(k.average.y[i], mid.average.y[i], 1e-12);
    EXPECT_NEAR(k.sd_y[i], 0.5 * std::sqrt(2.0), 1e-12);
    EXPECT_GT(k.upper.y[i], k.average.y[i]);
    EXPECT_LT(k.lower.y[i], k.average.y[i]);
  }
  // Shifted in stretch by +-0.02: upper bound at lower stretch, lower bound at higher stretch.
  const Corridor s = arc_length_corridor({tension_shape(0.0, 0.02), tension_shape(0.0, -0.02)}, 50);
  for (std::size_t i = 0; i < s.average.x.size(); ++i) {
    EXPECT_NEAR(s.average.x[i], mid.average.x[i], 1e-12);
    EXPECT_NEAR(s.upper.x[i], mid.average.x[i] - 0.02 * std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(s.lower.x[i], mid.average.x[i] + 0.02 * std::sqrt(2.0), 1e-12);
  }
}

// ---- CFC filter against the J211 corridor -------------------------------------------------

/// The SAE J211/1 (rev. 2007) channel frequency response corridor, section 4 and figure 1 /
/// table 1 (the same in ISO 6487): F_L = 0.1 Hz, F_H = CFC, F_N = 1.667 CFC (100, 300, 1000,
/// 1650 Hz); from F_L to F_H the gain lies within +0.5 / -1 dB (lines a, b); at F_N within
/// +0.5 / -4 dB (c), the lower line straight in log frequency from (F_H, -1) to (F_N, -4);
/// above F_N the upper limit falls at -9 dB/octave (d) and the lower at -24 dB/octave (e);
/// both end at -30 dB (g): the upper limit stays there, the lower one drops away (f, infinite
/// slope), so a gain below -30 dB meets the lower limit.
struct CorridorDb {
  double upper;
  double lower;
};

CorridorDb j211_corridor_db(double f, double cfc) {
  const double fh = cfc;
  const double fn = 1.667 * cfc;
  if (f <= fh) {
    return {0.5, -1.0};
  }
  if (f <= fn) {
    return {0.5, -1.0 - 3.0 * std::log2(f / fh) / std::log2(fn / fh)};
  }
  const double octaves = std::log2(f / fn);
  const double lower = -4.0 - 24.0 * octaves;
  return {std::max(0.5 - 9.0 * octaves, -30.0), lower < -30.0 ? -INFINITY : lower};
}

/// Gain of the phaseless CFC filter applied to a sine of `f` Hz: amplitude of the filtered
/// sine, fitted by least squares on sin and cos over the middle half of the record.
double sine_gain(Cfc cfc, double f, double fs) {
  const auto n = static_cast<std::size_t>(std::max(0.4 * fs, 40.0 * fs / f));
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = std::sin(2.0 * pi * f * static_cast<double>(i) / fs);
  }
  const std::vector<double> y = cfc_filter(x, fs, cfc);
  double ss = 0.0, sc = 0.0, cc = 0.0, ys = 0.0, yc = 0.0;
  for (std::size_t i = n / 4; i < 3 * n / 4; ++i) {
    const double s = std::sin(2.0 * pi * f * static_cast<double>(i) / fs);
    const double c = std::cos(2.0 * pi * f * static_cast<double>(i) / fs);
    ss += s * s;
    sc += s * c;
    cc += c * c;
    ys += y[i] * s;
    yc += y[i] * c;
  }
  const double det = ss * cc - sc * sc;
  return std::hypot((ys * cc - yc * sc) / det, (yc * ss - ys * sc) / det);
}

TEST(DataFilter, CfcGainOfSinesLiesInTheJ211Corridor) {
  const double fs = 20000.0; // above 10 F_H for every class
  for (const int cls : {60, 180, 600, 1000}) {
    const Cfc cfc = parse_cfc(cls);
    const double fn = 1.667 * cls;
    for (const double f : {0.1 * cls, 0.5 * cls, 1.0 * cls, fn, 2.0 * fn, 3.0 * fn}) {
      if (f > 0.45 * fs) {
        continue;
      }
      const double db = 20.0 * std::log10(sine_gain(cfc, f, fs));
      const double tf_db =
          20.0 * std::log10(std::norm(frequency_response({cfc_section(cfc, fs)}, f, fs)));
      const CorridorDb c = j211_corridor_db(f, cls);
      std::printf("measured: CFC %d at %g Hz: %.3f dB (transfer function %.3f dB), corridor "
                  "[%.2f, %.2f] dB\n",
                  cls, f, db, tf_db, c.lower, c.upper);
      EXPECT_NEAR(db, tf_db, 0.01);
      EXPECT_LE(db, c.upper);
      EXPECT_GE(db, c.lower);
    }
  }
}

TEST(DataFilter, CfcTransferFunctionLiesInTheCorridorFromFlToNyquist) {
  const double fs = 20000.0;
  for (const int cls : {60, 180, 600, 1000}) {
    const Sections s{cfc_section(parse_cfc(cls), fs)};
    for (double f = 0.1; f < 0.45 * fs; f *= 1.05) {
      const double db = 20.0 * std::log10(std::norm(frequency_response(s, f, fs)));
      const CorridorDb c = j211_corridor_db(f, cls);
      EXPECT_LE(db, c.upper) << cls << " at " << f;
      EXPECT_GE(db, c.lower) << cls << " at " << f;
    }
    // The analog phaseless pair is 3 dB down at F_N (2.0775 = 1.667 / 0.8024); the bilinear
    // map, exact at 2.0775 CFC, moves that by 0.12 dB for CFC 1000 at 20 kHz.
    const double at_fn = 20.0 * std::log10(std::norm(frequency_response(s, 1.667 * cls, fs)));
    EXPECT_NEAR(at_fn, -3.0, 0.15);
  }
}

TEST(DataFilter, CfcSectionIsTheSecondOrderButterworthAtTheDesignFrequency) {
  for (const int cls : {60, 180, 600, 1000}) {
    const Cfc cfc = parse_cfc(cls);
    const Biquad j = cfc_section(cfc, 10000.0);
    const Biquad b = butterworth_lowpass(2, cfc_design_frequency_hz(cfc), 10000.0).front();
    EXPECT_NEAR(j.b0, b.b0, 1e-14);
    EXPECT_NEAR(j.b1, b.b1, 1e-14);
    EXPECT_NEAR(j.a1, b.a1, 1e-14);
    EXPECT_NEAR(j.a2, b.a2, 1e-14);
  }
  EXPECT_THROW((void)parse_cfc(100), std::invalid_argument);
  EXPECT_THROW((void)cfc_section(Cfc::cfc1000, 4000.0), std::invalid_argument);
}

TEST(DataFilter, PhaselessFilterKeepsConstantsAndLines) {
  // Odd reflection at the ends: a straight line passes unchanged (to the start-up transient
  // left after the padding, 1e-9 here).
  std::vector<double> line(500);
  for (std::size_t i = 0; i < line.size(); ++i) {
    line[i] = 3.0 + 0.01 * static_cast<double>(i);
  }
  const std::vector<double> y = cfc_filter(line, 10000.0, Cfc::cfc60);
  for (std::size_t i = 0; i < line.size(); ++i) {
    EXPECT_NEAR(y[i], line[i], 1e-7);
  }
}

// ---- Butterworth --------------------------------------------------------------------------

TEST(DataFilter, ButterworthMinus3dBAtCutoffAndClosedFormGain) {
  const double fs = 1000.0;
  const double fc = 100.0;
  for (int order = 1; order <= 6; ++order) {
    const Sections s = butterworth_lowpass(order, fc, fs);
    EXPECT_NEAR(std::abs(frequency_response(s, fc, fs)), std::sqrt(0.5), 1e-12);
    for (const double f : {10.0, 50.0, 150.0, 300.0, 450.0}) {
      // |H|^2 = 1 / (1 + (tan(pi f / fs) / tan(pi fc / fs))^(2n)) for the bilinear map.
      const double r = std::tan(pi * f / fs) / std::tan(pi * fc / fs);
      EXPECT_NEAR(std::norm(frequency_response(s, f, fs)), 1.0 / (1.0 + std::pow(r, 2 * order)),
                  1e-12);
    }
  }
}

/// Exact step response of the bilinear-transformed 2nd-order section at rest: with poles
/// z1, z2 of 1 + a1 z^-1 + a2 z^-2 and H(1) = 1, y[n] = 1 + 2 Re(R z1^n),
/// R = b0 (1 + 1/z1)^2 / ((1 - 1/z1)(1 - z2/z1)) (partial fractions of H(z) / (1 - z^-1)).
double digital_step(const Biquad& s, int n) {
  const std::complex<double> disc = std::sqrt(std::complex<double>(s.a1 * s.a1 - 4.0 * s.a2));
  const std::complex<double> z1 = (-s.a1 + disc) / 2.0;
  const std::complex<double> z2 = (-s.a1 - disc) / 2.0;
  const std::complex<double> r =
      s.b0 * (1.0 + 1.0 / z1) * (1.0 + 1.0 / z1) / ((1.0 - 1.0 / z1) * (1.0 - z2 / z1));
  return 1.0 + 2.0 * (r * std::pow(z1, n)).real();
}

/// Analog 2nd-order Butterworth step response, zeta = 1/sqrt2:
/// 1 - exp(-w t / sqrt2) (cos(w t / sqrt2) + sin(w t / sqrt2)).
double analog_step(double wc, double t) {
  const double a = wc * t / std::numbers::sqrt2;
  return 1.0 - std::exp(-a) * (std::cos(a) + std::sin(a));
}

/// The filter's response to a unit step at sample 1 (sample 0 is 0, so it starts at rest).
std::vector<double> step_response(const Sections& s, std::size_t n) {
  std::vector<double> x(n + 1, 1.0);
  x[0] = 0.0;
  const std::vector<double> y = filter_forward(s, x);
  return {y.begin() + 1, y.end()};
}

TEST(DataFilter, ButterworthStepMatchesTheExactDigitalAndTheAnalogResponse) {
  const double fc = 50.0;
  const Sections coarse = butterworth_lowpass(2, fc, 1000.0);
  const std::vector<double> y = step_response(coarse, 400);
  double digital_error = 0.0;
  for (int n = 0; n < 400; ++n) {
    digital_error = std::max(
        digital_error, std::abs(y[static_cast<std::size_t>(n)] - digital_step(coarse.front(), n)));
  }
  // At 2000 samples per cut-off period the bilinear filter follows the analog one.
  const double fs = 100000.0;
  const std::vector<double> fine = step_response(butterworth_lowpass(2, fc, fs), 4000);
  double analog_error = 0.0;
  for (std::size_t n = 0; n < fine.size(); ++n) {
    analog_error = std::max(
        analog_error, std::abs(fine[n] - analog_step(2.0 * pi * fc, static_cast<double>(n) / fs)));
  }
  std::printf("measured: Butterworth 2nd order step, largest error vs exact digital: %.3g, vs "
              "analog at fs/fc = 2000: %.3g\n",
              digital_error, analog_error);
  EXPECT_LT(digital_error, 1e-12);
  EXPECT_LT(analog_error, 2e-3);
  // The overshoot of the 2nd-order Butterworth step is exp(-pi) = 4.32 %.
  EXPECT_NEAR(*std::max_element(fine.begin(), fine.end()), 1.0 + std::exp(-pi), 1e-4);
}

// ---- rank sum -----------------------------------------------------------------------------

TEST(DataRankSum, CompleteSeparationHandCounts) {
  // n = m = 4, all a below all b: U = 0, P(U = 0) = 1 / C(8, 4) = 1/70, two-sided 2/70.
  const RankSumResult r = rank_sum_test({1, 2, 3, 4}, {5, 6, 7, 8});
  EXPECT_EQ(r.method, RankSumMethod::exact);
  EXPECT_DOUBLE_EQ(r.u_a, 0.0);
  EXPECT_DOUBLE_EQ(r.u_b, 16.0);
  EXPECT_NEAR(r.p_two_sided, 2.0 / 70.0, 1e-15);
  // n = m = 3: 2/20 = 0.1, never significant at 5 %; n = m = 5: 2/252.
  EXPECT_NEAR(rank_sum_test({4, 5, 6}, {1, 2, 3}).p_two_sided, 0.1, 1e-15);
  EXPECT_NEAR(rank_sum_test({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10}).p_two_sided, 2.0 / 252.0, 1e-15);
  std::printf("measured: rank sum complete separation p: n=m=3 %.6f, n=m=4 %.6f, n=m=5 %.6f\n", 0.1,
              r.p_two_sided, 2.0 / 252.0);
}

TEST(DataRankSum, ExactCriticalValuesMatchThePublishedTable) {
  // Two-sided alpha = 0.05 critical values of U for n1 = n2 (the standard Mann-Whitney table,
  // e.g. Siegel & Castellan 1988, table J; Milton 1964): 4 -> 0, 5 -> 2, 6 -> 5, 7 -> 8,
  // 8 -> 13, 9 -> 17, 10 -> 23, 20 -> 127. p(U_crit) <= 0.05 < p(U_crit + 1).
  const std::vector<std::pair<int, int>> table{{4, 0},  {5, 2},  {6, 5},   {7, 8},
                                               {8, 13}, {9, 17}, {10, 23}, {20, 127}};
  for (const auto& [n, crit] : table) {
    const double at = exact_two_sided_p(n, n, crit);
    const double above = exact_two_sided_p(n, n, crit + 1);
    std::printf("measured: rank sum n1=n2=%d: p(U=%d) = %.5f, p(U=%d) = %.5f\n", n, crit, at,
                crit + 1, above);
    EXPECT_LE(at, 0.05) << n;
    EXPECT_GT(above, 0.05) << n;
  }
  // Null counts for m = n = 5 (Mann & Whitney 1947, table I): 1, 1, 2, 3, 5, 7 for U = 0..5.
  const std::vector<double> counts = u_null_counts(5, 5);
  EXPECT_EQ(std::vector<double>(counts.begin(), counts.begin() + 6),
            (std::vector<double>{1, 1, 2, 3, 5, 7}));
}

TEST(DataRankSum, NormalApproximationWithTies) {
  // Ties force the normal approximation. a = {1, 2, 2, 3}, b = {2, 4, 5, 6}: ranks 1, 3, 3, 5
  // for a (the three 2s share rank 3), R_a = 12, U_a = 2; sigma^2 = 16/12 (9 - 24/56);
  // z = (|2 - 8| - 0.5) / sigma.
  const RankSumResult r = rank_sum_test({1, 2, 2, 3}, {2, 4, 5, 6});
  EXPECT_EQ(r.method, RankSumMethod::normal);
  EXPECT_TRUE(r.ties);
  EXPECT_DOUBLE_EQ(r.u_a, 2.0);
  const double z = 5.5 / std::sqrt(16.0 / 12.0 * (9.0 - 24.0 / 56.0));
  EXPECT_NEAR(r.z, z, 1e-12);
  EXPECT_NEAR(r.p_two_sided, std::erfc(z / std::sqrt(2.0)), 1e-12);
  // Large samples without ties: normal and exact p agree closely at 20 + 20.
  std::vector<double> a;
  std::vector<double> b;
  for (int i = 0; i < 21; ++i) {
    (i % 3 == 0 ? b : a).push_back(i);
  }
  for (int i = 21; i < 40; ++i) {
    (i % 3 == 0 ? a : b).push_back(i);
  }
  ASSERT_GT(a.size() + b.size(), 0u);
  const RankSumResult big = rank_sum_test(a, b);
  const double exact =
      exact_two_sided_p(static_cast<int>(a.size()), static_cast<int>(b.size()), big.u_a);
  EXPECT_NEAR(big.p_two_sided, exact, 0.01);
}

// ---- compare ------------------------------------------------------------------------------

TEST(DataCompare, NrmseIsZeroForIdenticalCurvesAndMatchesAHandCase) {
  const XyCurve a{{0, 1, 2, 3, 4}, {1, 2, 3, 4, 5}};
  EXPECT_DOUBLE_EQ(nrmse(a, a), 0.0);
  // B = A + 0.3 on a finer grid (linear, so interpolation is exact): RMSE 0.3, mean 3.
  XyCurve b;
  for (int i = 0; i <= 8; ++i) {
    b.x.push_back(0.5 * i);
    b.y.push_back(0.5 * i + 1.3);
  }
  EXPECT_NEAR(nrmse(a, b), 0.1, 1e-12);
  // Over the common range only: B covers x in [2, 4], points 3, 4, 5 with mean 4.
  const XyCurve c{{2, 4}, {3.4, 5.4}};
  EXPECT_NEAR(nrmse(a, c), 0.1, 1e-12);
  EXPECT_THROW((void)nrmse(a, XyCurve{{5, 6}, {1, 1}}), std::invalid_argument);
}

std::vector<double> pulse(double shift, double offset, std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n - 1) - shift;
    v[i] = std::exp(-std::pow((t - 0.4) / 0.1, 2)) + offset;
  }
  return v;
}

TEST(DataCompare, Iso18571IsOneForIdenticalSignalsAndDropsForShiftedOnes) {
  const std::size_t n = 401;
  const Iso18571Rating same = iso18571_rating(pulse(0, 0, n), pulse(0, 0, n));
  EXPECT_DOUBLE_EQ(same.total, 1.0);
  EXPECT_EQ(same.shift_points, 0);
  // Shifted by 5 % of the interval (20 points): the phase score is (80 - 20) / 80.
  const Iso18571Rating shifted = iso18571_rating(pulse(0, 0, n), pulse(0.05, 0, n));
  EXPECT_EQ(std::abs(shifted.shift_points), 20);
  EXPECT_NEAR(shifted.phase, 0.75, 1e-12);
  EXPECT_LT(shifted.corridor, 1.0);
  EXPECT_LT(shifted.total, 0.9);
  // Offset by 0.25 max|C| everywhere: every point scores ((0.5 - 0.25) / (0.5 - 0.05))^2; the
  // correlation and the derivatives do not see an offset.
  const Iso18571Rating offset = iso18571_rating(pulse(0, 0, n), pulse(0, 0.25, n));
  EXPECT_NEAR(offset.corridor, std::pow(0.25 / 0.45, 2), 1e-12);
  EXPECT_DOUBLE_EQ(offset.phase, 1.0);
  EXPECT_NEAR(offset.slope, 1.0, 1e-12);
  EXPECT_LT(offset.magnitude, 1.0);
  std::printf("measured: ISO 18571 total: identical %.4f, shifted 5 %% %.4f (Z %.3f P %.3f M %.3f "
              "S %.3f), offset 0.25 %.4f\n",
              same.total, shifted.total, shifted.corridor, shifted.phase, shifted.magnitude,
              shifted.slope, offset.total);
  EXPECT_EQ(iso18571_grade(0.95), "excellent");
  EXPECT_EQ(iso18571_grade(0.5), "poor");
}

// ---- table checks -------------------------------------------------------------------------

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("dermadyn_data_" + name + ".csv");
  std::ofstream(path) << text;
  return path;
}

TEST(DataTable, NonUniformTimeIsRefusedWithFileLineAndColumn) {
  const auto path = write("steps", "# a comment\ntime_ms,force_N\n0,1\n0.1,2\n\n0.2,3\n0.35,4\n");
  const io::Table t = io::read_table(path, {{"time_ms", "force_N"}, "time_ms", 2});
  EXPECT_EQ(row_line(t, 0), 3);
  EXPECT_EQ(row_line(t, 2), 6);
  try {
    (void)uniform_step(t, "time_ms");
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.key(), "time_ms");
    EXPECT_NE(std::string(e.what()).find("dermadyn_data_steps.csv:7"), std::string::npos);
  }
  const auto good = write("uniform", "time_ms,force_N\n0,1\n0.1,2\n0.2,3\n");
  EXPECT_NEAR(uniform_step(io::read_table(good, {{"time_ms"}, "time_ms", 2}), "time_ms"), 0.1,
              1e-15);
}

} // namespace
} // namespace dermadyn::data
