// An agent behaviour that lives only in the test tree, made as docs/extending.md says: its own
// file with a parameter table and a registration. Its agents drift at a set velocity, whatever
// their goals, so that a test can work out where they are.
#include "game/agents/agents.h"
#include "game/core/settings_table.h"

namespace {

struct Drift {
  double vx = 0.5;  ///< m/s
  double vy = 0.0;  ///< m/s
};

const game::ParameterTable<Drift> kParameters({
    game::bind::Real<Drift>("vx", &Drift::vx, -10.0, 10.0, "velocity along x, m/s"),
    game::bind::Real<Drift>("vy", &Drift::vy, -10.0, 10.0, "velocity along y, m/s"),
});

[[maybe_unused]] const bool kRegistered = game::RegisterAgentBehaviour({
    "drift",
    "drifts at a set velocity (a test behaviour)",
    kParameters.Specs(),
    [](const game::AgentInput& input) {
      const Drift drift = kParameters.Read(input.spec->parameters);
      return engine::Vec2{drift.vx, drift.vy};
    },
});

}  // namespace
