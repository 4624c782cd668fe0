// Compressible Ogden (Hill form): stress against a finite difference of the strain energy,
// small-strain moduli, wave speed and the published shear moduli.
#include "material/kinematics.hpp"
#include "material/material.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace dermadyn::material {
namespace {

using tensor::Mat3;
using tensor::Vec3;

double energy(const OgdenHill& law, const Mat3& F) {
  const PrincipalKinematics k = principal_kinematics(F);
  return law.energy_density(k.log_stretch, k.log_J);
}

/// First Piola-Kirchhoff stress P = tau F^-T from the law's principal Kirchhoff stresses.
Mat3 piola(const OgdenHill& law, const Mat3& F) {
  const PrincipalKinematics k = principal_kinematics(F);
  const Vec3 tau = law.principal(k.log_stretch, k.log_J).kirchhoff_MPa;
  const Mat3 kirchhoff =
      k.rotation * tensor::from_principal(tau, k.directions) * k.rotation.transpose();
  return kirchhoff * F.inverse().transpose();
}

/// Central difference of W over the nine components of F.
Mat3 piola_by_difference(const OgdenHill& law, const Mat3& F, double h) {
  Mat3 P;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      Mat3 plus = F;
      Mat3 minus = F;
      plus(i, j) += h;
      minus(i, j) -= h;
      P(i, j) = (energy(law, plus) - energy(law, minus)) / (2.0 * h);
    }
  }
  return P;
}

OgdenHill skin_elastic(const char* name) {
  return std::get<QlvOgdenDamage>(builtin(name)).core().elastic();
}

class EnergyCheck : public ::testing::TestWithParam<const char*> {};

TEST_P(EnergyCheck, StressIsTheDerivativeOfTheEnergy) {
  const OgdenHill law = skin_elastic(GetParam());
  const Mat3 q = tensor::rotation(Vec3(1.0, -2.0, 0.5), 0.6);
  const std::vector<Mat3> states{
      Mat3::Identity(),                                     // F = I: all roots repeated
      Mat3(Vec3(1.1, 1.1, 1.1).asDiagonal()),               // pure dilatation
      q * Vec3(1.2, 1.2, 0.9).asDiagonal() * q.transpose(), // two repeated stretches, rotated
      q * Vec3(1.3, 0.85, 0.95).asDiagonal(),               // distinct stretches with rotation
      (Mat3() << 1.1, 0.2, 0.0, 0.05, 0.95, 0.1, 0.0, -0.1, 1.02).finished()};
  test::Worst worst(std::string(GetParam()) + " |P - dW/dF| / max(1, |P|), 5 states incl. F = I");
  for (const Mat3& F : states) {
    const Mat3 exact = piola(law, F);
    const Mat3 difference = piola_by_difference(law, F, 1.0e-6);
    const double scale = std::max(1.0, exact.norm());
    worst.add((exact - difference).norm() / scale);
    EXPECT_LE((exact - difference).norm() / scale, 2.0e-7) << "F =\n" << F;
  }
}

INSTANTIATE_TEST_SUITE_P(SkinSets, EnergyCheck,
                         ::testing::Values("skin-average", "skin-upper", "skin-lower",
                                           "skin-average-c", "skin-upper-c", "skin-lower-c"));

TEST(OgdenHill, ZeroStressAndEnergyInTheReferenceState) {
  const OgdenHill law = skin_elastic("skin-average-c");
  const OgdenPrincipal p = law.principal(Vec3::Zero(), 0.0);
  EXPECT_EQ(p.kirchhoff_MPa, Vec3::Zero());
  EXPECT_EQ(law.energy_density(Vec3::Zero(), 0.0), 0.0);
  EXPECT_TRUE(p.drucker_stable);
}

