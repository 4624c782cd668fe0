// Verification of the skin law through the point driver against closed forms and an
// independent quadrature of the hereditary integral (issue 2, "Verification").
#include "point/driver.hpp"
#include "test_support.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace dermadyn {
namespace {

using material::Material;
using material::QlvOgdenDamage;

point::PathOptions ramp(point::PathKind kind, double rate_per_s, double stretch, int steps) {
  point::PathOptions o;
  o.kind = kind;
  o.rate_per_s = rate_per_s;
  o.stretches = {stretch};
  o.steps = steps;
  return o;
}

/// sigma(t) = int_0^t G(t - s) d sigma_e(lambda(s)) for lambda(s) = 1 + rate s, by a midpoint
/// sum on n sub-intervals: independent of the recurrence the law uses.
template <class ElasticStress>
double hereditary(const material::PronySeries& g, ElasticStress&& sigma_e, double rate_per_ms,
                  double t_ms, int n = 20000) {
  double sum = 0.0;
  double previous = sigma_e(1.0);
  for (int i = 1; i <= n; ++i) {
    const double s = t_ms * i / n;
    const double current = sigma_e(1.0 + rate_per_ms * s);
    sum += g.relaxation(t_ms - (s - 0.5 * t_ms / n)) * (current - previous);
    previous = current;
  }
  return sum;
}

TEST(SkinVerification, ElasticNearIncompressibleMatchesTheClosedForm) {
  // nu -> 0.5: uniaxial true stress = sum mu (l^a - l^(-a/2)) to 0.5 % (table 9 form).
  for (const char* set : {"skin-average", "skin-upper", "skin-lower"}) {
    const QlvOgdenDamage law = test::skin(set, test::kElastic, 0.4999);
    const point::PointRun run =
        point::run(Material(law), ramp(point::PathKind::uniaxial, 180.0, 1.6, 300));
    ASSERT_TRUE(run.error.empty()) << run.error;
    test::Worst worst(std::string(set) + " elastic nu = 0.4999 uniaxial vs sum mu(l^a - l^-a/2)");
    for (const point::PointRow& r : run.rows) {
      const double exact = test::incompressible_uniaxial(law.parameters().ogden, r.stretch);
      if (r.stretch > 1.0) {
        worst.relative(r.true_stress_MPa, exact);
      }
      EXPECT_NEAR(r.true_stress_MPa, exact, 0.005 * std::abs(exact) + 1e-9)
          << set << " at stretch " << r.stretch;
    }
  }
}

class RampQuadrature : public ::testing::TestWithParam<double> {};

TEST_P(RampQuadrature, UniaxialTensionEqualsTheOneDimensionalHereditaryIntegral) {
  // In uniaxial tension (nearly incompressible, so the lateral pressure is the only 3-D
  // effect) the law reproduces the 1-D QLV integral of the incompressible Ogden stress.
  const double rate = GetParam();
  const QlvOgdenDamage law = test::skin("skin-average", test::kViscoelastic, 0.4999);
  const point::PointRun run =
      point::run(Material(law), ramp(point::PathKind::uniaxial, rate, 1.6, 2000));
  ASSERT_TRUE(run.error.empty()) << run.error;
  const auto elastic = [&](double l) {
    return test::incompressible_uniaxial(law.parameters().ogden, l);
  };
  test::Worst worst(fmt::format("QLV uniaxial ramp vs hereditary quadrature at {:g} /s", rate));
  for (std::size_t i = 100; i < run.rows.size(); i += 100) {
    const point::PointRow& r = run.rows[i];
    const double q = hereditary(law.core().prony(), elastic, rate * 1e-3, r.time_ms);
    worst.relative(r.true_stress_MPa, q);
    EXPECT_NEAR(r.true_stress_MPa, q, 1.0e-3 * q) << "rate " << rate << " stretch " << r.stretch;
  }
}

TEST_P(RampQuadrature, UniaxialStrainEqualsTheHereditaryIntegralAtPublishedPoisson) {
  const double rate = GetParam();
  const QlvOgdenDamage law = test::skin("skin-upper", test::kViscoelastic);
  const point::PointRun run =
      point::run(Material(law), ramp(point::PathKind::uniaxial_strain, rate, 1.5, 2000));
  ASSERT_TRUE(run.error.empty()) << run.error;
  const double m = law.core().elastic().volumetric_exponent();
  const auto elastic = [&](double l) { // sigma_11 = (1/J) sum mu (l^a - J^(-m a)), J = l
    double s = 0.0;
    for (const auto& t : law.parameters().ogden.terms) {
      s += t.mu_MPa * (std::pow(l, t.alpha) - std::pow(l, -m * t.alpha));
    }
    return s / l;
  };
  test::Worst worst(
      fmt::format("QLV uniaxial-strain ramp vs hereditary quadrature at {:g} /s", rate));
  for (std::size_t i = 100; i < run.rows.size(); i += 100) {
    const point::PointRow& r = run.rows[i];
    const double q = hereditary(law.core().prony(), elastic, rate * 1e-3, r.time_ms);
    worst.relative(r.true_stress_MPa, q);
    EXPECT_NEAR(r.true_stress_MPa, q, 1.0e-3 * q) << "rate " << rate << " stretch " << r.stretch;
  }
}

INSTANTIATE_TEST_SUITE_P(PublishedRates, RampQuadrature, ::testing::Values(1.0, 75.0, 180.0));

TEST(SkinVerification, StepHoldRelaxationFollowsTheReducedRelaxationFunction) {
  // A step (ramp of 1e-4 ms) to 10 % strain held 60 s: sigma(t) / sigma(0+) = G(t) to 0.1 %.
  for (const point::PathKind kind : {point::PathKind::uniaxial_strain, point::PathKind::uniaxial}) {
    const QlvOgdenDamage law = test::skin("skin-lower", test::kViscoelastic, 0.4999);
    point::PathOptions o = ramp(kind, 1.0e6, 1.1, 200);
    o.hold_ms = 60000.0;
    const point::PointRun run = point::run(Material(law), o);
    ASSERT_TRUE(run.error.empty()) << run.error;
    const point::PointRow& peak = run.rows[200];
    const double ramp_ms = peak.time_ms;
    std::vector<double> dummy = law.state_layout().initial_state();
    std::vector<double> next = dummy;
    const double sigma_e =
        material::QlvOgdenDamage(test::skin("skin-lower", test::kElastic, 0.4999))
            .update(tensor::Vec3(1.1, peak.lateral_stretch, peak.lateral_stretch).asDiagonal(), 0.0,
                    dummy, next)
            .cauchy_MPa(0, 0);
    test::Worst worst(std::string("step-hold 60 s vs G(t), ") + std::string(point::path_key(kind)));
    for (std::size_t i = 201; i < run.rows.size(); i += 7) {
      const point::PointRow& r = run.rows[i];
      const double g = law.core().prony().relaxation(r.time_ms - 0.5 * ramp_ms);
      worst.relative(r.true_stress_MPa / sigma_e, g);
      EXPECT_NEAR(r.true_stress_MPa / sigma_e, g, 1.0e-3 * g) << "t = " << r.time_ms;
    }
  }
}

/// Work per unit reference volume, int P dlambda (trapezoids), over the rows.
double work(const std::vector<point::PointRow>& rows) {
  double w = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    w += 0.5 * (rows[i].eng_stress_MPa + rows[i - 1].eng_stress_MPa) *
         (rows[i].stretch - rows[i - 1].stretch);
  }
  return w;
}

