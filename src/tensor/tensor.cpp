#include "tensor/tensor.hpp"

#include <Eigen/Jacobi>
#include <algorithm>
#include <array>
#include <cmath>

namespace dermadyn::tensor {
namespace {

double largest_off_diagonal(const Mat3& a) {
  return std::max({std::abs(a(0, 1)), std::abs(a(0, 2)), std::abs(a(1, 2))});
}

/// Cyclic Jacobi sweeps on `a` (symmetric), accumulating the rotations into `v`, until the
/// off-diagonal terms are below round-off of the diagonal. Converges quadratically; from the
/// closed-form start one sweep is usually enough.
void jacobi_refine(Mat3& a, Mat3& v) {
  constexpr int kMaxSweeps = 8;
  constexpr std::array<std::array<int, 2>, 3> kPairs{{{0, 1}, {0, 2}, {1, 2}}};
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    const double scale = a.diagonal().cwiseAbs().maxCoeff();
    if (largest_off_diagonal(a) <= 1.0e-17 * scale) {
      return;
    }
    for (const auto& [p, q] : kPairs) {
      if (a(p, q) == 0.0) {
        continue;
      }
      Eigen::JacobiRotation<double> j;
      j.makeJacobi(a, p, q);
      a.applyOnTheLeft(p, q, j.adjoint());
      a.applyOnTheRight(p, q, j);
      v.applyOnTheRight(p, q, j);
    }
  }
}

} // namespace

Spectral eigen_symmetric(const Mat3& a) {
  Mat3 d;
  Mat3 v;
  if (largest_off_diagonal(a) == 0.0) {
    d = a; // already principal (uniaxial and biaxial paths, the reference state)
    v.setIdentity();
  } else {
    Eigen::SelfAdjointEigenSolver<Mat3> solver;
    solver.computeDirect(a);
    v = solver.eigenvectors();
    // The closed-form vectors can be ~1e-9 from orthonormal near repeated roots: rebuild an
    // orthonormal basis from them (Gram-Schmidt, third by the cross product) before refining.
    v.col(0).normalize();
    v.col(1) = (v.col(1) - v.col(0).dot(v.col(1)) * v.col(0)).normalized();
    v.col(2) = v.col(0).cross(v.col(1));
    d = v.transpose() * a * v;
    jacobi_refine(d, v);
  }
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int i, int j) { return d(i, i) < d(j, j); });
  Spectral s;
  for (int k = 0; k < 3; ++k) {
    s.values(k) = d(order[k], order[k]);
    s.vectors.col(k) = v.col(order[k]);
  }
  return s;
}

Mat3 from_principal(const Vec3& values, const Mat3& vectors) {
  return vectors * values.asDiagonal() * vectors.transpose();
}

void to_voigt(const Mat3& a, std::span<double, kVoigtSize> out) {
  out[0] = a(0, 0);
  out[1] = a(1, 1);
  out[2] = a(2, 2);
  out[3] = 0.5 * (a(1, 2) + a(2, 1));
  out[4] = 0.5 * (a(0, 2) + a(2, 0));
  out[5] = 0.5 * (a(0, 1) + a(1, 0));
}

Mat3 from_voigt(std::span<const double, kVoigtSize> v) {
  Mat3 a;
  a << v[0], v[5], v[4], v[5], v[1], v[3], v[4], v[3], v[2];
  return a;
}

Mat3 rotation(const Vec3& axis, double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
}

} // namespace dermadyn::tensor
