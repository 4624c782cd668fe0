// The packed (lane) kernels against their scalar references: exp and log, the Jacobi
// eigen-decomposition, the FB gradient, and the skin law over a loading history.
#include "material/law_lanes.hpp"
#include "material/material.hpp"
#include "solver/hex8.hpp"
#include "tensor/fast_math.hpp"
#include "tensor/lanes.hpp"
#include "test_support.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <memory>
#include <random>

namespace dermadyn::tensor {
namespace {

/// Distance in units in the last place between two finite doubles of the same sign.
double ulps(double a, double b) {
  const auto ia = std::bit_cast<std::int64_t>(a);
  const auto ib = std::bit_cast<std::int64_t>(b);
  return static_cast<double>(ia > ib ? ia - ib : ib - ia);
}

TEST(Lanes, ExpInRangeIsWithinTwoUlpOfTheLibrary) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> wide(-700.0, 700.0);
  std::uniform_real_distribution<double> near_zero(-2.0, 2.0);
  test::Worst worst("exp_in_range vs std::exp, ulp");
  for (int i = 0; i < 200000; ++i) {
    const double x = i % 2 == 0 ? wide(rng) : near_zero(rng);
    const double error = ulps(exp_in_range(x), std::exp(x));
    worst.add(error);
    ASSERT_LE(error, 2.0) << "x = " << x;
  }
  EXPECT_EQ(exp_in_range(0.0), 1.0);
}

TEST(Lanes, LogInRangeIsFastLogBitForBit) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> exponent(-1000.0, 1000.0);
  std::uniform_real_distribution<double> near_one(0.5, 2.0);
  for (int i = 0; i < 200000; ++i) {
    const double x = i % 2 == 0 ? std::pow(2.0, exponent(rng)) * near_one(rng) : near_one(rng);
    ASSERT_EQ(log_in_range(x), fast_log(x)) << "x = " << x;
  }
}

/// C = F^T F of a random F: identity plus `size` times a random matrix.
Mat3 random_c(std::mt19937& rng, double size) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat3 F = Mat3::Identity();
  for (int k = 0; k < 9; ++k) {
    F(k / 3, k % 3) += size * u(rng);
  }
  return F.transpose() * F;
}

/// Q diag(values) Q^T for a random rotation Q: tensors with chosen (repeated) eigenvalues.
Mat3 rotated(std::mt19937& rng, const Vec3& values) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
  const Mat3 Q = q.toRotationMatrix();
  return Q * values.asDiagonal() * Q.transpose();
}

