// Charts: the numbers a box shows, worked out by hand, and where a bar is drawn.
#include "engine/chart.h"

#include <gtest/gtest.h>

namespace {

TEST(Chart, BoxOfOneToNineHasNoOutliers) {
  // Quartiles at positions 0.25 x 8 = 2, 4 and 6 of the sorted values: 3, 5, 7.
  const auto box = engine::SummariseBox({9, 1, 8, 2, 7, 3, 6, 4, 5});
  ASSERT_TRUE(box);
  EXPECT_EQ(box->q1, 3.0);
  EXPECT_EQ(box->median, 5.0);
  EXPECT_EQ(box->q3, 7.0);
  EXPECT_EQ(box->lowWhisker, 1.0);
  EXPECT_EQ(box->highWhisker, 9.0);
  EXPECT_TRUE(box->outliers.empty());
}

TEST(Chart, AFarValueIsAnOutlierAndTheWhiskerStopsBeforeIt) {
  // 1..9 and 100: positions 2.25, 4.5, 6.75 give 3.25, 5.5, 7.75; 1.5 IQR = 6.75, so the upper
  // fence is 14.5 and 100 is beyond it.
  const auto box = engine::SummariseBox({1, 2, 3, 4, 5, 6, 7, 8, 9, 100});
  ASSERT_TRUE(box);
  EXPECT_DOUBLE_EQ(box->q1, 3.25);
  EXPECT_DOUBLE_EQ(box->median, 5.5);
  EXPECT_DOUBLE_EQ(box->q3, 7.75);
  EXPECT_EQ(box->highWhisker, 9.0);
  ASSERT_EQ(box->outliers.size(), 1u);
  EXPECT_EQ(box->outliers[0], 100.0);
  EXPECT_FALSE(engine::SummariseBox({}));
}

TEST(Chart, ABarOfHalfFillsUpToHalfTheAxis) {
  // The plot is 300 pixels high from row 44; the first bar is centred at x = 78 + 48.
  const engine::Image image = engine::BarChart("t", "%", {{"a", 50.0, 50.0, 50.0}}, 100.0);
  EXPECT_EQ(image.width, 78 + 20 + 96);
  const engine::Colour fill{31, 119, 180};
  EXPECT_EQ(image.At(126 + 20, 44 + 300 - 40), fill);  // inside the bar
  EXPECT_EQ(image.At(126 + 20, 44 + 150 + 20), fill);  // just below its top at half height
  EXPECT_NE(image.At(126 + 20, 44 + 150 - 20), fill);  // above it
}

}  // namespace
