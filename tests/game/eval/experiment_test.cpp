// Statistics of an experiment's columns.
#include "game/eval/experiment.h"

#include <gtest/gtest.h>

namespace {

TEST(Summarise, IdenticalValuesHaveNoSpread) {
  // 0.1 * 3 / 3 is not 0.1 in floating point; the statistics must not invent a spread from it.
  const game::Statistics stats = game::Summarise({0.1, 0.1, 0.1});
  EXPECT_EQ(stats.mean, 0.1);
  EXPECT_EQ(stats.std, 0.0);
  EXPECT_EQ(stats.min, 0.1);
  EXPECT_EQ(stats.max, 0.1);
}

TEST(Summarise, MeanAndSampleStandardDeviationByHand) {
  const game::Statistics stats = game::Summarise({1.0, 2.0, 3.0, 4.0});
  EXPECT_EQ(stats.count, 4u);
  EXPECT_DOUBLE_EQ(stats.mean, 2.5);
  EXPECT_DOUBLE_EQ(stats.std, std::sqrt(5.0 / 3.0));  // squares 2.25 + 0.25 + 0.25 + 2.25 over 3
  EXPECT_EQ(game::Summarise({}).count, 0u);
}

}  // namespace