TEST(Lanes, JacobiEigenDecompositionReconstructsTheTensor) {
  std::mt19937 rng(13);
  std::vector<Mat3> cases;
  for (int i = 0; i < 64; ++i) {
    cases.push_back(random_c(rng, 1.0e-6));                             // near the reference state
    cases.push_back(random_c(rng, 0.05));                               // strains of an impact
    cases.push_back(random_c(rng, 0.6));                                // near failure and beyond
    cases.push_back(rotated(rng, Vec3(1.44, 0.83, 0.83)));              // uniaxial: a double root
    cases.push_back(rotated(rng, Vec3(1.0, 1.0, 1.0 + 1e-9)));          // nearly triple
    cases.push_back(rotated(rng, Vec3(0.7, 0.7 + 1e-12, 1.9)));         // nearly double
    cases.push_back(Vec3(1.2, 0.9, 1.05).asDiagonal().toDenseMatrix()); // already principal
    cases.push_back(Mat3::Identity());
  }
  test::Worst worst("Jacobi lanes: |A - N L N^T| / |A|");
  for (std::size_t first = 0; first < cases.size(); first += kLanes) {
    LaneSymmetric a;
    for (std::size_t l = 0; l < kLanes; ++l) {
      const Mat3& c = cases[first + l];
      const std::array<double, 6> voigt{c(0, 0), c(1, 1), c(2, 2), c(1, 2), c(0, 2), c(0, 1)};
      for (std::size_t k = 0; k < 6; ++k) {
        a[k][l] = voigt[k];
      }
    }
    std::array<Lanes, 3> values;
    LaneMatrix vectors;
    ASSERT_TRUE(eigen_symmetric_lanes(a, values, vectors));
    for (std::size_t l = 0; l < kLanes; ++l) {
      const Mat3& c = cases[first + l];
      Mat3 N;
      Vec3 lambda;
      for (std::size_t k = 0; k < 3; ++k) {
        lambda(static_cast<int>(k)) = values[k][l];
        for (std::size_t i = 0; i < 3; ++i) {
          N(static_cast<int>(i), static_cast<int>(k)) = vectors[3 * i + k][l];
        }
      }
      const double error = (c - N * lambda.asDiagonal() * N.transpose()).norm() / c.norm();
      worst.add(error);
      EXPECT_LT(error, 1.0e-14) << "case " << first + l;
      EXPECT_LT((N.transpose() * N - Mat3::Identity()).norm(), 1.0e-14) << "case " << first + l;
      // The same roots as the scalar eigen_symmetric, to rounding of |A|.
      Vec3 sorted = lambda;
      std::sort(sorted.data(), sorted.data() + 3);
      const Spectral reference = eigen_symmetric(c);
      EXPECT_LT((sorted - reference.values).norm(), 1.0e-14 * c.norm()) << "case " << first + l;
    }
  }
}

TEST(Lanes, JacobiEigenDecompositionReportsNonConvergence) {
  std::mt19937 rng(14);
  LaneSymmetric a;
  for (std::size_t l = 0; l < kLanes; ++l) {
    const Mat3 c = random_c(rng, 0.6);
    const std::array<double, 6> voigt{c(0, 0), c(1, 1), c(2, 2), c(1, 2), c(0, 2), c(0, 1)};
    for (std::size_t k = 0; k < 6; ++k) {
      a[k][l] = voigt[k];
    }
  }
  std::array<Lanes, 3> values;
  LaneMatrix vectors;
  EXPECT_FALSE(eigen_symmetric_lanes(a, values, vectors, 1)); // one sweep is not enough
  EXPECT_TRUE(eigen_symmetric_lanes(a, values, vectors));
}

/// The Voigt lanes of kLanes tensors.
LaneSymmetric voigt_lanes(const std::array<Mat3, kLanes>& c) {
  LaneSymmetric a;
  for (std::size_t l = 0; l < kLanes; ++l) {
    const std::array<double, 6> voigt{c[l](0, 0), c[l](1, 1), c[l](2, 2),
                                      c[l](1, 2), c[l](0, 2), c[l](0, 1)};
    for (std::size_t k = 0; k < 6; ++k) {
      a[k][l] = voigt[k];
    }
  }
  return a;
}

TEST(Lanes, GroupedJacobiIsEachBatchAloneBitForBit) {
  // Six batches (a group of kLaneGroups and a part group) of different strains, one with a NaN
  // lane that never converges: every other batch comes out as it does alone, to the bit.
  std::mt19937 rng(16);
  const std::array<double, 6> sizes{1.0e-3, 0.6, 0.05, 1.0e-2, 0.3, 0.6};
  std::vector<LaneSymmetric> a(sizes.size());
  for (std::size_t b = 0; b < sizes.size(); ++b) {
    std::array<Mat3, kLanes> c;
    for (Mat3& m : c) {
      m = random_c(rng, sizes[b]);
    }
    a[b] = voigt_lanes(c);
  }
  a[4][3][2] = NAN;
  std::vector<std::array<Lanes, 3>> values(a.size());
  std::vector<LaneMatrix> vectors(a.size());
  std::unique_ptr<bool[]> converged(new bool[a.size()]);
  eigen_symmetric_groups(a, values, vectors, std::span(converged.get(), a.size()));
  for (std::size_t b = 0; b < a.size(); ++b) {
    SCOPED_TRACE(b);
    std::array<Lanes, 3> alone_values;
    LaneMatrix alone_vectors;
    const bool alone = eigen_symmetric_lanes(a[b], alone_values, alone_vectors);
    EXPECT_EQ(converged[b], alone);
    EXPECT_EQ(alone, b != 4);
    if (!alone) {
      continue;
    }
    for (std::size_t l = 0; l < kLanes; ++l) {
      for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(values[b][k][l]),
                  std::bit_cast<std::uint64_t>(alone_values[k][l]));
      }
      for (std::size_t k = 0; k < 9; ++k) {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(vectors[b][k][l]),
                  std::bit_cast<std::uint64_t>(alone_vectors[k][l]));
      }
    }
  }
}

} // namespace
} // namespace dermadyn::tensor

