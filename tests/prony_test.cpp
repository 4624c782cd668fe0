// Prony series: factors against their definitions, relaxation function, validation.
#include "material/prony.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace dermadyn::material {
namespace {

PronySeries average() {
  return PronySeries({{{0.043, 1e-4}, {0.314, 1e-3}, {0.240, 1e-2}, {0.277, 1e-1}, {0.0, 1.0}}});
}

TEST(Prony, LongTermWeightAndRelaxationFunction) {
  const PronySeries p = average();
  EXPECT_NEAR(p.g_infinity(), 0.126, 1e-15);
  EXPECT_DOUBLE_EQ(p.relaxation(0.0), 1.0);
  EXPECT_NEAR(p.relaxation(1.0e9), 0.126, 1e-15);
  const double t = 7.0;
  EXPECT_NEAR(p.relaxation(t),
              0.126 + 0.043 * std::exp(-1e-4 * t) + 0.314 * std::exp(-1e-3 * t) +
                  0.240 * std::exp(-1e-2 * t) + 0.277 * std::exp(-0.1 * t),
              1e-15);
}

TEST(Prony, FactorsMatchTheirDefinitionAndLimits) {
  const PronySeries p = average();
  const PronyFactors f = p.factors(3, 2.0);
  EXPECT_NEAR(f.decay, std::exp(-0.2), 1e-16);
  EXPECT_NEAR(f.weight, 0.277 * (1.0 - std::exp(-0.2)) / 0.2, 1e-16);
  const PronyFactors zero = p.factors(3, 0.0);
  EXPECT_EQ(zero.decay, 1.0);
  EXPECT_EQ(zero.weight, 0.277);
  const PronyFactors tiny = p.factors(1, 1.0e-9);
  EXPECT_NEAR(tiny.weight, 0.314 * (1.0 - 0.5e-12), 1e-16); // (1 - e^-x)/x = 1 - x/2 + ...
}

TEST(Prony, RefusesInvalidTerms) {
  EXPECT_THROW(PronySeries({{{0.6, 1.0}, {0.5, 2.0}}}), InvalidParameter); // sum > 1
  EXPECT_THROW(PronySeries({{{-0.1, 1.0}}}), InvalidParameter);
  EXPECT_THROW(PronySeries({{{0.1, -1.0}}}), InvalidParameter);
  EXPECT_THROW(PronySeries({{{0.1, 0.0}}}), InvalidParameter);
  EXPECT_NO_THROW(PronySeries({{{0.5, 1.0}, {0.5, 2.0}}}));
  EXPECT_NO_THROW(PronySeries({}));
  try {
    PronySeries({{{0.1, 1.0}, {0.2, -3.0}}});
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.key(), "prony.beta_per_s[1]");
    EXPECT_EQ(e.found(), "-3000");
  }
}

} // namespace
} // namespace dermadyn::material
