// Bug0 (method §2): the control law, its settings and the fixed-gain planners Bug0+ and Bug0-.
#include "game/planners/bug0.h"

#include <algorithm>
#include <numbers>

#include "engine/elementary.h"
#include "game/core/settings_table.h"

namespace game {

namespace {

using C = Bug0Config;
const SettingsTable<C> kPlannerSettings(
    "planner",
    {bind::Real<C>("d_min", &C::dMin, 1e-6, 1e6,
                   "below this d_obs, m, Bug0 follows the obstacle's contour (method §2)"),
     bind::Choice<C, engine::DistanceMode>(
         "obstacle_distance", &C::obstacleDistance,
         {{"centre", engine::DistanceMode::Centre}, {"surface", engine::DistanceMode::Surface}},
         "how d_obs is measured: centre to centre (method §2's reading) or surface to surface")});
const SettingsTable<C> kBug0Settings(
    "planner.bug0",
    {bind::Real<C>(
         "g1", [](C& c) -> double& { return c.gains.g1; }, 0.0, 1e6,
         "linear gain while following a contour, m/s (method §2; ours: the middle of D-Bug0's "
         "box)"),
     bind::Real<C>(
         "g2", [](C& c) -> double& { return c.gains.g2; }, 0.0, 1e6,
         "angular gain, 1/s (method §2; ours: the middle of D-Bug0's box)")});

std::unique_ptr<Brain> MakeBug0(const PlannerContext& context) {
  const Bug0Config config = Bug0ConfigFrom(context.settings);
  Bug0Params params = config.gains;
  params.side = context.name == "bug0+" ? +1 : -1;
  return std::make_unique<Bug0Brain>(params, config.dMin, config.obstacleDistance);
}

// Bug0 is deterministic: it takes the run's seed like every planner and ignores it.
[[maybe_unused]] const bool kRegistered = RegisterPlanner({
    .variants = {{"bug0+",
                  "Bug0 with fixed gains, passing obstacles on the left (s = +1; method §2)", 2},
                 {"bug0-",
                  "Bug0 with fixed gains, passing obstacles on the right (s = -1; method §2)", 3}},
    .settingsBlocks = Bug0SettingsBlocks(),
    .values = Bug0RecordedValues(),
    .make = MakeBug0,
});

}  // namespace

Bug0Command Bug0Law(const engine::Pose2& pose, engine::Vec2 goal, const Perception& nearest,
                    const Bug0Params& params, double dMin, double goalGainCap) {
  double thetaRef;
  double linearGain;
  Bug0Mode mode;
  if (nearest.distance > dMin) {
    const double dx = goal.x - pose.x;
    const double dy = goal.y - pose.y;
    thetaRef = engine::Atan2(dy, dx);
    // variable gain d_g / 2; std::min(x, infinity) is x to the bit
    linearGain = std::min(engine::Length({dx, dy}) / 2.0, goalGainCap);
    mode = Bug0Mode::Goal;
  } else {
    thetaRef = nearest.bearing + params.side * std::numbers::pi / 2.0;
    linearGain = params.g1;
    mode = Bug0Mode::Avoid;
  }
  const double error = engine::WrapAngle(thetaRef - pose.theta);
  return {{linearGain * std::abs(engine::Cos(error)), params.g2 * error}, mode};
}

Bug0Config Bug0ConfigFrom(const PlannerSettings& settings) {
  Bug0Config config = kPlannerSettings.Read(settings);
  kBug0Settings.ReadInto(settings, config);
  return config;
}

std::vector<std::string> Bug0SettingsBlocks() { return {"planner", "planner.bug0"}; }

std::vector<RecordedValue> Bug0RecordedValues() {
  using engine::FieldType;
  return {
      {"mode", FieldType::I64, "which branch of Algorithm 1 ran", {"none", "goal", "avoid"}},
      {"s", FieldType::I64, "avoidance side in use, +1 left, -1 right", {}},
      {"g1", FieldType::F64, "linear gain in use while avoiding, m/s", {}},
      {"g2", FieldType::F64, "angular gain in use, 1/s", {}},
      {"optimised", FieldType::I64, "1 if an optimisation ran on this tick", {"no", "yes"}},
  };
}

void RecordBug0(BrainDecision& decision, Bug0Mode mode, const Bug0Params& params) {
  decision.values.count = 0;
  decision.values.Push(engine::Value::I64(mode == Bug0Mode::Goal ? 1 : 2));
  decision.values.Push(engine::Value::I64(params.side));
  decision.values.Push(engine::Value::F64(params.g1));
  decision.values.Push(engine::Value::F64(params.g2));
  decision.values.Push(engine::Value::I64(decision.optimised ? 1 : 0));
}

Bug0Params Bug0ParamsOf(const BrainDecision& decision) {
  const auto& v = decision.values.values;
  return {static_cast<int>(v[1].AsI64()), v[2].AsF64(), v[3].AsF64()};
}

BrainDecision Bug0Brain::Decide(const BrainInput& input) {
  const Bug0Command command = Bug0Law(input.pose, input.goal, input.nearest, m_params, m_dMin);
  BrainDecision decision;
  decision.twist = command.twist;
  RecordBug0(decision, command.mode, m_params);
  return decision;
}

void DrawDMin(BrainCanvas& canvas, const engine::Pose2& robot, double dMin) {
  canvas.Circle(robot.Position(), dMin, {120, 120, 120, 140}, 1.0);
}

void Bug0Brain::Draw(BrainCanvas& canvas, const engine::Pose2& robot) const {
  DrawDMin(canvas, robot, m_dMin);
}

}  // namespace game
