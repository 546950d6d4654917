// CrowdNav's metrics of an episode (game/src/eval/crowdnav_metrics.cpp) on runs worked out by
// hand, and the pooled bootstrap they are reported with.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "game/eval/confidence_intervals.h"
#include "game/eval/episode.h"

namespace {

double Value(const game::EpisodeRecord& record, const std::string& key) {
  const auto& columns = game::MetricColumns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].key == key) return record[columns[i].metric].value_or(NAN);
  }
  ADD_FAILURE() << "no column " << key;
  return NAN;
}

// The `straight` test planner at 0.5 m/s drives the robot (radius 0.1) along y = 0 from the
// origin, 0.125 m a step of 0.25 s; an agent of radius 0.1 walks beside it at y = 0.35, as fast
// (a linear agent walks at its speed from the start). CrowdNav sees the agent at rest on the
// first step (its humans start at rest) and beside the robot with no relative motion after, so
// every step's dmin is 0.35 - 0.2 = 0.15 m: below 0.2, a step in danger.
game::Scenario Beside(double duration) {
  return game::ParseScenario(
      "name: beside\ndt: 0.25\nduration: " + std::to_string(duration) +
          "\nrobot: {start: {x: 0, y: 0, theta: 0}, radius: 0.1}\n"
          "goal: {x: 3, y: 0, tolerance: 0.1}\nobstacles: []\n"
          "agents:\n  - {start: [0, 0.35], goal: [50, 0.35], radius: 0.1, preferred_speed: 0.5, "
          "behaviour: linear}\n"
          "planner: {straight: {speed: 0.5}}\n",
      "beside.yaml");
}

// Sum over steps t of 0.9^(t dt v_pref) r_t (explorer.py), v_pref 1 m/s.
double Discounted(int t) { return std::pow(0.9, 0.25 * t); }

TEST(CrowdNavMetrics, ASuccessBesideAnAgentIsInDangerOnEveryStepButTheLast) {
  const game::EpisodeRecord record = game::RunEpisode(Beside(20), "straight", 1);
  // At x = 3.0 after 24 steps the robot is within its 0.1 m tolerance of the goal.
  ASSERT_EQ(record.outcome, game::Outcome::Success);
  EXPECT_EQ(Value(record, "crowdnav_steps"), 24.0);
  EXPECT_EQ(Value(record, "crowdnav_danger_steps"), 23.0);
  EXPECT_DOUBLE_EQ(Value(record, "crowdnav_danger_frequency"), 23.0 / 24.0);
  EXPECT_DOUBLE_EQ(Value(record, "crowdnav_danger_distance_m"), 0.15);
  // Each danger step's reward (dmin - 0.2) 0.5 dt = -0.00625, the last one the success's 1.
  double expected = Discounted(23) * 1.0;
  for (int t = 0; t < 23; ++t) expected += Discounted(t) * (0.15 - 0.2) * 0.5 * 0.25;
  EXPECT_NEAR(Value(record, "crowdnav_return"), expected, 1e-15);
}

TEST(CrowdNavMetrics, ATimeoutCountsTheWholeTimeLimitAsCrowdNavDoes) {
  // 2 s: 8 steps, all in danger; CrowdNav counts a timeout as its time limit, 1 s more than it
  // runs: 12 steps.
  const game::EpisodeRecord record = game::RunEpisode(Beside(2), "straight", 1);
  ASSERT_EQ(record.outcome, game::Outcome::Timeout);
  EXPECT_EQ(Value(record, "crowdnav_steps"), 12.0);
  EXPECT_EQ(Value(record, "crowdnav_danger_steps"), 8.0);
  EXPECT_DOUBLE_EQ(Value(record, "crowdnav_danger_frequency"), 8.0 / 12.0);
  double expected = 0.0;
  for (int t = 0; t < 8; ++t) expected += Discounted(t) * (0.15 - 0.2) * 0.5 * 0.25;
  EXPECT_NEAR(Value(record, "crowdnav_return"), expected, 1e-15);
}

TEST(CrowdNavMetrics, ASceneWithoutAgentsHasNone) {
  const game::Scenario empty = game::ParseScenario(
      "name: empty\ndt: 0.25\nduration: 20\nrobot: {start: {x: 0, y: 0}}\n"
      "goal: {x: 3, y: 0, tolerance: 0.1}\nobstacles: []\nplanner: {straight: {speed: 0.5}}\n",
      "empty.yaml");
  const game::EpisodeRecord record = game::RunEpisode(empty, "straight", 1);
  EXPECT_TRUE(std::isnan(Value(record, "crowdnav_return")));
  EXPECT_TRUE(std::isnan(Value(record, "crowdnav_danger_frequency")));
}

TEST(CrowdNavMetrics, APooledBootstrapLeavesOutResamplesThatWeighNothing) {
  // Every resample that weighs anything holds episode 0 (value 1): the pooled mean is 1 in each.
  const double values[] = {1.0, 0.0}, weights[] = {2.0, 0.0};
  const game::Interval one = game::BootstrapPooledInterval(values, weights, 7);
  EXPECT_EQ(one.lower, 1.0);
  EXPECT_EQ(one.upper, 1.0);
  // Two episodes of 1 danger step in 4 and 3 in 4: 4 / 8 pooled, with resamples between the
  // two episodes' own shares.
  const double shares[] = {0.25, 0.75}, steps[] = {4.0, 4.0};
  const game::Interval half = game::BootstrapPooledInterval(shares, steps, 7);
  EXPECT_EQ(half.lower, 0.25);
  EXPECT_EQ(half.upper, 0.75);
  const double none[] = {0.0};
  EXPECT_EQ(game::BootstrapPooledInterval(none, none, 7).upper, 0.0);
}

}  // namespace
