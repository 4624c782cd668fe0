// The transversely isotropic skin (qlv-ogden-ti-damage): the stress against a finite difference
// of the strain energy (also at F = I and with N rotated), objectivity and material symmetry
// about N, the isotropic law wherever lam_N >= 1, the point driver's two lateral unknowns,
// through-thickness compression against table 10's response, and the layer normals.
#include "material/kinematics.hpp"
#include "material/material.hpp"
#include "mesh/block_generator.hpp"
#include "point/driver.hpp"
#include "solver/hex8.hpp"
#include "test_support.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace dermadyn::material {
namespace {

using tensor::Mat3;
using tensor::Vec3;

/// The set with viscoelasticity and damage switched off: a hyperelastic law.
QlvOgdenDamage elastic_ti(const char* name) {
  QlvOgdenDamageParameters p = std::get<QlvOgdenDamage>(builtin(name)).parameters();
  p.switches = {false, false, true};
  return QlvOgdenDamage(std::move(p));
}

std::vector<double> state_with_normal(const QlvOgdenDamage& law, const Vec3& N) {
  std::vector<double> s = law.state_layout().initial_state();
  std::copy_n(N.data(), 3, s.begin() + static_cast<std::ptrdiff_t>(law.normal_offset()));
  return s;
}

Mat3 cauchy(const QlvOgdenDamage& law, const Mat3& F, const Vec3& N) {
  const std::vector<double> old = state_with_normal(law, N);
  std::vector<double> next(old.size());
  return law.update(F, 0.0, old, next).cauchy_MPa;
}

double energy(const QlvOgdenDamage& law, const Mat3& F, const Vec3& N) {
  const PrincipalKinematics k = principal_kinematics(F);
  return law.core().elastic().energy_density(k.log_stretch, k.log_J) +
         law.through_thickness()->energy_density(F, N);
}

class TiEnergyCheck : public ::testing::TestWithParam<const char*> {};

TEST_P(TiEnergyCheck, StressIsTheDerivativeOfTheEnergy) {
  const QlvOgdenDamage law = elastic_ti(GetParam());
  const Mat3 q = tensor::rotation(Vec3(1.0, -2.0, 0.5), 0.6);
  const Vec3 z(0, 0, 1);
  const Vec3 tilted = q * z;
  struct Case {
    Mat3 F;
    Vec3 N;
  };
  const std::vector<Case> cases{
      {Mat3::Identity(), z},                         // F = I (the term's kink)
      {Mat3(Vec3(1.05, 1.05, 0.8).asDiagonal()), z}, // compressed along N
      {Mat3(Vec3(1.3, 0.9, 0.7).asDiagonal()), z},   // in-plane tension, thinning
      {q * Vec3(1.2, 0.95, 0.75).asDiagonal() * q.transpose(), tilted}, // N rotated
      {(Mat3() << 1.1, 0.2, 0.0, 0.05, 0.95, 0.1, 0.0, -0.1, 0.8).finished(), tilted},
      {Mat3(Vec3(0.9, 0.9, 1.2).asDiagonal()), z}}; // stretched along N: the term is off
  test::Worst worst(std::string(GetParam()) + " |P - dW/dF| / max(1, |P|), 6 states incl. F = I");
  constexpr double h = 1.0e-7;
  for (const Case& c : cases) {
    const Mat3 P = c.F.determinant() * cauchy(law, c.F, c.N) * c.F.inverse().transpose();
    Mat3 difference;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        Mat3 plus = c.F;
        Mat3 minus = c.F;
        plus(i, j) += h;
        minus(i, j) -= h;
        difference(i, j) = (energy(law, plus, c.N) - energy(law, minus, c.N)) / (2.0 * h);
      }
    }
    const double error = (P - difference).norm() / std::max(1.0, P.norm());
    worst.add(error);
    // At F = I the central difference straddles the term's switch: an O(h) error from its jump
    // in stiffness, |mu a| h / 4 (1.5e-7 for the upper set); elsewhere O(h^2) and round-off.
    EXPECT_LE(error, 5.0e-7) << "F =\n" << c.F << "\nN = " << c.N.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(TiSets, TiEnergyCheck,
                         ::testing::Values("skin-average-ti", "skin-upper-ti", "skin-lower-ti"));

TEST(TransverselyIsotropicSkin, ObjectiveAndSymmetricAboutTheNormal) {
  const auto law = std::get<QlvOgdenDamage>(builtin("skin-average-ti"));
  const Mat3 F = (Mat3() << 1.2, 0.1, 0.05, -0.05, 1.05, 0.1, 0.02, -0.1, 0.75).finished();
  const Vec3 N = Vec3(0.2, -0.3, 1.0).normalized();
  const Mat3 sigma = cauchy(law, F, N);
  const Mat3 q = tensor::rotation(Vec3(0.3, 1.0, -0.4), 1.1);
  // A rigid rotation after the deformation rotates the stress (N is a reference direction).
  const Mat3 rotated = cauchy(law, q * F, N);
  EXPECT_LE((rotated - q * sigma * q.transpose()).norm(), 1.0e-12 * sigma.norm());
  // The same material turned by q: the reference and N turn together, the stress does not.
  const Mat3 turned = cauchy(law, F * q.transpose(), q * N);
  EXPECT_LE((turned - sigma).norm(), 1.0e-12 * sigma.norm());
  // Rotations about N are symmetries: F Q_N^T with the same N gives the same stress.
  const Mat3 about_n = tensor::rotation(N, 0.7);
  EXPECT_LE((cauchy(law, F * about_n.transpose(), N) - sigma).norm(), 1.0e-12 * sigma.norm());
}

TEST(TransverselyIsotropicSkin, IsTheIsotropicLawWhereverTheNormalIsNotCompressed) {
  const auto ti = std::get<QlvOgdenDamage>(builtin("skin-average-ti"));
  const auto iso = std::get<QlvOgdenDamage>(builtin("skin-average"));
  const Vec3 N(0, 0, 1);
  // Stretched along N, and a shear that keeps |F N| = 1: a full QLV-damage history.
  for (const Mat3& F : {Mat3(Vec3(0.9, 0.95, 1.3).asDiagonal()),
                        Mat3((Mat3() << 1.0, 0.3, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0).finished())}) {
    std::vector<double> a = state_with_normal(ti, N);
    std::vector<double> an(a.size());
    std::vector<double> b = iso.state_layout().initial_state();
    std::vector<double> bn(b.size());
    for (int step = 1; step <= 20; ++step) {
      const Mat3 Fs = Mat3::Identity() + (F - Mat3::Identity()) * (step / 20.0);
      const Response ra = ti.update(Fs, 0.01, a, an);
      const Response rb = iso.update(Fs, 0.01, b, bn);
      ASSERT_EQ(ra.cauchy_MPa, rb.cauchy_MPa) << "step " << step;
      ASSERT_EQ(ra.damage, rb.damage);
      a.swap(an);
      b.swap(bn);
    }
  }
}

TEST(TransverselyIsotropicSkin, InPlaneUniaxialSolvesBothLateralStretches) {
  // Elastic, so the stress at each row's F can be recomputed from a fresh state.
  const Material law = elastic_ti("skin-average-ti");
  point::PathOptions o;
  o.stretches = {1.5};
  o.steps = 200;
  const point::PointRun run = point::run(law, o);
  ASSERT_TRUE(run.error.empty()) << run.error;
  const Vec3 N(0, 0, 1);
  double worst = 0.0;
  for (const point::PointRow& r : run.rows) {
    const Mat3 F = Vec3(r.stretch, r.lateral_stretch, r.normal_stretch).asDiagonal();
    const Mat3 s = cauchy(std::get<QlvOgdenDamage>(law), F, N);
    worst = std::max({worst, std::abs(s(1, 1)), std::abs(s(2, 2))});
    EXPECT_NEAR(r.J, F.determinant(), 1e-14);
  }
  EXPECT_LE(worst, 1.0e-9);
  // The term thins the skin: the two lateral stretches differ.
  EXPECT_LT(run.rows.back().normal_stretch, run.rows.back().lateral_stretch - 0.05);
}

TEST(TransverselyIsotropicSkin, AnIsotropicLawRespondsAlikeInBothDirections) {
  point::PathOptions in_plane;
  in_plane.stretches = {0.7};
  in_plane.steps = 100;
  point::PathOptions through = in_plane;
  through.direction = point::Direction::through_thickness;
  const Material iso = builtin("skin-average");
  const point::PointRun a = point::run(iso, in_plane);
  const point::PointRun b = point::run(iso, through);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_EQ(a.rows[i].true_stress_MPa, b.rows[i].true_stress_MPa);
  }
  // Through the thickness the normal stretch is the axial one.
  EXPECT_EQ(b.rows.back().normal_stretch, b.rows.back().stretch);
  point::PathOptions biaxial = through;
  biaxial.kind = point::PathKind::equibiaxial;
  biaxial.stretches = {1.2};
  EXPECT_THROW(point::validate(biaxial), std::invalid_argument);
}

