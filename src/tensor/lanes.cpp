#include "tensor/lanes.hpp"

#include <algorithm>
#include <cmath>

namespace dermadyn::tensor {
namespace {

/// One Jacobi rotation in the (p, q) plane of every lane: zeroes a_pq, with r the third axis.
/// t = tan(theta) from cot(2 theta) = (a_qq - a_pp) / (2 a_pq), the smaller root (|theta| <=
/// pi/4), written as 2 a_pq sgn(d) / (|d| + sqrt(d^2 + 4 a_pq^2)) so that a_pq = 0 gives t = 0
/// without a branch on it.
template <int P, int Q>
[[gnu::always_inline]] inline void rotate(std::array<Lanes, 3>& diagonal, std::array<Lanes, 3>& off,
                                          LaneMatrix& v) {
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

/// One batch's Jacobi iteration: the shifted diagonal, the off-diagonal entries (off[k]
/// couples the two axes other than k: a12, a02, a01, the Voigt order), the shift and the
/// convergence bound.
struct JacobiBatch {
  std::array<Lanes, 3> diagonal;
  std::array<Lanes, 3> off;
  Lanes shift;
  Lanes tolerance;
};

[[gnu::always_inline]] inline void start_jacobi(const LaneSymmetric& a, JacobiBatch& j,
                                                LaneMatrix& vectors) {
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    j.shift[l] = (a[0][l] + a[1][l] + a[2][l]) / 3.0;
    double norm = 0.0;
#pragma GCC unroll 24
    for (std::size_t k = 0; k < 3; ++k) {
      j.diagonal[k][l] = a[k][l] - j.shift[l];
      j.off[k][l] = a[3 + k][l];
      norm += j.diagonal[k][l] * j.diagonal[k][l] + 2.0 * j.off[k][l] * j.off[k][l];
    }
    // 1e-15 of the deviatoric norm, and never below rounding of the tensor itself.
    j.tolerance[l] = 1.0e-30 * norm + 1.0e-34 * j.shift[l] * j.shift[l];
#pragma GCC unroll 24
    for (std::size_t k = 0; k < 9; ++k) {
      vectors[k][l] = k % 4 == 0 ? 1.0 : 0.0;
    }
  }
}

[[gnu::always_inline]] inline bool jacobi_converged(const JacobiBatch& j) {
  int unconverged = 0;
#pragma GCC ivdep
  for (std::size_t l = 0; l < kLanes; ++l) {
    const double rest =
        j.off[0][l] * j.off[0][l] + j.off[1][l] * j.off[1][l] + j.off[2][l] * j.off[2][l];
    unconverged += rest <= j.tolerance[l] ? 0 : 1;
  }
  return unconverged == 0;
}

/// The (P, Q) rotation of each of N batches not yet converged, one after the other.
template <int P, int Q, std::size_t N>
[[gnu::always_inline]] inline void rotate_open(std::array<JacobiBatch, N>& j,
                                               std::span<LaneMatrix> vectors,
                                               const std::array<bool, N>& done) {
#pragma GCC unroll 4
  for (std::size_t b = 0; b < N; ++b) {
    if (!done[b]) {
      rotate<P, Q>(j[b].diagonal, j[b].off, vectors[b]);
    }
  }
}

/// eigen_symmetric_groups of N <= kLaneGroups batches.
template <std::size_t N>
void jacobi_group(std::span<const LaneSymmetric> a, std::span<std::array<Lanes, 3>> values,
                  std::span<LaneMatrix> vectors, std::span<bool> converged, int max_sweeps) {
  std::array<JacobiBatch, N> j;
  std::array<bool, N> done{};
#pragma GCC unroll 4
  for (std::size_t b = 0; b < N; ++b) {
    start_jacobi(a[b], j[b], vectors[b]);
  }
  // Each rotation of every open batch in turn: the batches' chains are independent, so the
  // core overlaps them; a batch that converged sweeps no more, as it would alone.
  std::size_t open = N;
  for (int sweep = 0; sweep < max_sweeps && open > 0; ++sweep) {
    rotate_open<0, 1, N>(j, vectors, done);
    rotate_open<0, 2, N>(j, vectors, done);
    rotate_open<1, 2, N>(j, vectors, done);
#pragma GCC unroll 4
    for (std::size_t b = 0; b < N; ++b) {
      if (!done[b] && jacobi_converged(j[b])) {
        done[b] = true;
        --open;
      }
    }
  }
#pragma GCC unroll 4
  for (std::size_t b = 0; b < N; ++b) {
    converged[b] = done[b];
#pragma GCC ivdep
    for (std::size_t l = 0; l < kLanes; ++l) {
#pragma GCC unroll 24
      for (std::size_t k = 0; k < 3; ++k) {
        values[b][k][l] = j[b].diagonal[k][l] + j[b].shift[l];
      }
    }
  }
}

} // namespace

bool eigen_symmetric_lanes(const LaneSymmetric& a, std::array<Lanes, 3>& values,
                           LaneMatrix& vectors, int max_sweeps) {
  std::array<bool, 1> converged{};
  eigen_symmetric_groups(std::span(&a, 1), std::span(&values, 1), std::span(&vectors, 1), converged,
                         max_sweeps);
  return converged[0];
}

void eigen_symmetric_groups(std::span<const LaneSymmetric> a,
                            std::span<std::array<Lanes, 3>> values, std::span<LaneMatrix> vectors,
                            std::span<bool> converged, int max_sweeps) {
  if (a.size() > kLaneGroups) { // more than the registers hide: in groups of kLaneGroups
    for (std::size_t first = 0; first < a.size(); first += kLaneGroups) {
      const std::size_t n = std::min(kLaneGroups, a.size() - first);
      eigen_symmetric_groups(a.subspan(first, n), values.subspan(first, n),
                             vectors.subspan(first, n), converged.subspan(first, n), max_sweeps);
    }
    return;
  }
  switch (a.size()) { // the group's size known to the compiler: its loops unrolled
  case 1:
    jacobi_group<1>(a, values, vectors, converged, max_sweeps);
    break;
  case 2:
    jacobi_group<2>(a, values, vectors, converged, max_sweeps);
    break;
  case 3:
    jacobi_group<3>(a, values, vectors, converged, max_sweeps);
    break;
  case 4:
    jacobi_group<4>(a, values, vectors, converged, max_sweeps);
    break;
  default:
    break;
  }
}

} // namespace dermadyn::tensor
