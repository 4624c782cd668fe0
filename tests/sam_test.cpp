// The sub-system pieces: the decoupled Ogden volumetric form, the impactor-force filter and
// the layered body-region mesh.

#include "calibrate/muscle_fit.hpp"
#include "material/ogden_prony.hpp"
#include "mesh/layered_cylinder.hpp"
#include "point/driver.hpp"
#include "setups/sam.hpp"
#include "test_support.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <iostream>
#include <numbers>

namespace dermadyn {
namespace {

using material::OgdenPronyParameters;
using tensor::Mat3;

/// A decoupled one-term Ogden; `g` = 0 makes it elastic (G_inf = 1).
OgdenPronyParameters tissue(double nu, double g) {
  OgdenPronyParameters p;
  p.name = "tissue";
  p.source = "test";
  p.density_g_per_mm3 = 1.04e-3;
  p.ogden = {{{0.0068, 7.0}}, nu};
  p.prony.terms = {{g, 1.0}};
  p.volumetric = material::Volumetric::decoupled;
  return p;
}

TEST(OgdenDecoupled, PureDilatationCarriesOnlyTheVolumetricStress) {
  // F = s I: the isochoric stretches are 1, so sigma = K (J - 1) / J I exactly, whatever the
  // Prony series does to the (zero) deviator.
  const material::OgdenProny law(tissue(0.49999, 0.5));
  const double K = material::OgdenDecoupled(law.parameters().ogden).bulk_modulus_MPa();
  EXPECT_NEAR(K, 2.0 * 0.0238 * 1.49999 / (3.0 * 2.0e-5), 1e-9 * K);
  std::vector<double> old_state(law.state_layout().size());
  law.state_layout().initialise(old_state);
  std::vector<double> new_state(old_state.size());
  for (const double s : {0.999, 1.0001, 1.01}) {
    const double J = s * s * s;
    const material::Response r = law.update(s * Mat3::Identity(), 1e-3, old_state, new_state);
    EXPECT_NEAR(r.cauchy_MPa(0, 0), K * (J - 1.0) / J, 1e-12 * K);
    EXPECT_NEAR(r.cauchy_MPa(0, 1), 0.0, 1e-15 * K);
    EXPECT_NEAR(r.cauchy_MPa(2, 2), r.cauchy_MPa(1, 1), 1e-12 * K);
  }
}

TEST(OgdenDecoupled, UniaxialMatchesIncompressibleOgdenAndWaveSpeeds) {
  // Lateral stress zero at nu = 0.49999: sum mu (l^a - l^(-a/2)) to 5e-4 (J - 1 = p / K),
  // in tension and at 50 % compression; the wave speeds at rest are sqrt((K + 4G/3) / rho)
  // (time step) and sqrt(4G/3 / rho) (hourglass scale).
  const OgdenPronyParameters p = tissue(0.49999, 0.0);
  const material::OgdenProny law(p);
  const point::PointRun run = point::run_history(law, point::Lateral::free_uniaxial,
                                                 {0.0, 1.0, 3.0}, {1.0, 1.5, 0.5}, 0.002);
  ASSERT_TRUE(run.error.empty()) << run.error;
  test::Worst worst("decoupled Ogden uniaxial vs incompressible closed form, relative");
  for (const point::PointRow& row : run.rows) {
    if (row.stretch == 1.0) {
      continue;
    }
    const double exact = test::incompressible_uniaxial(p.ogden, row.stretch);
    worst.relative(row.true_stress_MPa, exact);
    // The law is compressible to J - 1 = p / K (p = sigma / 3): the error is of that order.
    const double K = material::OgdenDecoupled(p.ogden).bulk_modulus_MPa();
    EXPECT_NEAR(row.J, 1.0, 1.01 * std::abs(exact) / (3.0 * K)) << row.stretch;
    EXPECT_NEAR(row.true_stress_MPa, exact, 5e-4 * std::abs(exact)) << row.stretch;
  }
  std::vector<double> a(law.state_layout().size());
  law.state_layout().initialise(a);
  std::vector<double> b(a.size());
  const material::Response r = law.update(Mat3::Identity(), 1e-3, a, b);
  const double G = 0.5 * 0.0068 * 7.0;
  const double K = material::OgdenDecoupled(p.ogden).bulk_modulus_MPa();
  EXPECT_NEAR(r.wave_speed_mm_per_ms, std::sqrt((K + 4.0 * G / 3.0) / 1.04e-3), 1e-9);
  EXPECT_NEAR(r.hourglass_wave_speed_mm_per_ms, std::sqrt(4.0 * G / 3.0 / 1.04e-3), 1e-9);
}

TEST(OgdenDecoupled, BuiltInMuscleMeetsItsMaterialPointTarget) {
  // Balaraman et al. (2006) via the reference data: 0.06 MPa true stress at 50 % compression
  // at 183 /s; mu was set by dermadyn fit muscle (examples/sam/calibrate-muscle.sh).
  const material::Material law = material::builtin("muscle");
  const auto& muscle = std::get<material::OgdenProny>(law).parameters();
  EXPECT_EQ(muscle.volumetric, material::Volumetric::decoupled);
  EXPECT_EQ(muscle.ogden.poisson_ratio, 0.49999);
  EXPECT_NEAR(calibrate::point_compression_stress(muscle, 0.5, 183.0), -0.06, 1e-9);
}

TEST(MuscleFit, StiffeningTermMeetsThePointTargetAndStaysDruckerStable) {
  // The second term of negative exponent carries `share` of the point stress at 50 %, the
  // point target is met exactly, each term has mu alpha > 0, and the law is Drucker-stable in
  // uniaxial compression to 70 % and tension to 1.5.
  calibrate::MuscleFitSpec spec;
  const auto start = std::get<material::OgdenProny>(material::builtin("muscle")).parameters();
  const material::OgdenPronyParameters p = calibrate::stiffened_to_point(start, -20.0, 0.01, spec);
  ASSERT_EQ(p.ogden.terms.size(), 2U);
  EXPECT_EQ(p.ogden.terms[0].alpha, start.ogden.terms[0].alpha);
  for (const material::OgdenTerm& t : p.ogden.terms) {
    EXPECT_GT(t.mu_MPa * t.alpha, 0.0);
  }
  EXPECT_NEAR(calibrate::point_compression_stress(p, 0.5, 183.0), -0.06, 1e-12);
  // The first term alone (its bulk modulus is the pair's to 1e-7) carries the rest at 50 %;
  // the second is negligible at 30 % and dominant at 65 % compression.
  material::OgdenPronyParameters first = p;
  first.ogden.terms = {p.ogden.terms[0]};
  EXPECT_NEAR(calibrate::point_compression_stress(first, 0.5, 183.0) / -0.06, 0.99, 1e-6);
  EXPECT_NEAR(calibrate::point_compression_stress(p, 0.3, 183.0) /
                  calibrate::point_compression_stress(first, 0.3, 183.0),
              1.0, 1e-3);
  EXPECT_GT(calibrate::point_compression_stress(p, 0.65, 183.0) /
                calibrate::point_compression_stress(first, 0.65, 183.0),
            3.0);
  const material::OgdenProny law(p);
  for (const double end : {0.3, 1.5}) {
    const point::PointRun run =
        point::run_history(law, point::Lateral::free_uniaxial, {0.0, 2.0}, {1.0, end}, 0.002);
    ASSERT_TRUE(run.error.empty()) << run.error;
    EXPECT_FALSE(run.first_unstable_stretch.has_value()) << end;
  }
  calibrate::MuscleFitSpec bad;
  bad.form = calibrate::MuscleForm::stiffening;
  bad.stiffening_alpha = 5.0;
  bad.start = start;
  EXPECT_THROW((void)calibrate::fit_muscle(bad, std::cout), std::invalid_argument);
}

TEST(ImpactorForce, MassTimesDecelerationAndTheFilterResponse) {
  // Constant deceleration a: the force is m a everywhere (the filter passes a constant).
  std::vector<double> t;
  std::vector<double> v;
  for (int i = 0; i <= 400; ++i) {
    t.push_back(0.01 * i);
    v.push_back(11.0 - 2.5 * t.back());
  }
  const setups::sam::FilteredForce f = setups::sam::impactor_force(t, v, 40.0, 4, 4000.0);
  ASSERT_EQ(f.filtered_N.size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(f.raw_N[i], 100.0, 1e-9);
    EXPECT_NEAR(f.filtered_N[i], 100.0, 1e-6);
  }
  // Sines at 100 kHz sampling: 500 Hz passes, the cut-off is at -3 dB (1/sqrt 2 in
  // amplitude), 40 kHz is gone.
  const auto amplitude = [](double hz) {
    std::vector<double> time;
    std::vector<double> x;
    for (int i = 0; i <= 4000; ++i) {
      time.push_back(0.01 * i);
      x.push_back(std::sin(2.0 * std::numbers::pi * hz * 1e-3 * time.back()));
    }
    const setups::sam::FilteredForce y = setups::sam::low_pass(time, x, 4, 4000.0);
    double peak = 0.0;
    for (std::size_t i = 1000; i < 3000; ++i) { // away from the ends
      peak = std::max(peak, std::abs(y.filtered_N[i]));
    }
    return peak;
  };
  EXPECT_NEAR(amplitude(500.0), 1.0, 0.01);
  EXPECT_NEAR(amplitude(4000.0), 1.0 / std::sqrt(2.0), 0.02);
  EXPECT_LT(amplitude(40000.0), 1e-3);
}

TEST(ImpactorForce, ARecordStartingAtContactFiltersAsOneStartingInFreeFlight) {
  // Free flight at 11 m/s to t = 1 ms, then contact: the first 0.01 ms interval loses 0.7 m/s
  // (a flat face's slap on the skin's nodes), then a steady 100 N.
  const auto velocity = [](double t) {
    return t <= 1.0 ? 11.0 : 11.0 - 0.7 * std::min(1.0, (t - 1.0) / 0.01) - 2.5 * (t - 1.0);
  };
  std::vector<double> t_long;
  std::vector<double> v_long;
  std::vector<double> t_short;
  std::vector<double> v_short;
  for (int i = 0; i <= 600; ++i) {
    t_long.push_back(0.01 * i);
    v_long.push_back(velocity(t_long.back()));
    if (i >= 100) {
      t_short.push_back(0.01 * (i - 100));
      v_short.push_back(v_long.back());
    }
  }
  using setups::sam::RecordStart;
  const auto from_flight =
      setups::sam::impactor_force(t_long, v_long, 40.0, 4, 4000.0, RecordStart::free_flight);
  const auto at_contact =
      setups::sam::impactor_force(t_short, v_short, 40.0, 4, 4000.0, RecordStart::free_flight);
  const auto reflected =
      setups::sam::impactor_force(t_short, v_short, 40.0, 4, 4000.0, RecordStart::unknown);
  ASSERT_EQ(at_contact.filtered_N.size(), t_short.size());
  double peak = 0.0;
  for (std::size_t i = 0; i < t_short.size(); ++i) {
    EXPECT_NEAR(at_contact.raw_N[i], from_flight.raw_N[i + 100], 1e-9) << i;
    EXPECT_NEAR(at_contact.filtered_N[i], from_flight.filtered_N[i + 100], 1e-9) << i;
    peak = std::max(peak, at_contact.filtered_N[i]);
  }
  // The slap's impulse (40 g x 0.7 m/s = 28 N ms) spread by the 4 kHz low pass: a few hundred N,
  // not the 2,800 N of the raw first interval that the reflection keeps at t = 0.
  EXPECT_LT(peak, 600.0);
  EXPECT_GT(reflected.filtered_N.front(), 2000.0);
}

TEST(LayeredCylinder, BodyRegionMeshAndAllFineDisc) {
  // Pectoralis major with the study's sphere (fine to 2.5 radii): of order 10^4 elements, at
  // least 2 through the skin, the edge on the model radius; a fine radius at the model radius
  // meshes the whole disc fine.
  const mesh::Mesh pm = mesh::layered_cylinder(
      {60.0, 2.5 * 8.636, 1.0, 4.0, setups::sam::tissue_layers(1.52, 4.72, 14.94), 2, {}});
  EXPECT_GT(pm.element_count(), 5000);
  EXPECT_LT(pm.element_count(), 30000);
  for (const int n : pm.node_set("outer").nodes) {
    EXPECT_NEAR(pm.coordinates_mm[static_cast<std::size_t>(n)].head<2>().norm(), 60.0, 1e-9);
  }
  double lowest_skin = 0.0;
  for (const int n : pm.node_set("skin_nodes").nodes) {
    lowest_skin = std::min(lowest_skin, pm.coordinates_mm[static_cast<std::size_t>(n)](2));
  }
  EXPECT_NEAR(lowest_skin, -1.52, 1e-12);
  const mesh::Mesh small = mesh::layered_cylinder(
      {20.0, 20.0, 1.0, 4.0, setups::sam::tissue_layers(1.52, 4.72, 14.94), 2, {}});
  for (const int n : small.node_set("outer").nodes) {
    EXPECT_NEAR(small.coordinates_mm[static_cast<std::size_t>(n)].head<2>().norm(), 20.0, 1e-9);
  }
}

TEST(LayeredCylinder, FarFieldElementsAreTheListedBlocksOutsideTheFineRadius) {
  // The study mesh: far_field_one_point's elements are those of the listed blocks whose
  // centroid lies outside the fine region, in the solver's order; the skin keeps every one.
  const double fine = 2.5 * 8.636;
  const mesh::Mesh pm = mesh::layered_cylinder(
      {60.0, fine, 1.5, 4.0, setups::sam::tissue_layers(1.52, 4.72, 14.94, 3.0), 2, 1.0, {}});
  const std::vector<std::size_t> far =
      setups::sam::elements_beyond_radius(pm, fine, {"adipose", "muscle"});
  std::vector<std::string> block_of;
  std::vector<double> radius_of;
  for (const mesh::ElementBlock& b : pm.blocks) {
    for (const mesh::Hex8& h : b.elements) {
      tensor::Vec3 c = tensor::Vec3::Zero();
      for (const int n : h) {
        c += pm.coordinates_mm[static_cast<std::size_t>(n)] / 8.0;
      }
      block_of.push_back(b.name);
      radius_of.push_back(c.head<2>().norm());
    }
  }
  std::size_t expected = 0;
  for (std::size_t e = 0; e < block_of.size(); ++e) {
    expected += block_of[e] != "skin" && radius_of[e] > fine ? 1 : 0;
  }
  EXPECT_EQ(far.size(), expected);
  EXPECT_GT(far.size(), block_of.size() / 3); // the graded ring is most of the model
  EXPECT_TRUE(std::is_sorted(far.begin(), far.end()));
  for (const std::size_t e : far) {
    EXPECT_NE(block_of[e], "skin");
    EXPECT_GT(radius_of[e], fine);
  }
  EXPECT_TRUE(setups::sam::elements_beyond_radius(pm, 60.0, {"adipose", "muscle"}).empty());
  EXPECT_TRUE(setups::sam::elements_beyond_radius(pm, fine, {}).empty());
}

} // namespace
} // namespace dermadyn
