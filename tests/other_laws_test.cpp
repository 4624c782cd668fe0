// The sub-tissue OgdenProny law and the LinearViscoelastic reference skin.
#include "point/driver.hpp"

#include <gtest/gtest.h>

namespace dermadyn::material {
namespace {

using tensor::Mat3;
using tensor::Vec3;

LinearViscoelastic lve(double g0, double ginf) {
  return LinearViscoelastic({"lve", "test", 1.1e-3, 20.0, g0, ginf, 0.1});
}

OgdenProny tissue() {
  return OgdenProny({"tissue",
                     "test",
                     1.0e-3,
                     {{{0.01, 8.0}, {-0.002, -4.0}}, 0.45},
                     {{{0.5, 1.0}, {0.3, 0.01}}}});
}

point::PathOptions step_hold(double stretch) {
  point::PathOptions o;
  o.kind = point::PathKind::uniaxial_strain;
  o.rate_per_s = 1.0e6;
  o.stretches = {stretch};
  o.steps = 200;
  o.hold_ms = 1000.0;
  return o;
}

TEST(LinearViscoelastic, ElasticUniaxialStrainIsExactInLogarithmicStrain) {
  // G0 = G_inf: sigma_11 = (K + 4/3 G) ln l, sigma_22 = (K - 2/3 G) ln l, at any stretch.
  const LinearViscoelastic law = lve(0.8, 0.8);
  std::vector<double> s = law.state_layout().initial_state();
  std::vector<double> next = s;
  for (const double l : {0.7, 1.0, 1.3, 1.8}) {
    const Response r = law.update(Vec3(l, 1.0, 1.0).asDiagonal(), 0.5, s, next);
    EXPECT_NEAR(r.cauchy_MPa(0, 0), (20.0 + 4.0 / 3.0 * 0.8) * std::log(l), 1e-12);
    EXPECT_NEAR(r.cauchy_MPa(1, 1), (20.0 - 2.0 / 3.0 * 0.8) * std::log(l), 1e-12);
  }
}

TEST(LinearViscoelastic, StepHoldRelaxesLikeItsShearModulus) {
  const LinearViscoelastic law = lve(1.0, 0.25);
  const point::PointRun run = point::run(Material(law), step_hold(1.05));
  ASSERT_TRUE(run.error.empty()) << run.error;
  const double e = std::log(1.05);
  const double t_ramp = run.rows[200].time_ms;
  for (std::size_t i = 201; i < run.rows.size(); i += 11) {
    const double t = run.rows[i].time_ms - 0.5 * t_ramp;
    const double g = 0.25 + 0.75 * std::exp(-0.1 * t);
    const double expected = 20.0 * e + 4.0 / 3.0 * g * e;
    EXPECT_NEAR(run.rows[i].true_stress_MPa, expected, 1e-4 * expected);
  }
  EXPECT_EQ(run.rows.back().damage, 0.0);
}

TEST(LinearViscoelastic, ObjectiveAndRefusesGInfAboveG0) {
  const LinearViscoelastic law = lve(1.0, 0.25);
  std::vector<double> s = law.state_layout().initial_state();
  std::vector<double> a = s;
  std::vector<double> b = s;
  Mat3 F = Vec3(1.2, 0.9, 0.95).asDiagonal();
  F(0, 1) = 0.2;
  const Mat3 Q = tensor::rotation(Vec3(1, 1, 0), 0.8);
  const Response r = law.update(F, 0.3, s, a);
  const Response rq = law.update(Q * F, 0.3, s, b);
  EXPECT_LE((rq.cauchy_MPa - Q * r.cauchy_MPa * Q.transpose()).norm(), 1e-12);
  EXPECT_THROW(lve(1.0, 1.5), InvalidParameter);
  EXPECT_THROW(LinearViscoelastic({"x", "", 1e-3, -1.0, 1.0, 0.5, 0.1}), InvalidParameter);
}

TEST(OgdenProny, StepHoldFollowsTheReducedRelaxationFunctionWithoutDamage) {
  const OgdenProny law = tissue();
  const point::PointRun run = point::run(Material(law), step_hold(1.3));
  ASSERT_TRUE(run.error.empty()) << run.error;
  const point::PointRow& peak = run.rows[200];
  // Instantaneous elastic stress of uniaxial strain: (1/J) sum mu (l^a - J^(-m a)), J = l.
  const double m = law.core().elastic().volumetric_exponent();
  double sigma_e = 0.0;
  for (const OgdenTerm& t : law.parameters().ogden.terms) {
    sigma_e += t.mu_MPa * (std::pow(1.3, t.alpha) - std::pow(1.3, -m * t.alpha)) / 1.3;
  }
  for (std::size_t i = 201; i < run.rows.size(); i += 9) {
    const double g = law.core().prony().relaxation(run.rows[i].time_ms - 0.5 * peak.time_ms);
    EXPECT_NEAR(run.rows[i].true_stress_MPa / sigma_e, g, 1e-3 * g);
    EXPECT_EQ(run.rows[i].damage, 0.0);
    EXPECT_FALSE(run.rows[i].failed);
  }
  EXPECT_FALSE(erodes(Material(law)));
}

TEST(Material, PoissonOverrideAppliesToOgdenLawsOnly) {
  const Material m = with_poisson_ratio(builtin("skin-average"), 0.3);
  EXPECT_EQ(std::get<QlvOgdenDamage>(m).parameters().ogden.poisson_ratio, 0.3);
  EXPECT_THROW((void)with_poisson_ratio(builtin("skin-average"), 0.5), InvalidParameter);
  EXPECT_THROW((void)with_poisson_ratio(Material(lve(1.0, 0.5)), 0.3), InvalidParameter);
  EXPECT_EQ(law_key(Material(tissue())), "ogden-prony");
  EXPECT_THROW((void)builtin("skin-medium"), std::out_of_range);
  EXPECT_EQ(builtin_names().size(), 11u); // 3 skin sets x 3 forms, adipose, muscle
  // The transversely isotropic skin keeps its Poisson override and its through-thickness term.
  const Material ti = with_poisson_ratio(builtin("skin-average-ti"), 0.3);
  EXPECT_EQ(law_key(ti), "qlv-ogden-ti-damage");
  EXPECT_EQ(std::get<QlvOgdenDamage>(ti).parameters().ogden.poisson_ratio, 0.3);
}

} // namespace
} // namespace dermadyn::material
