#pragma once
/// @file lanes.hpp
/// Kernels that process kLanes independent points at once, one array entry per point
/// ("lane"), written as plain loops over the lanes that the compiler turns into packed
/// (SIMD) instructions. Every operation is an IEEE add, multiply, divide or square root with
/// no reordering, so the results are the same bits with or without SIMD and on every thread
/// count; they are not all the same bits as the scalar kernels (fast_math.hpp,
/// eigen_symmetric), which branch per point, but agree with them to rounding
/// (tests/lanes_test.cpp). Lambdas inside a lane loop capture the lane index by value.

#include "tensor/fast_math.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>

namespace dermadyn::tensor {

/// Points per packed batch: eight doubles fill one AVX-512 register or two AVX2 ones.
inline constexpr std::size_t kLanes = 8;
/// A batch's eight doubles on one 64-byte cache line: a packed load or store never splits
/// across two lines, wherever the compiler puts the batch (a stack frame a few bytes over made
/// hex8_gradient_lanes 60 % slower, its stores split).
struct alignas(64) Lanes : std::array<double, kLanes> {};

/// e^x for -700 < x < 700 (the caller checks the range), without a table so that a packed
/// loop needs no gather: x = k ln2 + r with |r| <= ln2/2 (fdlibm's split of ln 2, k ln2_hi
/// exact), e^r by its Taylor polynomial of degree 13 (remainder below 5e-18), times 2^k built
/// from k's bits. Within 2 ulp of the correctly rounded value (tests/lanes_test.cpp).
[[gnu::always_inline]] inline double exp_in_range(double x) {
  constexpr double kInverseLn2 = 1.4426950408889634;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  constexpr double kShifter = 0x1.8p52; // adding and removing it rounds to an integer
  const double shifted = x * kInverseLn2 + kShifter;
  const double kd = shifted - kShifter;
  const double r = (x - kd * kLn2Hi) - kd * kLn2Lo;
  double p = 1.0 / 6227020800.0; // 1/13!
  constexpr std::array<double, 13> kInverseFactorial{1.0 / 479001600.0,
                                                     1.0 / 39916800.0,
                                                     1.0 / 3628800.0,
                                                     1.0 / 362880.0,
                                                     1.0 / 40320.0,
                                                     1.0 / 5040.0,
                                                     1.0 / 720.0,
                                                     1.0 / 120.0,
                                                     1.0 / 24.0,
                                                     1.0 / 6.0,
                                                     0.5,
                                                     1.0,
                                                     1.0};
  for (const double c : kInverseFactorial) {
    p = p * r + c;
  }
  // The low bits of `shifted` hold k; (k + 1023) << 52 is 2^k.
  const std::uint64_t k_bits =
      std::bit_cast<std::uint64_t>(shifted) - std::bit_cast<std::uint64_t>(kShifter) + 1023u;
  return p * std::bit_cast<double>(k_bits << 52);
}

/// fast_log without its special-value branches, the same bits for normal positive finite x
/// (2.2e-308 <= x < inf; the caller checks).
[[gnu::always_inline]] inline double log_in_range(double x) {
  return detail::log_of_normal(std::bit_cast<std::uint64_t>(x), 0);
}

/// The largest of three (no initializer list, which a packed loop cannot hold).
[[gnu::always_inline]] inline double max3(double a, double b, double c) {
  return std::max(a, std::max(b, c));
}

/// Symmetric 3x3 tensors of kLanes points: a00, a11, a22, a12, a02, a01 (Voigt order).
using LaneSymmetric = std::array<Lanes, 6>;
/// 3x3 matrices of kLanes points, row major: m[3 i + j] = M(i, j).
using LaneMatrix = std::array<Lanes, 9>;

/// Eigen-decomposition of kLanes symmetric tensors by cyclic Jacobi rotations (Golub & Van
/// Loan 2013, section 8.5), applied to the shifted tensor a - (tr a / 3) I so that the accuracy
/// is relative to the deviatoric part. Sweeps of the three rotations run until every lane's
/// off-diagonal part is below 1e-15 of its norm (three to four sweeps for strains), at most
/// `max_sweeps`. `values[k]` and the columns of `vectors` (vectors[3 i + k] = component i of
/// vector k) come unsorted. Returns false if a lane did not converge (the caller falls back to
/// eigen_symmetric).
bool eigen_symmetric_lanes(const LaneSymmetric& a, std::array<Lanes, 3>& values,
                           LaneMatrix& vectors, int max_sweeps = 8);

/// The most batches eigen_symmetric_groups takes at once: four chains of rotations hide the
/// latency of each one's square roots and divisions (about twice the points per second of one
/// batch at a time, bench `BM_JacobiLaneGroups`).
inline constexpr std::size_t kLaneGroups = 4;

/// eigen_symmetric_lanes of a.size() batches, kLaneGroups at a time with their rotations
/// interleaved (values, vectors and converged of the same size as a): batch b's values, vectors and
/// converged[b] are the same bits as a call of eigen_symmetric_lanes on it alone (each batch stops
/// sweeping when its own lanes converge).
void eigen_symmetric_groups(std::span<const LaneSymmetric> a,
                            std::span<std::array<Lanes, 3>> values, std::span<LaneMatrix> vectors,
                            std::span<bool> converged, int max_sweeps = 8);

} // namespace dermadyn::tensor
