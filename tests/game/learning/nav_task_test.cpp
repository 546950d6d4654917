// Navigation as a learning task: observations, actions and rewards on cases worked out by hand,
// and the batch's determinism and autoreset.
#include "game/learning/nav_task.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "game/generators/generator.h"
#include "game/scenario/scenario.h"

namespace {

using game::NavActions;
using game::NavLayout;
using game::NavTask;
using game::NavTaskConfig;
using game::SceneSource;

std::shared_ptr<const SceneSource> Source(const std::string& yaml, bool endOnCollision = true) {
  auto source =
      std::make_shared<SceneSource>(SceneSource::List({game::ParseScenario(yaml, "task.yaml")}));
  source->Set({}, std::nullopt, endOnCollision);
  return source;
}

// A robot at (1, 2) heading +y (pi/2), its goal 3 m ahead; two discs, one 2 m to its right
// (world +x) and one 4 m behind it.
const char* kTwoDiscs = R"(
name: two_discs
dt: 0.25
duration: 10
robot: {start: {x: 1, y: 2, theta: 1.5707963267948966}, model: holonomic, radius: 0.3}
goal: {x: 1, y: 5, tolerance: 0.3}
obstacles:
  - {shape: circle, radius: 0.4, motion: {x: "1", y: "-2"}}
  - {shape: circle, radius: 0.3, motion: {x: "3", y: "2"}}
)";

TEST(NavTask, ObservesTheGoalAndTheNearestDiscsInTheRobotsFrameNearestFirstPaddedToK) {
  NavTaskConfig config;
  config.neighbours = 3;
  NavTask task(Source(kTwoDiscs), config);
  ASSERT_EQ(task.Layout().Size(), 9u + 6u * 3u);
  std::vector<float> obs(task.Layout().Size(), -7.0f);
  task.Seed(1);
  task.Reset(obs);
  // The goal (1, 5) - (1, 2) = (0, 3) in the world is 3 m straight ahead.
  EXPECT_NEAR(obs[NavLayout::kGoal], 3.0, 1e-6);
  EXPECT_NEAR(obs[NavLayout::kGoal + 1], 0.0, 1e-6);
  EXPECT_FLOAT_EQ(obs[NavLayout::kGoalDistance], 3.0f);
  EXPECT_FLOAT_EQ(obs[NavLayout::kVelocity], 0.0f);
  EXPECT_FLOAT_EQ(obs[NavLayout::kOmega], 0.0f);
  EXPECT_FLOAT_EQ(obs[NavLayout::kRadius], 0.3f);
  EXPECT_FLOAT_EQ(obs[NavLayout::kTopSpeed], 1.0f);  // no v_max: CrowdNav's v_pref
  EXPECT_FLOAT_EQ(obs[NavLayout::kTimeLeft], 10.0f);
  // Nearest first: the disc at (3, 2), gap 2 - 0.3 - 0.3 = 1.4, is 2 m to the right (y = -2);
  // the one at (1, -2), gap 4 - 0.4 - 0.3 = 3.3, is 4 m behind (x = -4).
  const float* first = obs.data() + NavLayout::kRobot;
  EXPECT_NEAR(first[0], 0.0, 1e-6);
  EXPECT_NEAR(first[1], -2.0, 1e-6);
  EXPECT_FLOAT_EQ(first[4], 0.3f);
  EXPECT_FLOAT_EQ(first[5], 1.0f);
  const float* second = first + NavLayout::kNeighbour;
  EXPECT_NEAR(second[0], -4.0, 1e-6);
  EXPECT_NEAR(second[1], 0.0, 1e-6);
  EXPECT_FLOAT_EQ(second[4], 0.4f);
  EXPECT_FLOAT_EQ(second[5], 1.0f);
  for (std::size_t i = 0; i < NavLayout::kNeighbour; ++i) EXPECT_EQ(second[6 + i], 0.0f);
  // Every value inside the bounds.
  for (std::size_t i = 0; i < obs.size(); ++i) {
    EXPECT_LE(task.Low()[i], obs[i]);
    EXPECT_GE(task.High()[i], obs[i]);
  }
}

