// SARL against CrowdNav's own code: tests/fixtures/sarl/cases.json holds joint states with what
// CrowdNav's rotate(), value network and predict() make of them (run in float64 by
// tools/crowdnav/export_sarl.py), and the actions worked out here by hand.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "engine/file_input.h"
#include "game/planners/sarl_network.h"

namespace {

const nlohmann::json& Cases() {
  static const nlohmann::json cases = nlohmann::json::parse(engine::ReadFileBounded(
      DBUGSIM_FIXTURES_DIR "/sarl/cases.json", 1u << 20, "SARL cases"))["cases"];
  return cases;
}

game::sarl::RobotState Robot(const nlohmann::json& r) {
  return {r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8]};
}

std::vector<game::sarl::HumanState> Humans(const nlohmann::json& humans) {
  std::vector<game::sarl::HumanState> result;
  for (const auto& h : humans) result.push_back({h[0], h[1], h[2], h[3], h[4]});
  return result;
}

// The built-in weights are the file the manifest describes, layer for layer as the network
// reads them (policy.config's [sarl] dimensions).
TEST(Sarl, TheShippedWeightsAreTheNetworksLayers) {
  const auto manifest = nlohmann::json::parse(engine::ReadFileBounded(
      DBUGSIM_SOURCE_DIR "/assets/models/sarl/rl_model.json", 1u << 16, "SARL manifest"));
  const std::vector<std::array<int, 2>> expected = {{13, 150},  {150, 100}, {100, 100}, {100, 50},
                                                    {200, 100}, {100, 100}, {100, 1},   {56, 150},
                                                    {150, 100}, {100, 100}, {100, 1}};
  ASSERT_EQ(manifest["layers"].size(), expected.size());
  std::size_t floats = 0;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(manifest["layers"][k]["inputs"].get<int>(), expected[k][0]) << k;
    EXPECT_EQ(manifest["layers"][k]["outputs"].get<int>(), expected[k][1]) << k;
    floats += static_cast<std::size_t>(expected[k][0] + 1) * expected[k][1];
  }
  EXPECT_EQ(std::filesystem::file_size(DBUGSIM_SOURCE_DIR "/assets/models/sarl/rl_model.f32"),
            4 * floats);
}

TEST(Sarl, TheRotatedFeaturesAreCrowdNavs) {
  ASSERT_EQ(Cases().size(), 24u);
  for (const auto& c : Cases()) {
    const auto robot = Robot(c["robot"]);
    const auto humans = Humans(c["humans"]);
    for (std::size_t k = 0; k < humans.size(); ++k) {
      const game::sarl::Features f = game::sarl::Rotate(robot, humans[k], true);
      for (std::size_t i = 0; i < f.size(); ++i) {
        EXPECT_NEAR(f[i], c["features"][k][i].get<double>(), 1e-12) << "feature " << i;
      }
    }
  }
}

TEST(Sarl, TheValueNetworkGivesTorchsValues) {
  for (const auto& c : Cases()) {
    const auto robot = Robot(c["robot"]);
    std::vector<game::sarl::Features> rows;
    for (const auto& h : Humans(c["humans"])) rows.push_back(game::sarl::Rotate(robot, h, true));
    EXPECT_NEAR(game::sarl::Value(rows), c["value"].get<double>(), 1e-9);
  }
}

TEST(Sarl, EachStateGetsCrowdNavsActionAndActionValues) {
  for (const auto& c : Cases()) {
    const auto decision = game::sarl::Decide(Robot(c["robot"]), Humans(c["humans"]), 0.25);
    ASSERT_EQ(decision.values.size(), 81u);
    for (std::size_t a = 0; a < 81; ++a) {
      EXPECT_NEAR(decision.values[a], c["action_values"][a].get<double>(), 1e-9) << "action " << a;
    }
    const auto action = game::sarl::HolonomicActions(1.0)[decision.action];
    EXPECT_EQ(decision.velocity.vx, action.vx);
    EXPECT_EQ(decision.velocity.vy, action.vy);
    EXPECT_NEAR(action.vx, c["action"][0].get<double>(), 1e-15);
    EXPECT_NEAR(action.vy, c["action"][1].get<double>(), 1e-15);
  }
}

// By hand: the slowest speed is (e^(1/5) - 1) / (e - 1) = 0.128851 of v_pref, the fastest
// v_pref itself; action 1 + 5k + i is speed i in direction 2 pi k / 16.
TEST(Sarl, TheActionsAreStopThenFiveSpeedsInSixteenDirections) {
  const auto actions = game::sarl::HolonomicActions(2.0);
  ASSERT_EQ(actions.size(), 81u);
  EXPECT_EQ(actions[0].vx, 0.0);
  EXPECT_EQ(actions[0].vy, 0.0);
  EXPECT_NEAR(actions[1].vx, 2.0 * 0.1288511, 1e-6);
  EXPECT_NEAR(actions[5].vx, 2.0, 1e-12);
  EXPECT_NEAR(actions[1 + 5 * 4 + 4].vy, 2.0, 1e-12);  // a quarter turn: straight up
  EXPECT_NEAR(actions[1 + 5 * 4 + 4].vx, 0.0, 1e-12);
}

// At the goal SARL stops without asking its network; a human it would touch whatever it does
// costs every action the collision penalty, and the rest of the value comes from the network.
TEST(Sarl, AtTheGoalItStopsAndACollisionCostsAQuarter) {
  game::sarl::RobotState robot;
  robot.px = 0.1;
  robot.gx = 0.0;
  robot.gy = 0.2;
  const std::vector<game::sarl::HumanState> far{{5.0, 5.0, 0.0, 0.0, 0.3}};
  const auto stop = game::sarl::Decide(robot, far, 0.25);
  EXPECT_EQ(stop.action, 0u);
  EXPECT_TRUE(stop.values.empty());
  robot = {};
  robot.gy = 4.0;
  const std::vector<game::sarl::HumanState> onTop{{0.0, 0.0, 0.0, 0.0, 0.3}};
  const auto crowded = game::sarl::Decide(robot, onTop, 0.25);
  const double discount = std::pow(0.9, 0.25);
  for (std::size_t a = 0; a < 81; ++a) {
    // No action takes the robot 0.6 m in a step (1 m/s x 0.25 s): every one collides.
    game::sarl::RobotState moved = robot;
    const auto v = game::sarl::HolonomicActions(1.0)[a];
    moved.px += 0.25 * v.vx;
    moved.py += 0.25 * v.vy;
    moved.vx = v.vx;
    moved.vy = v.vy;
    const game::sarl::Features row = game::sarl::Rotate(moved, onTop[0], true);
    EXPECT_NEAR(crowded.values[a], -0.25 + discount * game::sarl::Value({&row, 1}), 1e-12);
  }
}

}  // namespace
