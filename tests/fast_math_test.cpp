// fast_exp and fast_log against glibc over the ranges the laws use and beyond.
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

} // namespace
} // namespace dermadyn::tensor