// A continuous action of a holonomic robot is (vx, vy) in its frame over its top speed, cut to
// the top speed: (1, 1) heading +y is 1/sqrt 2 m/s ahead and as much to the left, that is
// (-0.7071, 0.7071) m/s in the world.
TEST(NavTask, AContinuousHolonomicActionIsAVelocityInTheRobotsFrameCutToTheTopSpeed) {
  NavTask task(Source(kTwoDiscs), {});
  std::vector<float> obs(task.Layout().Size());
  task.Seed(1);
  task.Reset(obs);
  const float action[] = {1.0f, 1.0f};
  const game::NavStep step = task.Step(action, obs);
  EXPECT_FALSE(step.terminated || step.truncated);
  const double h = std::sqrt(0.5);
  EXPECT_NEAR(obs[NavLayout::kVelocity], h, 1e-6);
  EXPECT_NEAR(obs[NavLayout::kVelocity + 1], h, 1e-6);
  const engine::Pose2 pose = task.World().Robot(task.World().Robots().front()).pose;
  EXPECT_NEAR(pose.x, 1.0 - h * 0.25, 1e-9);
  EXPECT_NEAR(pose.y, 2.0 + h * 0.25, 1e-9);
  // A robot that turns: (v, omega) = (a0 v_max, a1 omega_max).
  const char* turning = R"(
name: turning
dt: 0.25
duration: 10
robot: {start: {x: 0, y: 0, theta: 0}, radius: 0.1, limits: {v_max: 0.5, omega_max: 2.0}}
goal: {x: 5, y: 0}
obstacles: []
)";
  NavTask turner(Source(turning), {});
  std::vector<float> seen(turner.Layout().Size());
  turner.Seed(1);
  turner.Reset(seen);
  EXPECT_FLOAT_EQ(seen[NavLayout::kTopSpeed], 0.5f);
  const float half[] = {1.0f, -0.5f};
  turner.Step(half, seen);
  EXPECT_NEAR(seen[NavLayout::kVelocity], 0.5, 1e-6);
  EXPECT_NEAR(seen[NavLayout::kOmega], -1.0, 1e-6);
  const float nan[] = {NAN, 0.0f};
  EXPECT_THROW(turner.Step(nan, seen), std::invalid_argument);
}

// CrowdNav's 81 actions (cadrl.py, build_action_space): stop first, then for each of 16
// rotations the 5 speeds (e^(i/5) - 1) / (e - 1) v_pref, i = 1..5.
TEST(NavTask, DiscreteActionsAreCrowdNavs81) {
  NavTaskConfig config;
  config.actions = NavActions::Discrete;
  NavTask task(Source(kTwoDiscs), config);
  ASSERT_EQ(task.ActionCount(), 81u);
  std::vector<float> obs(task.Layout().Size());
  task.Seed(1);
  task.Reset(obs);
  // Action 5: rotation 0 (ahead), the fastest, v_pref = 1 m/s: 0.25 m ahead, +y in the world.
  const float five[] = {5.0f};
  task.Step(five, obs);
  const engine::Pose2 pose = task.World().Robot(task.World().Robots().front()).pose;
  EXPECT_NEAR(pose.x, 1.0, 1e-9);
  EXPECT_NEAR(pose.y, 2.25, 1e-9);
  // Action 6: rotation 2 pi / 16, the slowest: (e^0.2 - 1) / (e - 1) m/s.
  const float six[] = {6.0f};
  task.Step(six, obs);
  const double slowest = (std::exp(0.2) - 1.0) / (std::numbers::e - 1.0);
  EXPECT_NEAR(obs[NavLayout::kVelocity], slowest * std::cos(std::numbers::pi / 8), 1e-6);
  EXPECT_NEAR(obs[NavLayout::kVelocity + 1], slowest * std::sin(std::numbers::pi / 8), 1e-6);
  const float past[] = {81.0f}, between[] = {2.5f};
  EXPECT_THROW(task.Step(past, obs), std::invalid_argument);
  EXPECT_THROW(task.Step(between, obs), std::invalid_argument);
}

