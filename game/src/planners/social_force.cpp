// `social-force`: the social force robot CrowdNav++ compares against, step for step
// (game/agents/crowdnav_social_force.h). It is not Helbing and Molnar's model of the
// `social_force` agents (game/src/agents/social_force.cpp): no anisotropy, no look-ahead, a
// velocity rule rather than an acceleration's integral. It sees what SARL does (the discs about
// it; other shapes are blind spots), and a robot that turns tracks its velocity.
#include <vector>

#include "game/agents/crowdnav_social_force.h"
#include "game/planners/discs_in_sight.h"
#include "game/planners/orca.h"
#include "game/planners/planner.h"
#include "game/planners/shared_settings.h"

namespace game {
namespace {

// config.py (trained_models/SF_no_rand/configs), sf and robot.
struct SocialForceSettings {
  CrowdNavSocialForce force;    ///< sf.A, sf.B, sf.KI
  double preferredSpeed = 1.0;  ///< robot.v_pref, m/s
  double headingGain = 4.0;     ///< 1/s, omega = gain e_theta when tracking (ours, as ORCA's)
  RobotLimits fallback{INFINITY, 3.0, INFINITY, INFINITY, INFINITY};
};

using S = SocialForceSettings;
const SettingsTable<S> kSettings(
    "planner.social_force",
    {bind::Real<S>(
         "a", [](S& s) -> double& { return s.force.a; }, 0.0, 1e3,
         "A: the strength of a disc's push, m/s^2"),
     bind::Real<S>(
         "b", [](S& s) -> double& { return s.force.b; }, 0.0, 1e3,
         "B: the range of a disc's push, m", "", true),
     bind::Real<S>(
         "ki", [](S& s) -> double& { return s.force.ki; }, 0.0, 1e3,
         "KI: the inverse of the time taken to reach the preferred velocity, 1/s"),
     bind::Real<S>("preferred_speed", &S::preferredSpeed, 0.0, 1e6,
                   "v_pref: toward the goal at this speed, and never faster, m/s", "", true),
     bind::Real<S>("heading_gain", &S::headingGain, 0.0, 1e6,
                   "omega = gain e_theta when tracking, 1/s"),
     bind::FallbackLimit<S>("omega_max", &S::fallback, &RobotLimits::omegaMax, "omega, rad/s")});

class SocialForceBrain final : public Brain {
 public:
  explicit SocialForceBrain(const SocialForceSettings& settings) : m_settings(settings) {}

  BrainDecision Decide(const BrainInput& input) override {
    const SocialForceSettings& p = m_settings;
    const RobotLimits limits = input.limits.Or(p.fallback);
    const engine::Vec2 at = input.pose.Position();
    DiscsInSight(input, m_seen);
    m_discs.clear();
    for (const SeenDisc& disc : m_seen) m_discs.push_back({disc.position, disc.radius});
    // The velocity the rule relaxes from. CrowdNav++'s robot is holonomic and its velocity is
    // the action it took (agent.py, step), so for a holonomic robot it is the measured one. A
    // robot that turns only tracks the chosen velocity, its heading behind it: relaxing from
    // the measured velocity along that heading pulled the rule back to the heading every tick,
    // so that it turned at a fraction of its rate and circled goals to its side. The rule keeps
    // its own velocity instead, the last one chosen (zero at the start, as the robot's).
    const engine::Vec2 from =
        input.model == RobotModel::Holonomic ? input.velocity.Velocity(input.pose.theta) : m_chosen;
    const engine::Vec2 chosen = CrowdNavSocialForceVelocity(
        p.force, at, from, input.robotRadius, input.goal, p.preferredSpeed, m_discs, input.dt);
    m_chosen = chosen;
    BrainDecision decision;
    decision.twist = DriveVelocity(input, chosen, p.headingGain, limits.omegaMax);
    decision.values.Push(engine::Value::F64(chosen.x));
    decision.values.Push(engine::Value::F64(chosen.y));
    return decision;
  }

  /// The chosen velocity, centred on the robot (1 m/s drawn as 1 m).
  void Draw(BrainCanvas& canvas, const engine::Pose2& robot) const override {
    const engine::Vec2 arrow[] = {robot.Position(), robot.Position() + m_chosen};
    canvas.Path(arrow, {60, 160, 90, 255}, 3.5);
  }

 private:
  SocialForceSettings m_settings;
  std::vector<SeenDisc> m_seen;
  std::vector<PushingDisc> m_discs;
  engine::Vec2 m_chosen;
};

[[maybe_unused]] const bool kRegistered = RegisterPlanner({
    .variants = {{"social-force",
                  "social force as CrowdNav++'s robot runs it (social_force.py): pulled to "
                  "v_pref toward the goal, pushed off each disc exponentially in its gap, the "
                  "velocity cut to v_pref; taken by a holonomic robot and tracked otherwise",
                  {}}},
    .settingsBlocks = {"planner.social_force"},
    .values = {{"vx_chosen", engine::FieldType::F64, "chosen holonomic velocity, x, m/s", {}},
               {"vy_chosen", engine::FieldType::F64, "chosen holonomic velocity, y, m/s", {}}},
    .make = [](const PlannerContext& context) -> std::unique_ptr<Brain> {
      return std::make_unique<SocialForceBrain>(kSettings.Read(context.settings));
    },
    .models = {RobotModel::DifferentialDrive, RobotModel::Unicycle, RobotModel::Holonomic},
});

}  // namespace
}  // namespace game