TEST(OgdenHill, SmallStrainModuliFromTheStress) {
  // Uniaxial strain eps: sigma_11 = (K + 4/3 G) eps, sigma_22 = (K - 2/3 G) eps (at F -> I).
  const OgdenHill law = skin_elastic("skin-average");
  const double eps = 1.0e-7;
  const Vec3 log_stretch(0.0, 0.0, std::log1p(eps));
  const Vec3 tau = law.principal(log_stretch, log_stretch.sum()).kirchhoff_MPa;
  const double G = law.shear_modulus_MPa();
  const double K = law.bulk_modulus_MPa();
  EXPECT_NEAR(tau(2) / eps, K + 4.0 / 3.0 * G, 1.0e-5 * K);
  EXPECT_NEAR(tau(0) / eps, K - 2.0 / 3.0 * G, 1.0e-5 * K);
}

struct PublishedShear {
  const char* set;
  double shear_modulus_MPa; // ch. 5 table 9
};

TEST(OgdenHill, PublishedShearModuliBySimpleShear) {
  // tau_12 / gamma of a small simple shear equals 1/2 sum mu a; table 9 rounds mu and a, so
  // the published moduli are matched to 0.2 %.
  for (const PublishedShear& s :
       {PublishedShear{"skin-average", 2.303}, PublishedShear{"skin-upper", 3.872},
        PublishedShear{"skin-lower", 1.892}}) {
    const OgdenHill law = skin_elastic(s.set);
    const double gamma = 1.0e-6;
    Mat3 F = Mat3::Identity();
    F(0, 1) = gamma;
    const double shear = piola(law, F)(0, 1) / gamma;
    test::Worst published(std::string(s.set) + " shear modulus vs table 9");
    published.relative(shear, s.shear_modulus_MPa);
    EXPECT_NEAR(shear, law.shear_modulus_MPa(), 1.0e-5 * shear) << s.set;
    EXPECT_NEAR(shear, s.shear_modulus_MPa, 0.002 * s.shear_modulus_MPa) << s.set;
  }
}

TEST(OgdenHill, WaveModulusIsTheLongitudinalTangent) {
  // rho0 c^2 = d tau_k / d ln l_k - tau_k along a principal axis (uniaxial strain here).
  const OgdenHill law = skin_elastic("skin-average");
  const double G = law.shear_modulus_MPa();
  const double K = law.bulk_modulus_MPa();
  EXPECT_NEAR(law.principal(Vec3::Zero(), 0.0).longitudinal_modulus_MPa, K + 4.0 / 3.0 * G,
              1.0e-12 * K);
  const double e = std::log(1.4);
  const double h = 1.0e-6;
  const auto tau = [&](double x) { return law.principal(Vec3(0, 0, x), x).kirchhoff_MPa(2); };
  const double tangent = (tau(e + h) - tau(e - h)) / (2.0 * h);
  EXPECT_NEAR(law.principal(Vec3(0, 0, e), e).longitudinal_modulus_MPa, tangent - tau(e),
              1.0e-6 * tangent);
}

TEST(OgdenHill, RefusesNonPhysicalValues) {
  const auto make = [](std::vector<OgdenTerm> terms, double nu) {
    return OgdenHill(OgdenHillParameters{std::move(terms), nu});
  };
  EXPECT_THROW(make({{0.4, 10.0}}, 0.5), InvalidParameter);
  EXPECT_THROW(make({{0.4, 10.0}}, 0.0), InvalidParameter);
  EXPECT_THROW(make({{-0.4, 10.0}}, 0.4), InvalidParameter);            // sum mu a < 0
  EXPECT_THROW(make({{0.4, 2.0}, {-1.0, 1.0}}, 0.4), InvalidParameter); // sum mu a < 0
  EXPECT_THROW(make({{0.0, 2.0}}, 0.4), InvalidParameter);
  EXPECT_THROW(make({}, 0.4), InvalidParameter);
  EXPECT_THROW(make({{1, 1}, {1, 1}, {1, 1}, {1, 1}, {1, 1}}, 0.4), InvalidParameter);
  EXPECT_NO_THROW(make({{1, 1}, {1, 1}, {1, 1}, {-1, -1}}, 0.4));
  try {
    make({{0.4, 10.0}}, 0.5);
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.key(), "poisson_ratio");
    EXPECT_EQ(e.found(), "0.5");
  }
}

} // namespace
} // namespace dermadyn::material