// Robot radius 0.3 at the origin, standing; a person of 0.3 with a gap of 0.1 walking away
// along +x: their closest over the step is at its start, 0.1 m, and CrowdNav's reward is
// (0.1 - 0.2) 0.5 0.25 = -0.0125. A disc that is not a person is no discomfort.
TEST(NavTask, DiscomfortIsCrowdNavsPenaltyOnTheClosestApproachToAPersonOverTheStep) {
  const char* person = R"(
name: person
dt: 0.25
duration: 10
robot: {start: {x: 0, y: 0, theta: 0}, model: holonomic, radius: 0.3}
goal: {x: -5, y: 0, tolerance: 0.3}
obstacles: []
agents:
  - {start: [0.7, 0], goal: [10, 0], radius: 0.3, preferred_speed: 0.2, behaviour: linear}
)";
  NavTask task(Source(person), {});
  std::vector<float> obs(task.Layout().Size());
  task.Seed(1);
  task.Reset(obs);
  const float still[] = {0.0f, 0.0f};
  EXPECT_NEAR(task.Step(still, obs).reward, -0.0125, 1e-12);
  // Next step the gap is 0.15 at its start: (0.15 - 0.2) 0.5 0.25.
  EXPECT_NEAR(task.Step(still, obs).reward, -0.00625, 1e-12);
  const char* disc = R"(
name: disc
dt: 0.25
duration: 10
robot: {start: {x: 0, y: 0, theta: 0}, model: holonomic, radius: 0.3}
goal: {x: -5, y: 0, tolerance: 0.3}
obstacles:
  - {shape: circle, radius: 0.3, motion: {x: "0.7", y: "0"}}
)";
  NavTask plain(Source(disc), {});
  plain.Seed(1);
  plain.Reset(obs);
  EXPECT_EQ(plain.Step(still, obs).reward, 0.0);
}

const char* kCorridor = R"(
name: ends
dt: 0.25
duration: 0.5
robot: {start: {x: 0, y: 0, theta: 0}, model: holonomic, radius: 0.3}
goal: {x: 0.3, y: 0, tolerance: 0.1}
obstacles:
  - {shape: circle, radius: 0.2, motion: {x: "0", y: "-0.7"}}
)";

TEST(NavTask, TheGoalACollisionAndTheTimeLimitEndEpisodesWithCrowdNavsRewards) {
  NavTask task(Source(kCorridor), {});
  std::vector<float> obs(task.Layout().Size());
  task.Seed(1);
  // 0.25 m toward the goal 0.3 m away: within 0.1 of it, a success worth 1.
  task.Reset(obs);
  const float ahead[] = {1.0f, 0.0f};
  game::NavStep step = task.Step(ahead, obs);
  EXPECT_TRUE(step.terminated);
  EXPECT_FALSE(step.truncated);
  EXPECT_EQ(step.reward, 1.0);
  EXPECT_EQ(task.End(), game::NavEnd::Success);
  EXPECT_THROW(task.Step(ahead, obs), std::invalid_argument);
  // Down into the disc 0.2 m below: a collision, -0.25.
  task.Reset(obs);
  const float down[] = {0.0f, -1.0f};
  step = task.Step(down, obs);
  EXPECT_TRUE(step.terminated);
  EXPECT_EQ(step.reward, -0.25);
  EXPECT_EQ(task.End(), game::NavEnd::Collision);
  // Standing still for the 0.5 s: truncated after two steps, the last worth 0.
  task.Reset(obs);
  const float still[] = {0.0f, 0.0f};
  EXPECT_FALSE(task.Step(still, obs).truncated);
  step = task.Step(still, obs);
  EXPECT_TRUE(step.truncated);
  EXPECT_FALSE(step.terminated);
  EXPECT_EQ(step.reward, 0.0);
  EXPECT_EQ(task.End(), game::NavEnd::Timeout);
  EXPECT_EQ(task.Steps(), 2u);
  // Where a contact does not end the episode, the step it begins on is penalised and the next,
  // still touching, is not; the episode is a collision when time is up.
  NavTask on(Source(kCorridor, false), {});
  on.Seed(1);
  on.Reset(obs);
  step = on.Step(down, obs);
  EXPECT_FALSE(step.terminated);
  EXPECT_EQ(step.reward, -0.25);
  step = on.Step(still, obs);
  EXPECT_TRUE(step.truncated);
  EXPECT_EQ(step.reward, 0.0);
  EXPECT_EQ(on.End(), game::NavEnd::Collision);
}

