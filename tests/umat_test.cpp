// The LS-DYNA user material (lsdyna/umat_skin.f, compiled by gfortran) against the C++ skin law:
// the same deformation-gradient histories as the point driver (uniaxial to failure, relaxation,
// load-unload past lam*, a rotating general path, simple shear) for every isotropic built-in
// skin set: stress within 1e-9 of |sigma|, damage and the failure step equal. And the card.
#include "io/lsdyna_card.hpp"
#include "material/material.hpp"
#include "point/driver.hpp"
#include "test_support.hpp"

#include <cstdint>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <random>

extern "C" void umat41_(double* cm, double* eps, double* sig, double* epsp, double* hsv,
                        double* dt1, double* capa, char* etype, double* tt, double* temper,
                        int* failel, double* crv, int* nnpcrv, double* cma, double* qmat,
                        double* elsiz, std::int64_t* idele, int* reject, std::size_t etype_len);

namespace dermadyn::io {
namespace {

using tensor::Mat3;

/// One integration point of the user material, as LS-DYNA calls it with IHYPER = 1.
class UmatPoint {
public:
  explicit UmatPoint(const material::QlvOgdenDamage& law)
      : cm_(umat_constants(law)), nhv_(static_cast<std::size_t>(umat_history_count(law))),
        hsv_(nhv_ + 9, 0.0) {}

  struct Result {
    Mat3 sigma;
    double damage;
    bool failed;
    bool rejected;
  };

