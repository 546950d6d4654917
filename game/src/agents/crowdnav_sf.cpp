// `crowdnav_sf`: humans that move by CrowdNav++'s social force rule (config.py, humans.policy
// "social_force"; game/agents/crowdnav_social_force.h), pushed by every agent and robot they see
// as CrowdNav++'s humans are by the others' observable states; obstacles and the map play no
// part, as there are none in CrowdNav++.
#include <vector>

#include "game/agents/agents.h"
#include "game/agents/crowdnav_social_force.h"
#include "game/core/settings_table.h"

namespace game {
namespace {

using F = CrowdNavSocialForce;
const ParameterTable<F> kParameters({
    bind::Real<F>("a", &F::a, 0.0, 1e3, "A: the strength of another's push, m/s^2 (sf.A)"),
    bind::Real<F>("b", &F::b, 0.0, 1e3, "B: the range of another's push, m (sf.B)", "", true),
    bind::Real<F>("ki", &F::ki, 0.0, 1e3,
                  "KI: the inverse of the time taken to reach the preferred velocity, 1/s (sf.KI)"),
});

engine::Vec2 Velocity(const AgentInput& input) {
  std::vector<PushingDisc> discs;
  for (const AgentNeighbour& other : input.neighbours)
    discs.push_back({other.position, other.radius});
  return CrowdNavSocialForceVelocity(ParametersOf<F>(input), input.position, input.velocity,
                                     input.spec->radius, input.goal, input.spec->preferredSpeed,
                                     discs, input.dt);
}

[[maybe_unused]] const bool kRegistered = RegisterAgentBehaviour({
    .name = "crowdnav_sf",
    .summary =
        "CrowdNav++'s social force humans: pulled to the preferred velocity, pushed off the others "
        "exponentially in their gap (crowd_nav/policy/social_force.py)",
    .parameters = kParameters.Specs(),
    .velocity = Velocity,
    .read = ReadOnce(kParameters),
});

}  // namespace
}  // namespace game