// CrowdNav's circle crossing drawn anew at every reset, random actions from a seeded engine.
std::shared_ptr<const SceneSource> CircleCrossing() {
  const game::GeneratorDescriptor& family = game::GeneratorOf("circle_crossing");
  auto source = std::make_shared<SceneSource>(
      SceneSource::Family(family, game::ParameterValues(family.parameters)));
  source->Set({}, game::RobotModel::Holonomic, true);
  return source;
}

struct Trace {
  std::vector<float> observations;
  std::vector<double> rewards;
  std::vector<bool> flags;
};

Trace RunBatch(std::size_t count, std::size_t threads, int steps) {
  game::NavBatch batch(CircleCrossing(), {}, count, threads);
  const std::size_t size = batch.Layout().Size();
  std::vector<std::uint64_t> seeds;
  for (std::size_t i = 0; i < count; ++i) seeds.push_back(100 + i);
  batch.Seed(seeds);
  std::vector<float> obs(count * size), actions(count * 2);
  std::vector<double> rewards(count);
  auto terminated = std::make_unique<bool[]>(count), truncated = std::make_unique<bool[]>(count);
  batch.Reset(obs);
  Trace trace;
  trace.observations = obs;
  game::Random random(7);
  for (int s = 0; s < steps; ++s) {
    for (float& a : actions) a = static_cast<float>(random.Uniform(-1.0, 1.0));
    batch.Step(actions, obs, rewards, {terminated.get(), count}, {truncated.get(), count});
    trace.observations.insert(trace.observations.end(), obs.begin(), obs.end());
    trace.rewards.insert(trace.rewards.end(), rewards.begin(), rewards.end());
    for (std::size_t i = 0; i < count; ++i) {
      trace.flags.push_back(terminated[i]);
      trace.flags.push_back(truncated[i]);
    }
  }
  return trace;
}

TEST(NavBatch, GivesTheSameArraysOnOneThreadAndOnSeveral) {
  const Trace one = RunBatch(6, 1, 150);
  const Trace two = RunBatch(6, 2, 150);
  const Trace three = RunBatch(6, 3, 150);
  EXPECT_EQ(one.observations, two.observations);
  EXPECT_EQ(one.rewards, two.rewards);
  EXPECT_EQ(one.flags, two.flags);
  EXPECT_EQ(one.observations, three.observations);
  // Some episodes ended on the way (150 steps of 0.25 s, 24 s a case at most).
  std::size_t ended = 0;
  for (bool flag : one.flags) ended += flag;
  EXPECT_GT(ended, 6u);
}

