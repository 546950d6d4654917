// A planner that lives only in the test tree: it turns toward the goal and drives at a set
// speed. It registers through the planner descriptor exactly as the real planners do, so the
// tests can show that a planner is its own file plus a line in a CMake list: loadable from
// YAML, overridable on the command line, recorded with its own column, replay-verified, in
// --help and in experiment tables.
#include <cmath>
#include <memory>

#include "engine/math.h"
#include "game/core/settings_table.h"
#include "game/planners/planner.h"

namespace {

struct StraightSettings {
  double speed = 0.3;  ///< m/s
};

const game::SettingsTable<StraightSettings> kSettings(
    "planner.straight",
    {game::bind::Real<StraightSettings>("speed", &StraightSettings::speed, 0.0, 10.0,
                                        "forward speed, m/s", "straight-speed")});

// omega = 2 e_theta, v = speed |cos e_theta|: a heading controller and nothing else.
class StraightBrain final : public game::Brain {
 public:
  explicit StraightBrain(double speed) : m_speed(speed) {}
  game::BrainDecision Decide(const game::BrainInput& input) override {
    const engine::Vec2 toGoal = input.goal - input.pose.Position();
    const double error = engine::WrapAngle(std::atan2(toGoal.y, toGoal.x) - input.pose.theta);
    game::BrainDecision decision;
    decision.twist = {m_speed * std::abs(std::cos(error)), 2.0 * error};
    decision.values.Push(engine::Value::F64(error));
    return decision;
  }

 private:
  double m_speed;
};

[[maybe_unused]] const bool kRegistered = game::RegisterPlanner({
    .variants = {{"straight",
                  "turns toward the goal and drives at a set speed (a test planner)",
                  {}}},
    .settingsBlocks = {"planner.straight"},
    .values = {{"heading_error_rad", engine::FieldType::F64, "goal bearing minus heading", {}}},
    .make = [](const game::PlannerContext& context) -> std::unique_ptr<game::Brain> {
      return std::make_unique<StraightBrain>(kSettings.Read(context.settings).speed);
    },
});

}  // namespace
