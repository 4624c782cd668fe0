// Error-controlled thinning of records (data/thin): every dropped sample within its channel's
// bound, holds thinned logarithmically, a straight ramp to its two ends, bad input refused.

#include "data/thin.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

namespace dermadyn::data {
namespace {

TEST(Thin, AStraightRampKeepsItsEnds) {
  std::vector<double> t, x;
  for (int i = 0; i <= 1000; ++i) {
    t.push_back(i);
    x.push_back(1.0 + 1e-3 * i);
  }
  EXPECT_EQ(thin(t, {{&x, 1e-9}}), (std::vector<std::size_t>{0, 1000}));
}

TEST(Thin, ARelaxationHoldKeepsEveryChannelWithinItsBoundAndThinsOutAsItSlows) {
  // A ramp to stretch 1.2 in 100 ms, then held 60 s, sampled at 5 kHz: the stress relaxes with
  // time constants of 10 ms, 1 s and 10 s (300,500 samples).
  std::vector<double> t, stretch, stress;
  for (std::size_t i = 0; i <= 300500; ++i) {
    const double ms = 0.2 * double(i);
    t.push_back(ms);
    stretch.push_back(1.0 + 0.2 * std::min(ms / 100.0, 1.0));
    const double h = std::max(ms - 100.0, 0.0);
    stress.push_back(std::min(ms / 100.0, 1.0) *
                     (0.4 + 0.3 * std::exp(-h / 10.0) + 0.2 * std::exp(-h / 1000.0) +
                      0.1 * std::exp(-h / 10000.0)));
  }
  const std::vector<std::size_t> kept = thin(t, {{&stretch, 1e-4}, {&stress, 1e-3}});
  EXPECT_LT(kept.size(), 300U) << "of 300,501";
  EXPECT_EQ(kept.front(), 0U);
  EXPECT_EQ(kept.back(), t.size() - 1);
  EXPECT_LE(thinning_error(t, stretch, kept), 1e-4);
  EXPECT_LE(thinning_error(t, stress, kept), 1e-3);
  EXPECT_GT(thinning_error(t, stress, kept), 1e-4); // it used the room it had
  // Spacing grows along the hold: the last gap is far wider than the first after the ramp.
  std::size_t first_hold = 0;
  while (t[kept[first_hold]] <= 100.0) {
    ++first_hold;
  }
  EXPECT_GT(t[kept.back()] - t[kept[kept.size() - 2]],
            50.0 * (t[kept[first_hold + 1]] - t[kept[first_hold]]));
}

TEST(Thin, RefusesBadInput) {
  const std::vector<double> t{0, 1, 1}, x{0, 1, 2}, shorter{0, 1};
  EXPECT_THROW((void)thin(t, {{&x, 1.0}}), std::invalid_argument);
  const std::vector<double> good{0, 1, 2};
  EXPECT_THROW((void)thin(good, {{&shorter, 1.0}}), std::invalid_argument);
  EXPECT_THROW((void)thin(good, {{&x, 0.0}}), std::invalid_argument);
}

} // namespace
} // namespace dermadyn::data