// An environment of the batch, run alone with the same seed and actions and reset as the batch
// resets it (the step after its episode ended, that step's action unread), goes the same way;
// the step after an end gives the next episode's first observation, reward 0 and no flag.
TEST(NavBatch, AnEnvironmentInTheBatchGoesAsItDoesAloneAndIsResetTheStepAfterItEnds) {
  const std::size_t count = 3, size = game::NavBatch(CircleCrossing(), {}, 1, 1).Layout().Size();
  const Trace batch = RunBatch(count, 2, 150);
  NavTask alone(CircleCrossing(), {});
  alone.Seed(101);  // environment 1's seed
  std::vector<float> obs(size);
  alone.Reset(obs);
  game::Random random(7);
  const auto row = [&](int s) { return batch.observations.data() + (s * count + 1) * size; };
  EXPECT_TRUE(std::equal(obs.begin(), obs.end(), row(0)));
  bool ended = false;
  int resets = 0;
  for (int s = 0; s < 150; ++s) {
    float actions[count * 2];
    for (float& a : actions) a = static_cast<float>(random.Uniform(-1.0, 1.0));
    double reward = 0.0;
    bool terminated = false, truncated = false;
    if (ended) {
      alone.Reset(obs);
      ++resets;
    } else {
      const game::NavStep step = alone.Step({actions + 2, 2}, obs);
      reward = step.reward, terminated = step.terminated, truncated = step.truncated;
    }
    ended = terminated || truncated;
    ASSERT_TRUE(std::equal(obs.begin(), obs.end(), row(s + 1))) << "step " << s;
    ASSERT_EQ(batch.rewards[s * count + 1], reward) << "step " << s;
    ASSERT_EQ(batch.flags[(s * count + 1) * 2], terminated) << "step " << s;
    ASSERT_EQ(batch.flags[(s * count + 1) * 2 + 1], truncated) << "step " << s;
  }
  EXPECT_GE(resets, 1);
}

// An expert (ORCA) with nothing in its way goes for the goal straight ahead at its top speed:
// (1, 0) as a continuous action, and as a discrete one the fastest ahead, index 5.
TEST(NavTask, TheExpertsActionIsWhatItsPlannerWouldCommandAsAnAction) {
  const char* open = R"(
name: open
dt: 0.25
duration: 10
robot: {start: {x: 0, y: 0, theta: 0.5}, model: holonomic, radius: 0.3, limits: {v_max: 1}}
goal: {x: 8.775825618903728, y: 4.79425538604203, tolerance: 0.3}
obstacles: []
planner: {orca: {preferred_speed: 1}}
)";
  NavTaskConfig config;
  config.expert = "orca";
  NavTask task(Source(open), config);
  std::vector<float> obs(task.Layout().Size()), action(2);
  task.Seed(1);
  task.Reset(obs);
  task.ExpertAction(action);
  EXPECT_NEAR(action[0], 1.0, 1e-6);
  EXPECT_NEAR(action[1], 0.0, 1e-6);
  config.actions = NavActions::Discrete;
  NavTask discrete(Source(open), config);
  discrete.Seed(1);
  discrete.Reset(obs);
  discrete.ExpertAction(action);
  EXPECT_EQ(action[0], 5.0f);
  NavTask none(Source(open), {});
  none.Seed(1);
  none.Reset(obs);
  EXPECT_THROW(none.ExpertAction(action), std::logic_error);
}

TEST(NavTask, RefusesWhatCannotBe) {
  NavTaskConfig config;
  config.lidar = true;
  EXPECT_THROW({ NavTask lidar(Source(kTwoDiscs), config); }, std::invalid_argument);
  EXPECT_THROW(SceneSource::List({}), std::invalid_argument);
  const game::GeneratorDescriptor& crowdnav = game::GeneratorOf("crowdnav");
  EXPECT_THROW(SceneSource::Family(crowdnav, game::ParameterValues(crowdnav.parameters)),
               std::invalid_argument);
  NavTask task(Source(kTwoDiscs), {});
  std::vector<float> obs(task.Layout().Size());
  const float still[] = {0.0f, 0.0f};
  EXPECT_THROW(task.Step(still, obs), std::logic_error);
}

}  // namespace
