// The structure-of-arrays batch update equals the per-point law bit for bit.
#include "material/material.hpp"
#include "material/qlv_ogden_damage_block.hpp"

#include <gtest/gtest.h>
#include <random>

namespace dermadyn::material {
namespace {

TEST(QlvOgdenDamageBlock, MatchesThePointLawBitForBit) {
  const Material m = builtin("skin-average-c");
  const auto& law = std::get<QlvOgdenDamage>(m);
  constexpr std::size_t kPoints = 64;
  QlvOgdenDamageBlock block(law, kPoints);
  std::vector<std::vector<double>> states(kPoints, law.state_layout().initial_state());
  std::vector<double> next(law.state_layout().size());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.08, 0.08);
  std::vector<tensor::Mat3> F(kPoints, tensor::Mat3::Identity());
  for (int step = 0; step < 10; ++step) {
    for (std::size_t i = 0; i < kPoints; ++i) {
      for (int k = 0; k < 9; ++k) {
        F[i](k / 3, k % 3) += u(rng) + (k % 4 == 0 ? 0.05 : 0.0);
        block.deformation_gradient[static_cast<std::size_t>(k)][i] = F[i](k / 3, k % 3);
      }
    }
    block.update(0.002);
    for (std::size_t i = 0; i < kPoints; ++i) {
      const Response r = law.update(F[i], 0.002, states[i], next);
      states[i] = next;
      EXPECT_EQ(block.cauchy_MPa[0][i], r.cauchy_MPa(0, 0));
      EXPECT_EQ(block.cauchy_MPa[5][i], r.cauchy_MPa(0, 1));
      EXPECT_EQ(block.damage[i], r.damage);
      EXPECT_EQ(block.wave_speed_mm_per_ms[i], r.wave_speed_mm_per_ms);
      const auto s = block.state(i);
      EXPECT_TRUE(std::equal(s.begin(), s.end(), states[i].begin()));
    }
  }
}

TEST(QlvOgdenDamageBlock, NamesTheInvertedPoint) {
  const Material m = builtin("skin-average");
  const auto& law = std::get<QlvOgdenDamage>(m);
  QlvOgdenDamageBlock block(law, 4);
  block.deformation_gradient[0][2] = -1.0;
  try {
    block.update(0.001);
    FAIL() << "expected std::domain_error";
  } catch (const std::domain_error& e) {
    EXPECT_NE(std::string(e.what()).find("point 2"), std::string::npos);
  }
}

} // namespace
} // namespace dermadyn::material

namespace dermadyn::material {
namespace {

TEST(StepFactors, SharedFactorsGiveTheSameBitsForEveryLaw) {
  const std::vector<Material> laws{
      builtin("skin-upper-c"),
      OgdenProny({"t", "test", 1e-3, {{{0.01, 8.0}, {-0.002, -4.0}}, 0.45}, {{{0.5, 1.0}}}}),
      LinearViscoelastic({"l", "test", 1e-3, 20.0, 1.0, 0.3, 0.1})};
  tensor::Mat3 F = tensor::Vec3(1.3, 0.9, 0.95).asDiagonal();
  F(0, 1) = 0.1;
  for (const Material& m : laws) {
    std::vector<double> s = state_layout(m).initial_state();
    std::vector<double> a = s;
    std::vector<double> b = s;
    const Response direct = update(m, F, 0.003, s, a);
    const Response shared = update(m, F, step_factors(m, 0.003), s, b);
    EXPECT_EQ(direct.cauchy_MPa, shared.cauchy_MPa) << law_key(m);
    EXPECT_EQ(a, b) << law_key(m);
  }
}

} // namespace
} // namespace dermadyn::material
