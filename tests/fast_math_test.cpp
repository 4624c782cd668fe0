// fast_exp and fast_log against glibc over the ranges the laws use and beyond; fast_cbrt
// against the x87 long-double cube root.
#include "tensor/fast_math.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace dermadyn::tensor {
namespace {

/// Distance in units in the last place.
double ulps(double a, double b) {
  if (a == b) {
    return 0.0;
  }
  return std::abs(a - b) / (std::nextafter(std::abs(b), HUGE_VAL) - std::abs(b));
}

TEST(FastMath, ExpWithinTwoUlp) {
  std::mt19937 rng(5);
  double worst = 0.0;
  for (const auto& [lo, hi] : {std::pair{-1.0, 1.0}, std::pair{-40.0, 40.0},
                               std::pair{-700.0, 700.0}, std::pair{-1e-12, 1e-12}}) {
    std::uniform_real_distribution<double> u(lo, hi);
    for (int i = 0; i < 200000; ++i) {
      const double x = u(rng);
      worst = std::max(worst, ulps(fast_exp(x), std::exp(x)));
    }
  }
  EXPECT_LE(worst, 2.0);
  EXPECT_EQ(fast_exp(0.0), 1.0);
  EXPECT_EQ(fast_exp(-800.0), 0.0);
  EXPECT_EQ(fast_exp(800.0), HUGE_VAL);
  EXPECT_LE(ulps(fast_exp(-744.0), std::exp(-744.0)), 1.0); // subnormal result
  EXPECT_TRUE(std::isnan(fast_exp(std::nan(""))));
}

TEST(FastMath, TableIsExp2) {
  for (int j = 0; j < 64; ++j) {
    EXPECT_EQ(detail::kExp2Table[static_cast<std::size_t>(j)], std::exp2(j / 64.0)) << j;
  }
}

TEST(FastMath, LogWithinTwoUlp) {
  std::mt19937 rng(6);
  double worst = 0.0;
  for (const auto& [lo, hi] : {std::pair{0.5, 2.0}, std::pair{0.999, 1.001},
                               std::pair{1e-300, 1e-290}, std::pair{1.0, 1e300}}) {
    std::uniform_real_distribution<double> u(lo, hi);
    for (int i = 0; i < 200000; ++i) {
      const double x = u(rng);
      worst = std::max(worst, ulps(fast_log(x), std::log(x)));
    }
  }
  EXPECT_LE(worst, 2.0);
  EXPECT_EQ(fast_log(1.0), 0.0);
  EXPECT_LE(ulps(fast_log(4.9e-320), std::log(4.9e-320)), 1.0); // subnormal input
  EXPECT_EQ(fast_log(0.0), -HUGE_VAL);
  EXPECT_TRUE(std::isnan(fast_log(-1.0)));
}

/// Distance of a from the long-double value b in units in the last place of the double nearest b.
double ulps_from(double a, long double b) {
  const auto nearest = static_cast<double>(b);
  const double ulp = std::nextafter(std::abs(nearest), HUGE_VAL) - std::abs(nearest);
  return static_cast<double>(std::fabs(static_cast<long double>(a) - b) / ulp);
}

TEST(FastMath, CubeRootWithinOneUlpNearOne) {
  static_assert(sizeof(long double) > sizeof(double), "the reference needs extended precision");
  std::mt19937 rng(7);
  double worst = 0.0;
  for (const auto& [lo, hi] : {std::pair{0.5, 2.0}, std::pair{0.999, 1.001},
                               std::pair{0.5, 0.5000001}, std::pair{1.9999999, 2.0}}) {
    std::uniform_real_distribution<double> u(lo, hi);
    for (int i = 0; i < 200000; ++i) {
      const double x = u(rng);
      ASSERT_TRUE(near_one_for_cube_root(x));
      worst = std::max(worst, ulps_from(fast_cbrt(x), cbrtl(static_cast<long double>(x))));
    }
  }
  EXPECT_LE(worst, 1.0);
  EXPECT_EQ(fast_cbrt(1.0), 1.0);
  EXPECT_EQ(fast_cbrt(0.5), cube_root_near_one(0.5));
  EXPECT_EQ(fast_cbrt(2.0), cube_root_near_one(2.0));
  EXPECT_LE(ulps_from(fast_cbrt(1.953125), 1.25L), 1.0); // 1.25^3
}

TEST(FastMath, CubeRootOutsideTheNearOneRangeIsGlibcs) {
  for (const double x : {1e-300, 0.125, 0.4999999, 2.0000001, 8.0, 27.0, 1e300}) {
    EXPECT_FALSE(near_one_for_cube_root(x)) << x;
    EXPECT_EQ(fast_cbrt(x), std::cbrt(x)) << x;
  }
  EXPECT_EQ(fast_cbrt(0.0), 0.0);
  EXPECT_TRUE(std::isnan(fast_cbrt(std::nan(""))));
}

} // namespace
} // namespace dermadyn::tensor
