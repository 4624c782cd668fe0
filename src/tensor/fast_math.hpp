#pragma once
/// @file fast_math.hpp
/// Inline exp, log and cube root for the per-point law kernels, within 2 ulp of the correctly
/// rounded result (tests/fast_math_test.cpp), branch-light and free of errno handling so that the
/// compiler can inline and schedule them. glibc's exp/log cost about 65 instructions per call
/// through the errno wrapper (callgrind); the skin law calls them 11 times per point update.
/// Deterministic: the same input gives the same bits on every run and thread count.

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace dermadyn::tensor {
namespace detail {

/// 2^(j/64), j = 0..63, as printed (%a) from glibc's std::exp2, which rounds correctly; the
/// test checks every entry against std::exp2.
inline constexpr std::array<double, 64> kExp2Table{0x1p+0,
                                                   0x1.02c9a3e778061p+0,
                                                   0x1.059b0d3158574p+0,
                                                   0x1.0874518759bc8p+0,
                                                   0x1.0b5586cf9890fp+0,
                                                   0x1.0e3ec32d3d1a2p+0,
                                                   0x1.11301d0125b51p+0,
                                                   0x1.1429aaea92dep+0,
                                                   0x1.172b83c7d517bp+0,
                                                   0x1.1a35beb6fcb75p+0,
                                                   0x1.1d4873168b9aap+0,
                                                   0x1.2063b88628cd6p+0,
                                                   0x1.2387a6e756238p+0,
                                                   0x1.26b4565e27cddp+0,
                                                   0x1.29e9df51fdee1p+0,
                                                   0x1.2d285a6e4030bp+0,
                                                   0x1.306fe0a31b715p+0,
                                                   0x1.33c08b26416ffp+0,
                                                   0x1.371a7373aa9cbp+0,
                                                   0x1.3a7db34e59ff7p+0,
                                                   0x1.3dea64c123422p+0,
                                                   0x1.4160a21f72e2ap+0,
                                                   0x1.44e086061892dp+0,
                                                   0x1.486a2b5c13cdp+0,
                                                   0x1.4bfdad5362a27p+0,
                                                   0x1.4f9b2769d2ca7p+0,
                                                   0x1.5342b569d4f82p+0,
                                                   0x1.56f4736b527dap+0,
                                                   0x1.5ab07dd485429p+0,
                                                   0x1.5e76f15ad2148p+0,
                                                   0x1.6247eb03a5585p+0,
                                                   0x1.6623882552225p+0,
                                                   0x1.6a09e667f3bcdp+0,
                                                   0x1.6dfb23c651a2fp+0,
                                                   0x1.71f75e8ec5f74p+0,
                                                   0x1.75feb564267c9p+0,
                                                   0x1.7a11473eb0187p+0,
                                                   0x1.7e2f336cf4e62p+0,
                                                   0x1.82589994cce13p+0,
                                                   0x1.868d99b4492edp+0,
                                                   0x1.8ace5422aa0dbp+0,
                                                   0x1.8f1ae99157736p+0,
                                                   0x1.93737b0cdc5e5p+0,
                                                   0x1.97d829fde4e5p+0,
                                                   0x1.9c49182a3f09p+0,
                                                   0x1.a0c667b5de565p+0,
                                                   0x1.a5503b23e255dp+0,
                                                   0x1.a9e6b5579fdbfp+0,
                                                   0x1.ae89f995ad3adp+0,
                                                   0x1.b33a2b84f15fbp+0,
                                                   0x1.b7f76f2fb5e47p+0,
                                                   0x1.bcc1e904bc1d2p+0,
                                                   0x1.c199bdd85529cp+0,
                                                   0x1.c67f12e57d14bp+0,
                                                   0x1.cb720dcef9069p+0,
                                                   0x1.d072d4a07897cp+0,
                                                   0x1.d5818dcfba487p+0,
                                                   0x1.da9e603db3285p+0,
                                                   0x1.dfc97337b9b5fp+0,
                                                   0x1.e502ee78b3ff6p+0,
                                                   0x1.ea4afa2a490dap+0,
                                                   0x1.efa1bee615a27p+0,
                                                   0x1.f50765b6e454p+0,
                                                   0x1.fa7c1819e90d8p+0};

/// Integer-valued double of |k| < 2^51 from the bits of k (two's complement), exactly as
/// static_cast<double>(k): packed int64 conversions need AVX-512, the integer add does not.
[[gnu::always_inline]] inline double integer_to_double(std::int64_t k) {
  constexpr double kShifter = 0x1.8p52;
  return std::bit_cast<double>(static_cast<std::uint64_t>(k) +
                               std::bit_cast<std::uint64_t>(kShifter)) -
         kShifter;
}

/// ln of the normal positive double with these bits, plus e ln 2: x = 2^k f with f in
/// [sqrt(1/2), sqrt(2)), ln f = 2 atanh(s), s = (f - 1)/(f + 1), |s| < 0.1716, by its series to
/// s^21. No branches: fast_log's core and the packed log_in_range.
[[gnu::always_inline]] inline double log_of_normal(std::uint64_t bits, std::int64_t e) {
  constexpr double kLn2Hi = 6.93147180369123816490e-01; // fdlibm's split of ln 2
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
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
  const double ed = integer_to_double(e);
  const double two_s = 2.0 * s;
  return ed * kLn2Hi + (two_s + (two_s * s2 * series + ed * kLn2Lo));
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
  const double t = detail::kExp2Table[static_cast<std::size_t>(j)];
  const double mantissa = t + t * p;
  if (m > -1020) { // normal result: one exact scaling by 2^m
    return mantissa * std::bit_cast<double>(static_cast<std::uint64_t>(m + 1023) << 52);
  }
  // Subnormal result: scale in two halves so that neither factor underflows.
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
  std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  std::int64_t e = 0;
  if (bits < (std::uint64_t{1} << 52)) { // subnormal: normalise first
    x *= 0x1p54;
    bits = std::bit_cast<std::uint64_t>(x);
    e = -54;
  }
  return detail::log_of_normal(bits, e);
}

/// Cube root of x in [1/2, 2], branch-free so that a loop over lanes vectorises: one Halley
/// step from 1, (1 + 2x)/(2 + x) (relative error under 0.8 %), two more Halley steps
/// y (y^3 + 2x)/(2y^3 + x) (cubic convergence: below 1e-16), and a Newton correction
/// y - (y^3 - x)/(3y^2) on the rounding of the last. Within 1 ulp of the exact root
/// (tests/fast_math_test.cpp); glibc's cbrt differs from it by up to 3 ulp and costs a call
/// with frexp and ldexp.
[[gnu::always_inline]] inline double cube_root_near_one(double x) {
  double y = (1.0 + 2.0 * x) / (2.0 + x);
  for (int i = 0; i < 2; ++i) {
    const double y3 = y * y * y;
    y = y * (y3 + 2.0 * x) / (2.0 * y3 + x);
  }
  return y - (y * y * y - x) / (3.0 * y * y);
}

/// Whether cube_root_near_one takes x.
[[gnu::always_inline]] inline bool near_one_for_cube_root(double x) {
  return x >= 0.5 && x <= 2.0;
}

/// x^(1/3): cube_root_near_one in [1/2, 2], std::cbrt elsewhere.
inline double fast_cbrt(double x) {
  return near_one_for_cube_root(x) ? cube_root_near_one(x) : std::cbrt(x);
}

} // namespace dermadyn::tensor