namespace dermadyn::solver {
namespace {

TEST(Lanes, FbGradientOfEightElementsIsTheScalarOneBitForBit) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  std::array<Nodes8, tensor::kLanes> elements;
  LaneNodes x;
  for (std::size_t l = 0; l < tensor::kLanes; ++l) {
    for (std::size_t a = 0; a < 8; ++a) {
      elements[l][a] = tensor::Vec3(0.5 * (kXi[a] + 1), 0.5 * (kEta[a] + 1), 0.5 * (kZeta[a] + 1)) +
                       tensor::Vec3(u(rng), u(rng), u(rng));
      for (std::size_t d = 0; d < 3; ++d) {
        x[a][d][l] = elements[l][a](static_cast<int>(d));
      }
    }
  }
  LaneNodes b;
  tensor::Lanes volume;
  hex8_gradient_lanes(x, b, volume);
  for (std::size_t l = 0; l < tensor::kLanes; ++l) {
    const Hex8Gradient g = hex8_gradient(elements[l]);
    EXPECT_EQ(volume[l], g.volume_mm3);
    for (std::size_t a = 0; a < 8; ++a) {
      for (std::size_t d = 0; d < 3; ++d) {
        EXPECT_EQ(b[a][d][l], g.b[a](static_cast<int>(d)));
      }
    }
  }
}

} // namespace
} // namespace dermadyn::solver

