// `linear`: straight from goal to goal at the preferred speed, reacting to nothing. Its path is
// a script (a waypoint path from the start through the goals), so an oracle can foresee it.
#include "game/agents/agents.h"

namespace game {
namespace {

[[maybe_unused]] const bool kRegistered = RegisterAgentBehaviour({
    "linear",
    "straight from goal to goal at the preferred speed; reacts to nothing",
    {},
});

}  // namespace
}  // namespace game
