// Symmetric eigen-decomposition: accuracy at distinct, repeated and nearly repeated roots.
#include "tensor/tensor.hpp"

#include <gtest/gtest.h>
#include <random>

namespace dermadyn::tensor {
namespace {

/// Relative reconstruction error ||V diag(l) V^T - A|| / ||A|| and orthonormality of V.
void expect_exact(const Mat3& a, double tol = 4.0e-15) {
  const Spectral s = eigen_symmetric(a);
  const double scale = std::max(1.0, a.norm());
  EXPECT_LE((from_principal(s.values, s.vectors) - a).norm() / scale, tol);
  EXPECT_LE((s.vectors.transpose() * s.vectors - Mat3::Identity()).norm(), tol);
  EXPECT_LE(s.values(0), s.values(1));
  EXPECT_LE(s.values(1), s.values(2));
}

Mat3 rotated(const Vec3& values, const Mat3& q) {
  return q * values.asDiagonal() * q.transpose();
}

TEST(EigenSymmetric, IdentityGivesIdentityBasis) {
  const Spectral s = eigen_symmetric(Mat3::Identity());
  EXPECT_EQ(s.values, Vec3(1.0, 1.0, 1.0));
  EXPECT_EQ(s.vectors, Mat3::Identity());
}

TEST(EigenSymmetric, DiagonalIsSortedExactly) {
  const Spectral s = eigen_symmetric(Vec3(2.0, 0.5, 1.0).asDiagonal());
  EXPECT_EQ(s.values, Vec3(0.5, 1.0, 2.0));
  EXPECT_EQ(s.vectors.col(0), Vec3(0.0, 1.0, 0.0));
}

TEST(EigenSymmetric, RandomTensorsToRoundOff) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    Mat3 m;
    for (int k = 0; k < 9; ++k) {
      m(k / 3, k % 3) = u(rng);
    }
    expect_exact(0.5 * (m + m.transpose()));
  }
}

TEST(EigenSymmetric, RepeatedAndNearlyRepeatedRoots) {
  const Mat3 q = rotation(Vec3(1.0, 2.0, 3.0), 0.7);
  for (const double gap : {0.0, 1.0e-14, 1.0e-12, 1.0e-9, 1.0e-6, 1.0e-3}) {
    expect_exact(rotated(Vec3(1.44, 1.44 + gap, 0.81), q));
    expect_exact(rotated(Vec3(0.81, 1.44, 1.44 + gap), q));
    expect_exact(rotated(Vec3(1.21, 1.21 + gap, 1.21 - gap), q));
  }
}

TEST(EigenSymmetric, RecoversKnownValuesOfRotatedTensor) {
  const Mat3 q = rotation(Vec3(0.3, -1.0, 0.2), 1.1);
  const Spectral s = eigen_symmetric(rotated(Vec3(2.25, 0.64, 1.0), q));
  EXPECT_NEAR(s.values(0), 0.64, 1.0e-15);
  EXPECT_NEAR(s.values(1), 1.0, 1.0e-15);
  EXPECT_NEAR(s.values(2), 2.25, 4.0e-15);
  EXPECT_NEAR(std::abs(s.vectors.col(2).dot(q.col(0))), 1.0, 1.0e-14);
}

TEST(Voigt, PrincipalToVoigtEqualsTheSpectralSum) {
  const Mat3 q = rotation(Vec3(0.3, -1.0, 0.2), 1.1);
  const Vec3 values(0.5, -2.0, 3.0);
  std::array<double, 6> direct{};
  std::array<double, 6> reference{};
  principal_to_voigt(values, q, direct);
  to_voigt(from_principal(values, q), reference);
  for (std::size_t c = 0; c < 6; ++c) {
    EXPECT_NEAR(direct[c], reference[c], 1e-15);
  }
}

TEST(Voigt, RoundTrip) {
  Mat3 a;
  a << 1, 6, 5, 6, 2, 4, 5, 4, 3;
  std::array<double, 6> v{};
  to_voigt(a, v);
  EXPECT_EQ(v, (std::array<double, 6>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(from_voigt(v), a);
}

} // namespace
} // namespace dermadyn::tensor