namespace dermadyn::material {
namespace {

/// Eight points of a law driven along random paths (past failure for skin): the packed update
/// against the point law, step by step, with the step factors the solver shares.
void compare_with_point_law(const Material& m, unsigned seed) {
  constexpr std::size_t kLanes = tensor::kLanes;
  const StateLayout& layout = state_layout(m);
  const std::size_t size = layout.size();
  std::vector<double> old_lanes(kLanes * size);
  std::vector<std::vector<double>> old_point(kLanes, layout.initial_state());
  if (const std::size_t at = normal_offset(m); at != kNoNormal) {
    // A different normal per lane, mostly across the z stretching (so it is compressed).
    for (std::size_t l = 0; l < kLanes; ++l) {
      const double angle = 0.4 * static_cast<double>(l);
      const tensor::Vec3 n =
          tensor::Vec3(std::cos(angle), std::sin(angle), 0.3 * std::sin(3.0 * angle)).normalized();
      std::copy_n(n.data(), 3, old_point[l].begin() + static_cast<std::ptrdiff_t>(at));
    }
  }
  for (std::size_t l = 0; l < kLanes; ++l) {
    lane_state_set(old_lanes.data(), l, old_point[l]);
  }
  std::vector<double> new_lanes(old_lanes.size());
  std::vector<double> new_point(size);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::array<tensor::Mat3, kLanes> rate;
  std::array<tensor::Mat3, kLanes> F;
  for (std::size_t l = 0; l < kLanes; ++l) {
    F[l] = tensor::Mat3::Identity();
    for (int k = 0; k < 9; ++k) {
      rate[l](k / 3, k % 3) = 0.3 * u(rng);
    }
    rate[l](2, 2) = 0.6 + 0.2 * u(rng); // stretched along z, towards failure
  }
  const auto* skin = std::get_if<QlvOgdenDamage>(&m);
  const double dt = 2.0e-3;
  const StepFactors factors = step_factors(m, dt);
  test::Worst worst(std::string("packed law vs point law: |sigma| error / |sigma|, ") + name(m));
  bool any_failed = false;
  for (int step = 0; step < 400; ++step) {
    tensor::LaneMatrix lane_F;
    for (std::size_t l = 0; l < kLanes; ++l) {
      F[l] += dt * rate[l] * F[l]; // constant velocity gradient
      for (std::size_t k = 0; k < 9; ++k) {
        lane_F[k][l] = F[l](static_cast<int>(k / 3), static_cast<int>(k % 3));
      }
    }
    LaneResponse r;
    ASSERT_TRUE(update_lanes(m, factors.prony, lane_F, old_lanes.data(), new_lanes.data(), r))
        << "step " << step;
    for (std::size_t l = 0; l < kLanes; ++l) {
      const Response p = update(m, F[l], factors, old_point[l], new_point);
      const tensor::Mat3& s = p.cauchy_MPa;
      const std::array<double, 6> voigt{s(0, 0), s(1, 1), s(2, 2), s(1, 2), s(0, 2), s(0, 1)};
      const double scale = std::max(s.norm(), 1.0e-6);
      for (std::size_t k = 0; k < 6; ++k) {
        const double error = std::abs(r.cauchy_MPa[k][l] - voigt[k]) / scale;
        worst.add(error);
        ASSERT_LT(error, 1.0e-11) << "step " << step << " lane " << l << " component " << k;
      }
      EXPECT_NEAR(r.wave_speed_mm_per_ms[l], p.wave_speed_mm_per_ms,
                  1.0e-12 * p.wave_speed_mm_per_ms);
      EXPECT_NEAR(r.hourglass_wave_speed_mm_per_ms[l], p.hourglass_wave_speed_mm_per_ms,
                  1.0e-12 * p.wave_speed_mm_per_ms);
      EXPECT_NEAR(r.damage[l], p.damage, 1.0e-12);
      EXPECT_NEAR(r.max_stretch[l], p.max_stretch, 1.0e-13);
      // Failure is decided on stretches equal to rounding: a lane may cross a step apart.
      if (skin == nullptr ||
          std::abs(p.max_stretch - skin->damage_law().parameters().failure_stretch) > 1.0e-12) {
        EXPECT_EQ(r.failed[l], p.failed) << "step " << step << " lane " << l;
      }
      any_failed = any_failed || p.failed;
      for (std::size_t k = 0; k < size; ++k) {
        ASSERT_NEAR(new_lanes[lane_state_index(k, l)], new_point[k],
                    1.0e-11 * std::max(1.0, std::abs(new_point[k])))
            << "state " << k << " lane " << l;
      }
      old_point[l] = new_point;
    }
    std::swap(old_lanes, new_lanes);
  }
  EXPECT_EQ(any_failed, skin != nullptr) << "the skin paths reach the failure stretch";
}

TEST(Lanes, PackedSkinLawFollowsThePointLaw) {
  for (const char* set : {"skin-average", "skin-upper", "skin-lower", "skin-average-c",
                          "skin-average-ti", "skin-upper-ti", "skin-lower-ti"}) {
    SCOPED_TRACE(set);
    compare_with_point_law(builtin(set), 21);
  }
  compare_with_point_law(Material(test::skin("skin-average", test::kElastic)), 22);
  compare_with_point_law(Material(test::skin("skin-average", test::kViscoelastic)), 23);
}

TEST(Lanes, PackedSubTissueLawFollowsThePointLaw) {
  // Adipose and muscle (decoupled volumetric form, muscle at nu = 0.49999), and the Hill form.
  for (const char* set : {"adipose", "muscle"}) {
    SCOPED_TRACE(set);
    compare_with_point_law(builtin(set), 24);
  }
  // The Hill form at nu = 0.45: at adipose's 0.4999 its J^(-m a) leaves the packed exp's range
  // (m a = 12,500) for a 6 % volume change, and those points go to the point law.
  OgdenPronyParameters hill = std::get<OgdenProny>(builtin("adipose")).parameters();
  hill.volumetric = Volumetric::hill;
  hill.ogden.poisson_ratio = 0.45;
  compare_with_point_law(Material(OgdenProny(hill)), 25);
}

/// An interleaved group of kLanes initial states of the skin law `law`.
std::vector<double> initial_lanes(const QlvOgdenDamage& law) {
  std::vector<double> lanes(tensor::kLanes * law.state_layout().size());
  for (std::size_t l = 0; l < tensor::kLanes; ++l) {
    lane_state_set(lanes.data(), l, law.state_layout().initial_state());
  }
  return lanes;
}

TEST(Lanes, GroupedKinematicsGiveTheSameLawBitForBit) {
  // The skin law from lane_kinematics of five batches at once against update_lanes from F, one
  // batch at a time; one batch inverted is refused without touching the others.
  const Material skin = builtin("skin-average");
  const std::vector<double> old_lanes = initial_lanes(std::get<QlvOgdenDamage>(skin));
  std::mt19937 rng(26);
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  std::vector<tensor::LaneMatrix> F(5);
  for (tensor::LaneMatrix& f : F) {
    for (std::size_t k = 0; k < 9; ++k) {
      for (std::size_t l = 0; l < tensor::kLanes; ++l) {
        f[k][l] = (k % 4 == 0 ? 1.0 : 0.0) + u(rng);
      }
    }
  }
  F[2][8][5] = -2.0; // det F < 0 in batch 2, lane 5
  std::vector<LaneKinematics> k(F.size());
  std::unique_ptr<bool[]> valid(new bool[F.size()]);
  lane_kinematics(F, k, std::span(valid.get(), F.size()));
  const StepFactors factors = step_factors(skin, 1.0e-3);
  for (std::size_t b = 0; b < F.size(); ++b) {
    SCOPED_TRACE(b);
    std::vector<double> grouped_state(old_lanes.size());
    std::vector<double> alone_state(old_lanes.size());
    LaneResponse grouped;
    LaneResponse alone;
    const bool alone_ok =
        update_lanes(skin, factors.prony, F[b], old_lanes.data(), alone_state.data(), alone);
    EXPECT_EQ(valid[b], b != 2);
    EXPECT_EQ(alone_ok, b != 2);
    if (!valid[b]) {
      continue;
    }
    ASSERT_TRUE(
        update_lanes(skin, factors.prony, k[b], old_lanes.data(), grouped_state.data(), grouped));
    for (std::size_t v = 0; v < 6; ++v) {
      for (std::size_t l = 0; l < tensor::kLanes; ++l) {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(grouped.cauchy_MPa[v][l]),
                  std::bit_cast<std::uint64_t>(alone.cauchy_MPa[v][l]));
      }
    }
    EXPECT_EQ(grouped_state, alone_state);
  }
}

TEST(Lanes, PackedSkinLawHandsAnInvertedPointBack) {
  const Material skin = builtin("skin-average");
  const std::vector<double> old_lanes = initial_lanes(std::get<QlvOgdenDamage>(skin));
  std::vector<double> new_lanes(old_lanes.size());
  tensor::LaneMatrix F{};
  for (std::size_t l = 0; l < tensor::kLanes; ++l) {
    F[0][l] = F[4][l] = F[8][l] = 1.0;
  }
  F[8][5] = -0.1; // det F < 0 in lane 5
  const StepFactors factors = step_factors(skin, 1.0e-3);
  LaneResponse r;
  EXPECT_FALSE(update_lanes(skin, factors.prony, F, old_lanes.data(), new_lanes.data(), r));
}

} // namespace
} // namespace dermadyn::material
