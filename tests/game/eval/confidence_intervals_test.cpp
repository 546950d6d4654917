// Confidence intervals against cases worked out by hand.
#include "game/eval/confidence_intervals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

TEST(Intervals, WilsonOfEightOfTenIsWorkedOutByHand) {
  // p = 0.8, z^2 / n = 0.384146, centre = (0.8 + 0.192073) / 1.384146 = 0.716740,
  // half = 1.959964 / 1.384146 x sqrt(0.016 + 0.009604) = 0.226576.
  const game::Interval interval = game::WilsonInterval(8, 10);
  EXPECT_NEAR(interval.lower, 0.490162, 1e-6);
  EXPECT_NEAR(interval.upper, 0.943317, 1e-6);
}

TEST(Intervals, WilsonAtTheEdgesStaysInsideZeroToOne) {
  // 0 of 10: centre = half = 0.192073 / 1.384146 = 0.138767: [0, 0.277533].
  const game::Interval none = game::WilsonInterval(0, 10);
  EXPECT_EQ(none.lower, 0.0);
  EXPECT_NEAR(none.upper, 0.277533, 1e-6);
  const game::Interval all = game::WilsonInterval(10, 10);
  EXPECT_NEAR(all.lower, 1.0 - 0.277533, 1e-6);
  EXPECT_NEAR(all.upper, 1.0, 1e-15);
  const game::Interval empty = game::WilsonInterval(0, 0);
  EXPECT_EQ(empty.lower, 0.0);
  EXPECT_EQ(empty.upper, 1.0);
  // 500 of 1000: centred on 0.5, half-width 1.96 sqrt(0.25 / 1000 + z^2 / 4e6) / (1 + z^2 / 1000).
  const game::Interval half = game::WilsonInterval(500, 1000);
  EXPECT_NEAR(half.upper - 0.5,
              1.959964 * std::sqrt(0.25 / 1000 + 3.841459 / 4e6) / (1 + 3.841459 / 1000), 1e-6);
  EXPECT_NEAR(0.5 - half.lower, half.upper - 0.5, 1e-15);
}

TEST(Intervals, BootstrapOfTwoValuesSpansThem) {
  // Means of two draws from {0, 1} are 0, 0.5 or 1 with chances 1/4, 1/2, 1/4: the 2.5 % and
  // 97.5 % quantiles are 0 and 1.
  const std::vector<double> values{0.0, 1.0};
  const game::Interval interval = game::BootstrapMeanInterval(values, 1);
  EXPECT_EQ(interval.lower, 0.0);
  EXPECT_EQ(interval.upper, 1.0);
}

TEST(Intervals, BootstrapOfOneInFourIsWorkedOutByHand) {
  // The mean of 4 draws from {0, 0, 0, 1} is k / 4, k ~ Binomial(4, 1/4): P(k <= 0) = 0.316,
  // P(k <= 2) = 0.949, P(k <= 3) = 0.996. So the 2.5 % quantile is 0 and the 97.5 % one 0.75.
  const std::vector<double> values{0.0, 0.0, 0.0, 1.0};
  const game::Interval interval = game::BootstrapMeanInterval(values, 7);
  EXPECT_EQ(interval.lower, 0.0);
  EXPECT_EQ(interval.upper, 0.75);
  // Seeded: the same seed gives the same interval.
  const game::Interval again = game::BootstrapMeanInterval(values, 7);
  EXPECT_EQ(again.lower, interval.lower);
  EXPECT_EQ(again.upper, interval.upper);
  // Identical values have no spread.
  const std::vector<double> same(5, 2.5);
  const game::Interval flat = game::BootstrapMeanInterval(same, 3);
  EXPECT_EQ(flat.lower, 2.5);
  EXPECT_EQ(flat.upper, 2.5);
}

}  // namespace
