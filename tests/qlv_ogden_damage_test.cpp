// QlvOgdenDamage at one point: objectivity, damage irreversibility, failure, switches, state.
#include "material/material.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace dermadyn::material {
namespace {

using tensor::Mat3;
using tensor::Vec3;

/// A short history of deformation gradients with stretch and shear.
std::vector<Mat3> history() {
  std::vector<Mat3> f;
  for (int n = 1; n <= 40; ++n) {
    const double s = 0.015 * n;
    Mat3 F = Vec3(1.0 + s, 1.0 - 0.3 * s, 1.0 - 0.2 * s).asDiagonal();
    F(0, 1) = 0.5 * s;
    F(2, 0) = 0.1 * s;
    f.push_back(F);
  }
  return f;
}

TEST(QlvOgdenDamage, ObjectiveUnderSuperposedRotation) {
  // F' = Q(t) F: stress rotates as Q sigma Q^T, the state and damage do not change at all.
  const QlvOgdenDamage law = test::skin("skin-average-c", test::kAllOn);
  const StateLayout& layout = law.state_layout();
  std::vector<double> a = layout.initial_state();
  std::vector<double> b = a;
  std::vector<double> a_next = a;
  std::vector<double> b_next = a;
  int n = 0;
  for (const Mat3& F : history()) {
    const Mat3 Q = tensor::rotation(Vec3(0.2, 1.0, -0.4), 0.05 * ++n);
    const Response r = law.update(F, 0.01, a, a_next);
    const Response rq = law.update(Q * F, 0.01, b, b_next);
    const Mat3 expected = Q * r.cauchy_MPa * Q.transpose();
    EXPECT_LE((rq.cauchy_MPa - expected).norm(), 1.0e-12 * std::max(1.0, r.cauchy_MPa.norm()));
    EXPECT_NEAR(rq.damage, r.damage, 1e-14);
    EXPECT_NEAR(rq.wave_speed_mm_per_ms, r.wave_speed_mm_per_ms, 1e-10);
    for (std::size_t i = 0; i < a_next.size(); ++i) {
      EXPECT_NEAR(a_next[i], b_next[i], 1.0e-12 * std::max(1.0, std::abs(a_next[i])));
    }
    a.swap(a_next);
    b.swap(b_next);
  }
}

TEST(QlvOgdenDamage, StressIsSymmetricAndZeroAtRest) {
  const QlvOgdenDamage law = test::skin("skin-upper", test::kAllOn);
  std::vector<double> s = law.state_layout().initial_state();
  std::vector<double> next = s;
  const Response rest = law.update(Mat3::Identity(), 0.1, s, next);
  EXPECT_EQ(rest.cauchy_MPa, Mat3::Zero());
  EXPECT_EQ(rest.damage, 0.0);
  EXPECT_FALSE(rest.failed);
  const Response r = law.update(history().back(), 0.1, s, next);
  EXPECT_LE((r.cauchy_MPa - r.cauchy_MPa.transpose()).norm(), 1e-12 * r.cauchy_MPa.norm());
}

TEST(QlvOgdenDamage, DamageGrowsOnlyPastThePreviousMaximumAndFailsAtFailureStretch) {
  const QlvOgdenDamage law = test::skin("skin-average", test::kAllOn);
  const StretchDamageParameters& d = law.parameters().damage;
  std::vector<double> s = law.state_layout().initial_state();
  std::vector<double> next = s;
  const auto stretch_to = [&](double l) {
    const Response r =
        law.update(Vec3(l, 1.0 / std::sqrt(l), 1.0 / std::sqrt(l)).asDiagonal(), 0.01, s, next);
    s.swap(next);
    return r;
  };
  EXPECT_EQ(stretch_to(1.40).damage, 0.0); // below lam* = 1.47
  const double d_at_55 = stretch_to(1.55).damage;
  EXPECT_NEAR(d_at_55, d.d1 * 0.08 + d.d2 * 0.0064, 1e-12);
  EXPECT_EQ(stretch_to(1.20).damage, d_at_55); // unloading: no healing
  EXPECT_EQ(stretch_to(1.50).damage, d_at_55); // reloading below the old maximum
  EXPECT_GT(stretch_to(1.58).damage, d_at_55);
  EXPECT_FALSE(stretch_to(1.60).failed);
  const Response at_failure = stretch_to(1.61);
  EXPECT_TRUE(at_failure.failed);
  EXPECT_TRUE(stretch_to(1.0).failed); // failure is permanent
  EXPECT_EQ(s[law.state_layout().offset("max_stretch")], 1.61);
}

TEST(QlvOgdenDamage, DamageAtFailureIsAboutOneHalfForThePublishedSets) {
  // Reference data: "the damage factor reaches about 0.5 at failure".
  for (const char* set : {"skin-average", "skin-upper", "skin-lower"}) {
    const QlvOgdenDamage law = test::skin(set, test::kAllOn);
    const double d = law.damage_law().damage(law.parameters().damage.failure_stretch);
    EXPECT_GE(d, 0.44) << set;
    EXPECT_LE(d, 0.50) << set;
  }
}

TEST(QlvOgdenDamage, SwitchesTurnViscoelasticityAndDamageOff) {
  const Mat3 F = Vec3(1.55, 0.8, 0.8).asDiagonal();
  const auto stress = [&](QlvSwitches sw) {
    const QlvOgdenDamage law = test::skin("skin-average", sw);
    std::vector<double> s = law.state_layout().initial_state();
    std::vector<double> next = s;
    return law.update(F, 1.0, s, next);
  };
  const Response elastic = stress(test::kElastic);
  const Response visco = stress(test::kViscoelastic);
  const Response damaged = stress({false, true, false});
  EXPECT_EQ(elastic.damage, 0.0);
  EXPECT_LT(visco.cauchy_MPa(0, 0), elastic.cauchy_MPa(0, 0)); // relaxation within the step
  EXPECT_NEAR(damaged.cauchy_MPa(0, 0), (1.0 - damaged.damage) * elastic.cauchy_MPa(0, 0), 1e-12);
  EXPECT_GT(damaged.damage, 0.0);
  EXPECT_TRUE(erodes(builtin("skin-average")));
  EXPECT_FALSE(erodes(Material(test::skin("skin-average", test::kElastic))));
}

TEST(QlvOgdenDamage, StateDescribesItself) {
  const QlvOgdenDamage law = test::skin("skin-average", test::kAllOn);
  const StateLayout& layout = law.state_layout();
  EXPECT_EQ(layout.size(), 6u + 5u * 6u + 1u);
  EXPECT_EQ(layout.offset("prony_h1_MPa"), 6u);
  EXPECT_EQ(layout.offset("prony_h5_MPa"), 30u);
  EXPECT_EQ(layout.offset("max_stretch"), 36u);
  EXPECT_EQ(layout.initial_state()[36], 1.0);
  EXPECT_THROW((void)layout.offset("nothing"), std::out_of_range);
}

TEST(QlvOgdenDamage, InvertedElementIsReportedNotComputed) {
  const QlvOgdenDamage law = test::skin("skin-average", test::kAllOn);
  std::vector<double> s = law.state_layout().initial_state();
  std::vector<double> next = s;
  EXPECT_THROW((void)law.update(Vec3(1.0, 1.0, -0.5).asDiagonal(), 0.1, s, next),
               std::domain_error);
}

TEST(QlvOgdenDamage, WaveSpeedFollowsTheStiffeningSkin) {
  const QlvOgdenDamage law = test::skin("skin-average", test::kAllOn);
  std::vector<double> s = law.state_layout().initial_state();
  std::vector<double> next = s;
  const OgdenHill& e = law.core().elastic();
  const double c0 = std::sqrt((e.bulk_modulus_MPa() + 4.0 / 3.0 * e.shear_modulus_MPa()) /
                              law.parameters().density_g_per_mm3);
  EXPECT_NEAR(law.update(Mat3::Identity(), 0.1, s, next).wave_speed_mm_per_ms, c0, 1e-9 * c0);
  const double c_stretched =
      law.update(Vec3(1.5, 0.82, 0.82).asDiagonal(), 0.1, s, next).wave_speed_mm_per_ms;
  EXPECT_GT(c_stretched, 1.5 * c0);
}

TEST(QlvOgdenDamage, RefusesInconsistentDamageAndDensity) {
  auto p = std::get<QlvOgdenDamage>(builtin("skin-average")).parameters();
  auto bad = p;
  bad.damage.failure_stretch = 1.4; // below lam* = 1.47
  EXPECT_THROW(QlvOgdenDamage{bad}, InvalidParameter);
  bad = p;
  bad.density_g_per_mm3 = -1.0;
  EXPECT_THROW(QlvOgdenDamage{bad}, InvalidParameter);
  bad = p;
  bad.damage.d1 = -1.0;
  EXPECT_THROW(QlvOgdenDamage{bad}, InvalidParameter);
}

TEST(StretchDamage, ASizeRegularisationScalesTheFailureStrainByItsTable) {
  StretchDamageParameters p{3.189, 0.001, 1.47, 1.61};
  EXPECT_FALSE(StretchDamage(p).regularised());
  EXPECT_EQ(StretchDamage(p).failure_stretch(0.3), 1.61); // no table: lam_f at any size
  p.size_regularisation = {{0.5, 1.0, 2.0}, {1.3, 1.1, 1.0}};
  const StretchDamage d(p);
  EXPECT_TRUE(d.regularised());
  EXPECT_DOUBLE_EQ(d.failure_stretch(1.0), 1.0 + 0.61 * 1.1);
  EXPECT_DOUBLE_EQ(d.failure_stretch(0.75), 1.0 + 0.61 * 1.2); // linear between rows
  EXPECT_DOUBLE_EQ(d.failure_stretch(0.1), 1.0 + 0.61 * 1.3);  // held beyond the ends
  EXPECT_DOUBLE_EQ(d.failure_stretch(5.0), 1.61);
  EXPECT_EQ(d.failed(1.62), true); // the law's own test stays at lam_f
}

TEST(StretchDamage, RefusesABadSizeRegularisation) {
  StretchDamageParameters p{3.189, 0.001, 1.47, 1.61};
  const auto refuses = [&](SizeRegularisation r, const char* key) {
    p.size_regularisation = std::move(r);
    try {
      (void)StretchDamage(p);
      ADD_FAILURE() << "accepted a bad table for " << key;
    } catch (const InvalidParameter& e) {
      EXPECT_EQ(e.key(), key) << e.what();
    }
  };
  refuses({{0.5, 1.0}, {1.1}}, "damage.size_regularisation.factor");
  refuses({{1.0, 0.5}, {1.1, 1.0}}, "damage.size_regularisation.element_size_mm");
  refuses({{0.0}, {1.1}}, "damage.size_regularisation.element_size_mm");
  refuses({{1.0}, {0.5}}, "damage.size_regularisation.factor"); // 1.305 below lam* = 1.47
}

} // namespace
} // namespace dermadyn::material