TEST(SkinVerification, PristineLoadUnloadDissipatesAndReturnsToZeroStress) {
  point::PathOptions o = ramp(point::PathKind::load_unload, 180.0, 1.3, 1000);
  o.hold_ms = 60000.0;
  const point::PointRun run = point::run(material::builtin("skin-average"), o);
  ASSERT_TRUE(run.error.empty()) << run.error;
  double peak = 0.0;
  for (const point::PointRow& r : run.rows) {
    peak = std::max(peak, r.true_stress_MPa);
    EXPECT_EQ(r.damage, 0.0); // 1.3 < lam* = 1.47
  }
  const double dissipated = work(run.rows);
  EXPECT_GT(dissipated, 0.05 * work({run.rows.begin(), run.rows.begin() + 1001}));
  const point::PointRow& unloaded = run.rows[2000];
  EXPECT_EQ(unloaded.stretch, 1.0);
  EXPECT_LT(std::abs(unloaded.true_stress_MPa), 0.1 * peak);
  EXPECT_LT(std::abs(run.rows.back().true_stress_MPa), 1.0e-3 * peak);
}

TEST(SkinVerification, DamageStaysConstantOnReloadUntilTheOldMaximumIsPassed) {
  point::PathOptions o = ramp(point::PathKind::load_unload, 180.0, 1.5, 500);
  o.stretches = {1.5, 1.55};
  const point::PointRun run = point::run(material::builtin("skin-average"), o);
  ASSERT_TRUE(run.error.empty()) << run.error;
  const Material skin = material::builtin("skin-average");
  const auto& law = std::get<QlvOgdenDamage>(skin).damage_law();
  const double d_first = law.damage(1.5);
  EXPECT_NEAR(run.rows[500].damage, d_first, 1e-12);
  bool passed_old_maximum = false;
  for (std::size_t i = 1001; i <= 1500; ++i) { // the second loading, to 1.55
    const point::PointRow& r = run.rows[i];
    if (r.stretch <= 1.5) {
      EXPECT_EQ(r.damage, d_first) << "reload at stretch " << r.stretch;
    } else {
      passed_old_maximum = true;
      EXPECT_GT(r.damage, d_first);
    }
  }
  EXPECT_TRUE(passed_old_maximum);
  EXPECT_NEAR(run.rows.back().damage, law.damage(1.55), 1e-12);
}

