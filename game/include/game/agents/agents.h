// Pedestrians (`agents:`): discs that walk from their start to each of their goals in turn at a
// preferred speed and decide their own velocity every tick by a behaviour (ORCA, social force,
// or none). To the robots they are moving obstacles like any other. A behaviour registers
// itself next to its code (RegisterAgentBehaviour) with its parameters as a settings table.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/geometry.h"
#include "engine/math.h"
#include "game/core/settings.h"
#include "game/world/trajectory.h"

namespace game {

/// One agent as the scenario describes it.
struct AgentSpec {
  engine::Vec2 start;
  std::vector<engine::Vec2> goals;  ///< at least one, visited in turn
  bool loop = false;                ///< after the last goal, back to the start and round again
  double radius = 0.3;              ///< m
  double preferredSpeed = 1.0;      ///< m/s
  std::string behaviour;            ///< a registered behaviour's name
  bool seesRobot = true;       ///< false: robots are not there for it (CrowdNav's invisible robot)
  ParameterValues parameters;  ///< the behaviour's table
  /// A replayed person's recorded track (behaviour `replay`): start is its first point, its one
  /// goal its last.
  std::optional<RecordedPath> track;

  friend bool operator==(const AgentSpec&, const AgentSpec&) = default;
};

/// A disc an agent reacts to: another agent, or a robot if the agent sees robots.
struct AgentNeighbour {
  engine::Vec2 position;
  engine::Vec2 velocity;
  double radius = 0.0;
  bool reacts = true;  ///< it avoids the agent in turn (another reactive agent, a robot)
};

/// Something the agent keeps off that is not a disc that walks: a scripted obstacle or the map.
struct AgentObstacle {
  const engine::Shape* shape = nullptr;
  engine::Pose2 pose;
  engine::Vec2 velocity;  ///< of its origin over the last tick
};

/// What an agent knows when it decides its velocity for the coming tick.
struct AgentInput {
  const AgentSpec* spec = nullptr;
  engine::Vec2 position;
  engine::Vec2 velocity;  ///< its velocity over the last tick (zero at the start)
  engine::Vec2 goal;      ///< the goal it walks to now
  double dt = 0.0;
  std::span<const AgentNeighbour> neighbours;
  std::span<const AgentObstacle> obstacles;
  /// The agent's parameters as its behaviour's `read` made them when it was placed or handed
  /// over (ParametersOf), so that a tick does not parse them again; null without `read`.
  const void* parameters = nullptr;
};

/// Makes the agent a replayed person following track: it starts at its first point, its one goal
/// is its last, and its preferred speed (what it walks at once handed over) is the track's mean,
/// or the default for a person who stands.
void FollowTrack(AgentSpec& agent, RecordedPath track);

/// The velocity an agent wants: toward the goal at the preferred speed, or at the speed that
/// would reach it in a second when that is less (so it settles on the goal instead of
/// overshooting it), as CrowdNav's ORCA humans do.
engine::Vec2 PreferredVelocity(const AgentInput& input);

/// How a behaviour without a velocity of its own (one that follows a script: a recorded track)
/// hands its agent to one that reacts, for the rest of the run.
struct AgentHandover {
  /// The behaviour it is handed to, as the agent's parameters say; empty: never.
  std::function<std::string(const ParameterValues&)> to;
  /// True if it is handed over in this state; the input's neighbours are the robots it sees.
  std::function<bool(const AgentInput&)> now;
};

/// What a replayed person may be handed to (`replay`'s parameter react, and the `pedestrians`
/// generator's): none, or the behaviour of that name.
inline const std::vector<std::pair<std::string, std::string>>& ReplayReactions() {
  static const std::vector<std::pair<std::string, std::string>> reactions = {
      {"none", "none"}, {"orca", "orca"}, {"social_force", "social_force"}};
  return reactions;
}

/// A replayed person handed to a behaviour that reacts walks toward where their recording has
/// them this long after now, s: with PreferredVelocity's "reach it within a second", on a clear
/// way that is their recorded velocity, and behind it they catch up at their preferred speed.
/// They leave once their recording has ended and they are within their radius of its end.
inline constexpr double kHandoverLookahead = 1.0;

/// One behaviour.
struct AgentBehaviourDescriptor {
  std::string name;
  std::string summary;  ///< one line for docs/settings.md and the editor
  std::vector<SettingSpec> parameters;
  /// The velocity over the coming tick; empty for a behaviour that does not react: it walks
  /// the straight lines between its goals at its preferred speed, a script that `prediction:
  /// oracle` can foresee.
  std::function<engine::Vec2(const AgentInput&)> velocity = {};
  /// For a behaviour without a velocity: how it may be handed to one that has (none: never).
  std::optional<AgentHandover> handover = {};
  /// Its agents follow a recorded track (`track`) instead of walking from start to goals.
  bool tracked = false;
  /// Reads an agent's parameters once into what `velocity` finds as input.parameters
  /// (ReadOnce(table)); empty: velocity reads input.spec->parameters itself.
  std::function<std::shared_ptr<const void>(const ParameterValues&)> read = {};
};

/// A descriptor's `read` for parameters that are a table's struct (ParameterTable<S>::Read).
template <class Table>
std::function<std::shared_ptr<const void>(const ParameterValues&)> ReadOnce(const Table& table) {
  return [&table](const ParameterValues& values) -> std::shared_ptr<const void> {
    return std::make_shared<const decltype(table.Read(values))>(table.Read(values));
  };
}

/// The struct S that `read` (ReadOnce of a table of S) made of the agent's parameters.
template <class S>
const S& ParametersOf(const AgentInput& input) {
  return *static_cast<const S*>(input.parameters);
}

/// Adds a behaviour (at static initialisation, in its own file). Returns true so it can
/// initialise a static. Two behaviours with one name are a programming error.
bool RegisterAgentBehaviour(AgentBehaviourDescriptor descriptor);

/// The registered behaviours' names, sorted.
std::vector<std::string> AgentBehaviourNames();

/// The behaviour of that name, or nullptr.
const AgentBehaviourDescriptor* FindAgentBehaviour(std::string_view name);

/// True if the agent decides its own velocity (its behaviour has one) or may be handed to a
/// behaviour that does: no script says where it will be.
bool AgentReacts(const AgentSpec& agent);

/// The behaviour the agent is handed to (AgentHandover), or nullptr if it never is.
const AgentBehaviourDescriptor* HandoverBehaviour(const AgentSpec& agent);

/// An agent counts as at a goal once its centre is within its radius of it (CrowdNav's test);
/// it then walks on to the next goal, if it has one.
inline bool AtGoal(engine::Vec2 position, engine::Vec2 goal, double radius) {
  return engine::Distance(position, goal) < radius;
}

}  // namespace game