class TiCompression : public ::testing::TestWithParam<const char*> {};

TEST_P(TiCompression, ThroughTheThicknessFollowsTableTensCompressionResponse) {
  // scripts/fit_through_thickness.py fitted the term to this curve (1 /s, to stretch 0.5).
  const std::string bound = GetParam();
  point::PathOptions o;
  o.direction = point::Direction::through_thickness;
  o.stretches = {0.5};
  o.rate_per_s = 1.0;
  o.steps = 200;
  const point::PointRun ti = point::run(builtin("skin-" + bound + "-ti"), o);
  const point::PointRun c = point::run(builtin("skin-" + bound + "-c"), o);
  const point::PointRun iso = point::run(builtin("skin-" + bound), o);
  ASSERT_EQ(ti.rows.size(), c.rows.size());
  double sq = 0.0;
  double sq_iso = 0.0;
  double mean = 0.0;
  for (std::size_t i = 1; i < c.rows.size(); ++i) {
    sq += std::pow(ti.rows[i].eng_stress_MPa - c.rows[i].eng_stress_MPa, 2);
    sq_iso += std::pow(iso.rows[i].eng_stress_MPa - c.rows[i].eng_stress_MPa, 2);
    mean += std::abs(c.rows[i].eng_stress_MPa);
  }
  const double n = static_cast<double>(c.rows.size() - 1);
  const double nrmse = std::sqrt(sq / n) / (mean / n);
  test::Worst report("skin-" + bound + "-ti through-thickness N-RMSE against -c");
  report.add(nrmse);
  EXPECT_LE(nrmse, 0.03);
  EXPECT_GT(std::sqrt(sq_iso / n) / (mean / n), 5.0 * nrmse); // table 9 alone is far off
}