TEST(SkinVerification, TensionFailsAtTheFailureStretchWithDamageAboutOneHalf) {
  for (const char* set : {"skin-average", "skin-upper", "skin-lower"}) {
    const Material m = material::builtin(set);
    const auto& law = std::get<QlvOgdenDamage>(m);
    const double failure = law.parameters().damage.failure_stretch;
    const point::PointRun run = point::run(m, ramp(point::PathKind::uniaxial, 180.0, 1.7, 1000));
    ASSERT_TRUE(run.error.empty()) << run.error;
    ASSERT_TRUE(run.eroded) << set;
    const point::PointRow& last = run.rows.back();
    EXPECT_TRUE(last.failed);
    EXPECT_FALSE(run.rows[run.rows.size() - 2].failed);
    EXPECT_GE(last.stretch, failure);
    EXPECT_LT(last.stretch, failure + 0.7e-3 + 1e-12);
    EXPECT_NEAR(last.damage, law.damage_law().damage(failure), 0.01);
    EXPECT_GE(last.damage, 0.44);
    EXPECT_LE(last.damage, 0.51);
    ASSERT_TRUE(run.summary.failure_stretch.has_value());
    EXPECT_EQ(*run.summary.failure_stretch, last.stretch);
  }
}

TEST(SkinVerification, CompressionTermsLoseDruckerStabilityInTensionAndTheDriverSaysSo) {
  // Reference data: the table-10 compression pair has mu_2 a_2 < 0. Along uniaxial tension at
  // 180 /s the lateral equilibrium stays on one continuous branch, but the tangent loses
  // positive definiteness at a stretch of about 1.19-1.24; the driver flags every row from
  // there. Without the compression pair the three sets stay stable up to failure.
  for (const char* set : {"skin-average-c", "skin-upper-c", "skin-lower-c"}) {
    const Material m = material::builtin(set);
    const point::PointRun run = point::run(m, ramp(point::PathKind::uniaxial, 180.0, 1.7, 1000));
    ASSERT_TRUE(run.error.empty()) << run.error;
    ASSERT_TRUE(run.first_unstable_stretch.has_value()) << set;
    EXPECT_GT(*run.first_unstable_stretch, 1.15) << set;
    EXPECT_LT(*run.first_unstable_stretch, 1.30) << set;
    EXPECT_NE(point::stability_warning(m, run).find("not Drucker-stable"), std::string::npos);
    for (std::size_t i = 1; i < run.rows.size(); ++i) { // no jump of the lateral stretch
      EXPECT_LT(std::abs(run.rows[i].lateral_stretch - run.rows[i - 1].lateral_stretch), 1e-3);
    }
  }
  for (const char* set : {"skin-average", "skin-upper", "skin-lower"}) {
    const Material m = material::builtin(set);
    const point::PointRun run = point::run(m, ramp(point::PathKind::uniaxial, 180.0, 1.7, 1000));
    EXPECT_FALSE(run.first_unstable_stretch.has_value()) << set;
    EXPECT_TRUE(point::stability_warning(m, run).empty());
  }
}

} // namespace
} // namespace dermadyn