  Result step(const Mat3& F, double dt) {
    for (int j = 0; j < 3; ++j) { // column by column: F11, F21, F31, F12, ...
      for (int i = 0; i < 3; ++i) {
        hsv_[nhv_ + static_cast<std::size_t>(i + 3 * j)] = F(i, j);
      }
    }
    double eps[6] = {};
    double sig[6] = {};
    double epsp = 0.0, capa = 1.0, tt = 0.0, temper = 0.0, elsiz = 1.0;
    double crv[2] = {}, cma[1] = {}, qmat[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    int nnpcrv[1] = {};
    std::int64_t idele = 1;
    int reject = 0;
    char etype[5] = {'s', 'o', 'l', 'i', 'd'};
    umat41_(cm_.data(), eps, sig, &epsp, hsv_.data(), &dt, &capa, etype, &tt, &temper, &failel_,
            crv, nnpcrv, cma, qmat, &elsiz, &idele, &reject, 5);
    Mat3 s;
    s << sig[0], sig[3], sig[5], sig[3], sig[1], sig[4], sig[5], sig[4], sig[2];
    return {s, hsv_[nhv_ - 1], failel_ != 0, reject != 0};
  }

private:
  std::vector<double> cm_;
  std::size_t nhv_;
  std::vector<double> hsv_;
  int failel_ = 0;
};

/// Drives the C++ law and the user material through the same F history (one F per step, the
/// step's dt) and checks them; returns the worst relative stress error.
double compare(const material::Material& m, const std::vector<Mat3>& F,
               const std::vector<double>& dt, const std::string& what) {
  const auto& law = std::get<material::QlvOgdenDamage>(m);
  UmatPoint umat(law);
  std::vector<double> old = law.state_layout().initial_state();
  std::vector<double> next(old.size());
  double worst = 0.0;
  double peak = 0.0;
  std::optional<std::size_t> failed_cpp;
  std::optional<std::size_t> failed_umat;
  for (std::size_t k = 0; k < F.size(); ++k) {
    const material::Response r = law.update(F[k], dt[k], old, next);
    const UmatPoint::Result u = umat.step(F[k], dt[k]);
    EXPECT_FALSE(u.rejected) << what << " step " << k;
    // Relative to the largest stress of the path so far: where an unloading stress passes
    // through zero, its own size is no scale.
    peak = std::max(peak, r.cauchy_MPa.norm());
    const double scale = std::max(peak, 1.0e-9);
    const double error = (u.sigma - r.cauchy_MPa).norm() / scale;
    worst = std::max(worst, error);
    EXPECT_LE(error, 1.0e-9) << what << " step " << k;
    EXPECT_NEAR(u.damage, r.damage, 1.0e-13) << what << " step " << k;
    if (r.failed && !failed_cpp) {
      failed_cpp = k;
    }
    if (u.failed && !failed_umat) {
      failed_umat = k;
    }
    old.swap(next);
  }
  EXPECT_EQ(failed_cpp, failed_umat)
      << what << ": the failure step" << (failed_cpp ? fmt::format(" (C++ {})", *failed_cpp) : "")
      << (failed_umat ? fmt::format(" (umat {})", *failed_umat) : "");
  return worst;
}

/// The point driver's F history (diagonal, its own lateral stretches) and time steps. The -c
/// sets' tension ends where their lateral equilibrium folds (lam about 1.2, theory.md §2): the
/// rows up to there.
void driver_history(const material::Material& m, const point::PathOptions& o, std::vector<Mat3>& F,
                    std::vector<double>& dt) {
  const point::PointRun run = point::run(m, o);
  ASSERT_TRUE(run.error.empty() || material::name(m).ends_with("-c")) << run.error;
  ASSERT_GT(run.rows.size(), 50u);
  for (std::size_t k = 1; k < run.rows.size(); ++k) {
    const point::PointRow& r = run.rows[k];
    F.push_back(tensor::Vec3(r.stretch, r.lateral_stretch, r.normal_stretch).asDiagonal());
    dt.push_back(r.time_ms - run.rows[k - 1].time_ms);
  }
}

class UmatAgainstLaw : public ::testing::TestWithParam<const char*> {};

TEST_P(UmatAgainstLaw, FollowsTheCppLawOnThePointDriversPaths) {
  const material::Material m = material::builtin(GetParam());
  const auto& law = std::get<material::QlvOgdenDamage>(m);
  test::Worst worst(std::string("umat41 vs C++ law, |sigma| error / the path's largest |sigma|, ") +
                    GetParam());
  const auto path = [&](const point::PathOptions& o, const std::string& what) {
    std::vector<Mat3> F;
    std::vector<double> dt;
    driver_history(m, o, F, dt);
    worst.add(compare(m, F, dt, what));
  };
  path(point::PathOptions{}, "uniaxial 180 /s"); // to failure
  point::PathOptions relax;
  relax.kind = point::PathKind::relaxation;
  relax.rate_per_s = 2.0;
  relax.stretches = {1.1, 1.15, 1.2, 1.3};
  relax.hold_ms = 60000.0;
  relax.steps = 300;
  path(relax, "relaxation");
  point::PathOptions cycle; // past lam*: the damage grows on loading only
  cycle.kind = point::PathKind::load_unload;
  cycle.stretches = {law.parameters().damage.initiation_stretch + 0.05};
  cycle.cycles = 2;
  cycle.steps = 400;
  path(cycle, "load-unload past lam*");
  {
    // A general path with rotation: constant velocity gradient, stretched along z to failure.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Mat3 L;
    for (int k = 0; k < 9; ++k) {
      L(k / 3, k % 3) = 0.3 * u(rng);
    }
    L(2, 2) = 0.7;
    std::vector<Mat3> F{Mat3::Identity()};
    std::vector<double> dt{0.002};
    for (int k = 0; k < 400; ++k) {
      F.push_back(F.back() + 0.002 * L * F.back());
      dt.push_back(0.002);
    }
    worst.add(compare(m, F, dt, "rotating general path"));
  }
}

INSTANTIATE_TEST_SUITE_P(SkinSets, UmatAgainstLaw,
                         ::testing::Values("skin-average", "skin-upper", "skin-lower",
                                           "skin-average-c", "skin-upper-c", "skin-lower-c"));

TEST(Umat, ReadsTheDeformationGradientColumnByColumn) {
  // Simple shear F = I + g e_x e_y^T: read row by row, the user material would shear the
  // other way and swap sigma_xx and sigma_yy.
  const material::Material m = material::builtin("skin-average");
  const auto& law = std::get<material::QlvOgdenDamage>(m);
  Mat3 F = Mat3::Identity();
  F(0, 1) = 0.4;
  UmatPoint umat(law);
  std::vector<double> old = law.state_layout().initial_state();
  std::vector<double> next(old.size());
  const material::Response r = law.update(F, 0.0, old, next);
  const UmatPoint::Result u = umat.step(F, 0.0);
  EXPECT_GT(std::abs(r.cauchy_MPa(0, 0) - r.cauchy_MPa(1, 1)), 0.1); // the check can fail
  EXPECT_LE((u.sigma - r.cauchy_MPa).norm(), 1.0e-12 * r.cauchy_MPa.norm());
}

TEST(Umat, RefusesAnInvertedElementAndTheTransverselyIsotropicSkin) {
  const auto law = std::get<material::QlvOgdenDamage>(material::builtin("skin-average"));
  UmatPoint umat(law);
  Mat3 F = Mat3::Identity();
  F(2, 2) = -0.5;
  EXPECT_TRUE(umat.step(F, 0.001).rejected);
  EXPECT_THROW((void)umat_constants(
                   std::get<material::QlvOgdenDamage>(material::builtin("skin-average-ti"))),
               std::invalid_argument);
  auto p = law.parameters(); // a size regularisation is LS-DYNA's LCREGD, not the umat's
  p.damage.size_regularisation = {{1.0}, {1.05}};
  EXPECT_THROW((void)umat_constants(material::QlvOgdenDamage(p)), std::invalid_argument);
}

TEST(LsdynaCard, UserMaterialCardCarriesTheConstantsItsFieldsCanHold) {
  const auto law = std::get<material::QlvOgdenDamage>(material::builtin("skin-average"));
  const std::string card = lsdyna_user_material_card(law, 7);
  EXPECT_NE(card.find("*MAT_USER_DEFINED_MATERIAL_MODELS\n"), std::string::npos);
  // MID 7, RO, MT 41, LMC 36, NHV 38 (5 Prony terms), IORTHO 0, IBULK 1, IG 2.
  EXPECT_NE(card.find("         7    0.0011        41        36        38         0         1"
                      "         2\n"),
            std::string::npos)
      << card;
  EXPECT_NE(card.find("         0         1         0         1         0         0\n"),
            std::string::npos);
  // Every data line is at most 80 characters of 10-character fields; the values read back.
  const std::vector<double> cm = umat_constants(law);
  std::vector<double> read;
  std::size_t at = card.find("$ P1-P8\n");
  ASSERT_NE(at, std::string::npos);
  std::istringstream lines(card.substr(at));
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("$")) {
      continue;
    }
    ASSERT_LE(line.size(), 80u) << line;
    for (std::size_t f = 0; f + 10 <= line.size(); f += 10) {
      read.push_back(std::stod(line.substr(f, 10)));
    }
  }
  ASSERT_EQ(read.size(), cm.size());
  for (std::size_t k = 0; k < cm.size(); ++k) {
    EXPECT_NEAR(read[k], cm[k], 1.0e-7 * std::max(1.0, std::abs(cm[k]))) << "cm(" << k + 1 << ")";
  }
  EXPECT_EQ(cm[12], 5.0);  // Prony terms
  EXPECT_EQ(cm[32], 1.61); // failure stretch
  EXPECT_EQ(lsdyna_field(1.0e-4), "0.0001");
  EXPECT_EQ(lsdyna_field(-1.089), "-1.089");
  EXPECT_EQ(lsdyna_field(41.0), "41.0");
  EXPECT_LE(lsdyna_field(16.934162349).size(), 10u);
}

} // namespace
} // namespace dermadyn::io