INSTANTIATE_TEST_SUITE_P(TiSets, TiCompression, ::testing::Values("average", "upper", "lower"));

/// The eight nodes of each element of `m`.
std::vector<solver::Nodes8> element_nodes(const mesh::Mesh& m) {
  std::vector<solver::Nodes8> out;
  for (const mesh::Hex8& e : m.blocks.front().elements) {
    solver::Nodes8& x = out.emplace_back();
    for (std::size_t a = 0; a < 8; ++a) {
      x[a] = m.coordinates_mm[static_cast<std::size_t>(e[a])];
    }
  }
  return out;
}

TEST(LayerNormals, FlatBlockAndShearedColumns) {
  mesh::Mesh m = mesh::block_mesh({Vec3::Zero(), Vec3(2, 2, 1), {2, 2, 1}, 0, "skin"});
  for (const solver::Nodes8& x : element_nodes(m)) {
    EXPECT_NEAR((solver::layer_normal(x).normalized() - Vec3(0, 0, 1)).norm(), 0.0, 1e-15);
  }
  // Columns moved vertically by z = 0.5 x (a tilted sheet): the normal is the sheet's.
  for (Vec3& x : m.coordinates_mm) {
    x(2) += 0.5 * x(0);
  }
  const Vec3 expected = Vec3(-0.5, 0, 1).normalized();
  for (const solver::Nodes8& x : element_nodes(m)) {
    EXPECT_NEAR((solver::layer_normal(x).normalized() - expected).norm(), 0.0, 1e-14);
  }
  // A flattened element (top face on the bottom one, edge-on): no normal.
  solver::Nodes8 flat = element_nodes(m).front();
  for (Vec3& x : flat) {
    x(1) = 0.0;
  }
  EXPECT_EQ(solver::layer_normal(flat), Vec3::Zero());
}

} // namespace
} // namespace dermadyn::material
