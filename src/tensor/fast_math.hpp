#pragma once
/// @file fast_math.hpp
/// Inline exp and log for the per-point law kernels, within 2 ulp of the correctly rounded
/// result (tests/fast_math_test.cpp), branch-light and free of errno handling so that the
/// compiler can inline and schedule them. glibc's exp/log cost about 65 instructions per call
/// through the errno wrapper (callgrind); the skin law calls them 11 times per point update.
/// Deterministic: the same input gives the same bits on every run and thread count.

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace dermadyn::tensor {
namespace detail {

/// 2^(j/64), j = 0..63, from std::exp2 (correctly rounded in glibc).
inline const std::array<double, 64>& exp2_table() {
  static const std::array<double, 64> table = [] {
    std::array<double, 64> t{};
    for (int j = 0; j < 64; ++j) {
      t[static_cast<std::size_t>(j)] = std::exp2(j / 64.0);
    }
    return t;
  }();
  return table;
}

} // namespace detail

/// e^x for finite x; 0 below -745, +inf above 709.78. Reduction x = (64 m + j) ln2/64 + r,
/// |r| <= ln2/128, e^r by its Taylor polynomial of degree 6 (remainder < 4e-18).
inline double fast_exp(double x) {
  constexpr double kScale = 64.0 / 0.6931471805599453;
  // ln 2 / 64 split so that k * kLn2Hi is exact for |k| < 2^21 (fdlibm's ln2_hi / ln2_lo).
  constexpr double kLn2Hi = 6.93147180369123816490e-01 / 64.0;
  constexpr double kLn2Lo = 1.90821492927058770002e-10 / 64.0;
  constexpr double kShifter = 0x1.8p52; // adding and removing it rounds to an integer
  if (!(x > -745.0)) {
    return x != x ? x : 0.0;
  }
  if (x > 709.78) {
    return HUGE_VAL;
  }
  const double kd = (x * kScale + kShifter) - kShifter; // round(x * 64 / ln 2)
  const auto k = static_cast<std::int64_t>(kd);
  const double r = (x - kd * kLn2Hi) - kd * kLn2Lo;
  const double p =
      r + r * r * (1.0 / 2 + r * (1.0 / 6 + r * (1.0 / 24 + r * (1.0 / 120 + r * (1.0 / 720)))));
  const std::int64_t j = k & 63;
  const std::int64_t m = (k - j) / 64;
  const double t = detail::exp2_table()[static_cast<std::size_t>(j)];
  const double mantissa = t + t * p;
  // Scale by 2^m in two halves so that subnormal and large results stay exact.
  const std::int64_t m1 = m / 2;
  const std::int64_t m2 = m - m1;
  const double s1 = std::bit_cast<double>(static_cast<std::uint64_t>(m1 + 1023) << 52);
  const double s2 = std::bit_cast<double>(static_cast<std::uint64_t>(m2 + 1023) << 52);
  return mantissa * s1 * s2;
}

/// ln x for finite x > 0 (NaN for x < 0, -inf at 0). x = 2^e f with f in [sqrt(1/2), sqrt(2)),
/// ln f = 2 atanh(s), s = (f - 1)/(f + 1), |s| < 0.1716, by its series to s^21.
inline double fast_log(double x) {
  if (!(x > 0.0) || x == HUGE_VAL) {
    return x == 0.0 ? -HUGE_VAL : (x == HUGE_VAL ? x : std::nan(""));
  }
  constexpr double kLn2Hi = 6.93147180369123816490e-01; // fdlibm's split of ln 2
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  std::int64_t e = 0;
  if (bits < (std::uint64_t{1} << 52)) { // subnormal: normalise first
    x *= 0x1p54;
    bits = std::bit_cast<std::uint64_t>(x);
    e = -54;
  }
  // Offset the bits so that the exponent field counts from sqrt(1/2): f in [sqrt(1/2), sqrt(2)).
  constexpr std::uint64_t kOne = 0x3FF0000000000000u;
  constexpr std::uint64_t kSqrtHalf = 0x3FE6A09E667F3BCDu;
  const std::uint64_t shifted = bits + (kOne - kSqrtHalf);
  e += static_cast<std::int64_t>(shifted >> 52) - 0x3FF;
  const double f = std::bit_cast<double>((shifted & 0x000FFFFFFFFFFFFFu) + kSqrtHalf);
  const double s = (f - 1.0) / (f + 1.0);
  const double s2 = s * s;
  const double series =
      1.0 / 3 +
      s2 * (1.0 / 5 +
            s2 * (1.0 / 7 +
                  s2 * (1.0 / 9 +
                        s2 * (1.0 / 11 +
                              s2 * (1.0 / 13 +
                                    s2 * (1.0 / 15 +
                                          s2 * (1.0 / 17 + s2 * (1.0 / 19 + s2 / 21))))))));
  const double ed = static_cast<double>(e);
  const double two_s = 2.0 * s;
  return ed * kLn2Hi + (two_s + (two_s * s2 * series + ed * kLn2Lo));
}

} // namespace dermadyn::tensor
