#include "tensor/tensor.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace dermadyn::tensor {
namespace {

/// Unit eigenvector of symmetric `b` for eigenvalue `mu`: the longest cross product of two
/// rows of (b - mu I), all of which are orthogonal to the eigenvector.
Vec3 kernel_vector(const Mat3& b, double mu) {
  const Vec3 r0(b(0, 0) - mu, b(0, 1), b(0, 2));
  const Vec3 r1(b(0, 1), b(1, 1) - mu, b(1, 2));
  const Vec3 r2(b(0, 2), b(1, 2), b(2, 2) - mu);
  const Vec3 c01 = r0.cross(r1);
  const Vec3 c02 = r0.cross(r2);
  const Vec3 c12 = r1.cross(r2);
  const double n01 = c01.squaredNorm();
  const double n02 = c02.squaredNorm();
  const double n12 = c12.squaredNorm();
  if (n01 >= n02 && n01 >= n12) {
    return c01 / std::sqrt(n01);
  }
  return n02 >= n12 ? Vec3(c02 / std::sqrt(n02)) : Vec3(c12 / std::sqrt(n12));
}

/// A unit vector orthogonal to unit `v`.
Vec3 orthogonal_unit(const Vec3& v) {
  Eigen::Index k = 0;
  v.cwiseAbs().minCoeff(&k);
  return v.cross(Vec3::Unit(k)).normalized();
}

} // namespace

Spectral eigen_symmetric(const Mat3& a) {
  // Smith (1961) trigonometric roots of the shifted tensor b = a - q I, then:
  //  1. the root farthest from the middle one is well separated: its vector is the kernel of
  //     (b - mu I) by cross products of rows;
  //  2. the other two live in the orthogonal plane, where a 2x2 symmetric problem is solved
  //     exactly by one Jacobi rotation, accurate even for equal or nearly equal roots.
  // Accuracy is relative to the deviatoric part, so F = I + tiny strain keeps its digits.
  Spectral s;
  const double off = a(0, 1) * a(0, 1) + a(0, 2) * a(0, 2) + a(1, 2) * a(1, 2);
  if (off == 0.0) { // already principal (F = I, principal-axis paths): exact, sorted
    std::array<int, 3> i{0, 1, 2};
    std::sort(i.begin(), i.end(), [&](int x, int y) { return a(x, x) < a(y, y); });
    s.vectors.setZero();
    for (int k = 0; k < 3; ++k) {
      s.values(k) = a(i[static_cast<std::size_t>(k)], i[static_cast<std::size_t>(k)]);
      s.vectors(i[static_cast<std::size_t>(k)], k) = 1.0;
    }
    return s;
  }
  const double q = a.trace() / 3.0;
  Mat3 b = a;
  b.diagonal().array() -= q;
  const double p2 = b(0, 0) * b(0, 0) + b(1, 1) * b(1, 1) + b(2, 2) * b(2, 2) + 2.0 * off;
  const double p = std::sqrt(p2 / 6.0);
  const double r = std::clamp(b.determinant() / (2.0 * p * p * p), -1.0, 1.0);
  const double phi = std::acos(r) / 3.0;
  // Roots of b, high >= mid >= low; cos(phi + 2 pi/3) = -cos(phi)/2 - sin(phi) sqrt(3)/2.
  const double cos_phi = std::cos(phi);
  const double sin_phi = std::sin(phi);
  const double high = 2.0 * p * cos_phi;
  const double low = -p * (cos_phi + std::sqrt(3.0) * sin_phi);
  const double mid = -high - low;
  // Well separated roots (both gaps above p / 8): the kernels of (b - high I) and (b - low I)
  // are accurate to ~8 eps, and the middle vector is their cross product.
  if (std::min(high - mid, mid - low) > 0.125 * p) {
    const Vec3 v_low = kernel_vector(b, low);
    Vec3 v_high = kernel_vector(b, high);
    v_high = (v_high - v_high.dot(v_low) * v_low).normalized();
    s.values = Vec3(low + q, mid + q, high + q);
    s.vectors.col(0) = v_low;
    s.vectors.col(1) = v_high.cross(v_low);
    s.vectors.col(2) = v_high;
    return s;
  }
  const bool high_is_apart = high - mid >= mid - low;
  const double apart = high_is_apart ? high : low;

  const Vec3 v = kernel_vector(b, apart);
  const Vec3 u = orthogonal_unit(v);
  const Vec3 w = v.cross(u);
  // 2x2 problem [[uBu, uBw], [uBw, wBw]] in the plane (u, w).
  const Vec3 bu = b * u;
  const Vec3 bw = b * w;
  const double duu = u.dot(bu);
  const double dww = w.dot(bw);
  const double duw = u.dot(bw);
  double c = 1.0;
  double t = 0.0;
  if (duw != 0.0) {
    const double tau = (dww - duu) / (2.0 * duw);
    t = (tau >= 0.0 ? 1.0 : -1.0) / (std::abs(tau) + std::sqrt(1.0 + tau * tau));
    c = 1.0 / std::sqrt(1.0 + t * t);
  }
  const double sn = t * c;
  const Vec3 e1 = c * u - sn * w;
  const Vec3 e2 = sn * u + c * w;
  const double l1 = duu - t * duw;
  const double l2 = dww + t * duw;
  const double la = v.dot(b * v); // Rayleigh quotient: the separated root to round-off

  // Ascending order by a three-element sorting network on indices.
  const std::array<double, 3> root{la, l1, l2};
  const std::array<const Vec3*, 3> vec{&v, &e1, &e2};
  std::array<int, 3> i{0, 1, 2};
  const auto order = [&](int x, int y) {
    if (root[static_cast<std::size_t>(i[static_cast<std::size_t>(y)])] <
        root[static_cast<std::size_t>(i[static_cast<std::size_t>(x)])]) {
      std::swap(i[static_cast<std::size_t>(x)], i[static_cast<std::size_t>(y)]);
    }
  };
  order(0, 1);
  order(1, 2);
  order(0, 1);
  for (int k = 0; k < 3; ++k) {
    const auto at = static_cast<std::size_t>(i[static_cast<std::size_t>(k)]);
    s.values(k) = root[at] + q;
    s.vectors.col(k) = *vec[at];
  }
  return s;
}

Mat3 from_principal(const Vec3& values, const Mat3& vectors) {
  return vectors * values.asDiagonal() * vectors.transpose();
}

void principal_to_voigt(const Vec3& values, const Mat3& vectors,
                        std::span<double, kVoigtSize> out) {
  constexpr std::array<std::array<int, 2>, kVoigtSize> kIndex{
      {{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}}};
  for (int c = 0; c < kVoigtSize; ++c) {
    const auto [i, j] = kIndex[static_cast<std::size_t>(c)];
    out[static_cast<std::size_t>(c)] = values(0) * vectors(i, 0) * vectors(j, 0) +
                                       values(1) * vectors(i, 1) * vectors(j, 1) +
                                       values(2) * vectors(i, 2) * vectors(j, 2);
  }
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
