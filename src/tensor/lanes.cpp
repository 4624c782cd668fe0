#include "tensor/lanes.hpp"

#include <cmath>

namespace dermadyn::tensor {
namespace {

/// One Jacobi rotation in the (p, q) plane of every lane: zeroes a_pq, with r the third axis.
/// t = tan(theta) from cot(2 theta) = (a_qq - a_pp) / (2 a_pq), the smaller root (|theta| <=
/// pi/4), written as 2 a_pq sgn(d) / (|d| + sqrt(d^2 + 4 a_pq^2)) so that a_pq = 0 gives t = 0
/// without a branch on it.
template <int P, int Q>
void rotate(std::array<Lanes, 3>& diagonal, std::array<Lanes, 3>& off, LaneMatrix& v) {
  constexpr int R = 3 - P - Q;
  // off[k] is the entry between the two axes other than k.
  Lanes& pq = off[R];
  Lanes& qr = off[P];
  Lanes& pr = off[Q];
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    const double apq = pq[l];
    const double d = diagonal[Q][l] - diagonal[P][l];
    const double denominator = std::abs(d) + std::sqrt(d * d + 4.0 * apq * apq);
    const double t = denominator > 0.0 ? (d < 0.0 ? -2.0 : 2.0) * apq / denominator : 0.0;
    const double c = 1.0 / std::sqrt(1.0 + t * t);
    const double s = t * c;
    diagonal[P][l] -= t * apq;
    diagonal[Q][l] += t * apq;
    pq[l] = 0.0;
    const double arp = pr[l];
    const double arq = qr[l];
    pr[l] = c * arp - s * arq;
    qr[l] = s * arp + c * arq;
#pragma GCC unroll 24
    for (int i = 0; i < 3; ++i) {
      const double vp = v[static_cast<std::size_t>(3 * i + P)][l];
      const double vq = v[static_cast<std::size_t>(3 * i + Q)][l];
      v[static_cast<std::size_t>(3 * i + P)][l] = c * vp - s * vq;
      v[static_cast<std::size_t>(3 * i + Q)][l] = s * vp + c * vq;
    }
  }
}

} // namespace

bool eigen_symmetric_lanes(const LaneSymmetric& a, std::array<Lanes, 3>& values,
                           LaneMatrix& vectors, int max_sweeps) {
  // Diagonal of the shifted tensor and off-diagonal entries: off[k] couples the two axes
  // other than k (a12, a02, a01), which is the Voigt order.
  std::array<Lanes, 3> diagonal;
  std::array<Lanes, 3> off;
  Lanes shift;
  Lanes tolerance;
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    shift[l] = (a[0][l] + a[1][l] + a[2][l]) / 3.0;
    double norm = 0.0;
#pragma GCC unroll 24
    for (std::size_t k = 0; k < 3; ++k) {
      diagonal[k][l] = a[k][l] - shift[l];
      off[k][l] = a[3 + k][l];
      norm += diagonal[k][l] * diagonal[k][l] + 2.0 * off[k][l] * off[k][l];
    }
    // 1e-15 of the deviatoric norm, and never below rounding of the tensor itself.
    tolerance[l] = 1.0e-30 * norm + 1.0e-34 * shift[l] * shift[l];
#pragma GCC unroll 24
    for (std::size_t k = 0; k < 9; ++k) {
      vectors[k][l] = k % 4 == 0 ? 1.0 : 0.0;
    }
  }
  bool converged = false;
  for (int sweep = 0; sweep < max_sweeps && !converged; ++sweep) {
    rotate<0, 1>(diagonal, off, vectors);
    rotate<0, 2>(diagonal, off, vectors);
    rotate<1, 2>(diagonal, off, vectors);
    int unconverged = 0;
#pragma GCC ivdep
    for (std::size_t l = 0; l < kLanes; ++l) {
      const double rest = off[0][l] * off[0][l] + off[1][l] * off[1][l] + off[2][l] * off[2][l];
      unconverged += rest <= tolerance[l] ? 0 : 1;
    }
    converged = unconverged == 0;
  }
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
#pragma GCC unroll 24
    for (std::size_t k = 0; k < 3; ++k) {
      values[k][l] = diagonal[k][l] + shift[l];
    }
  }
  return converged;
}

} // namespace dermadyn::tensor
