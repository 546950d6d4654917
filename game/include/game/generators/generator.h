// Scene generators: families of scenarios drawn from a seeded engine, each built as a Scenario
// and written by the one scenario writer as a standalone file that `run`, `experiment` and the
// editor load. A family registers itself next to its code (RegisterGenerator), with its
// parameters as a settings table.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/math.h"
#include "game/core/random.h"
#include "game/core/settings.h"
#include "game/scenario/scenario.h"

namespace game {

/// Parameters that are each valid but not together (speed_min above speed_max); what() says
/// which and why.
class GeneratorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One family of scenes.
struct GeneratorDescriptor {
  std::string name;
  std::string summary;  ///< one line for --help
  std::vector<SettingSpec> parameters;
  /// Scene `index` (0-based), its randomness all from random; its planner settings are the
  /// defaults but where the family sets them. Throws GeneratorError for parameters that do not
  /// go together.
  std::function<Scenario(const ParameterValues&, Random& random, int index)> make;
  /// The most work one scene can take, in elementary steps (grid cells visited, say); empty
  /// for a family whose scenes are cheap whatever the parameters.
  std::function<double(const ParameterValues&)> work = {};
  /// False for a family whose scenes come from seeds of their own (CrowdNav's cases): it
  /// ignores `random`, and `generate --seed` and a suite's `seed:` are refused for it.
  bool seeded = true;
};

/// The most work a `generate` may take without --no-work-budget: some hours of one core.
inline constexpr double kMaxGenerateWork = 1e13;

/// Adds a family (at static initialisation, in its own file). Returns true so it can initialise
/// a static. Two families with one name are a programming error.
bool RegisterGenerator(GeneratorDescriptor descriptor);

/// The registered families' names, sorted.
std::vector<std::string> GeneratorNames();

/// The family of that name (one of GeneratorNames()).
const GeneratorDescriptor& GeneratorOf(std::string_view name);

/// The seed of scene index of a batch drawn with seed: a SplitMix64 mix of both, so that a
/// scene does not depend on how many were asked for, and neighbouring seeds share no scenes.
std::uint64_t SceneSeed(std::uint64_t seed, int index);

/// Scene index (0-based) of count drawn by family with parameters and seed (of no account for
/// a family that is not seeded), as `dbugsim generate` writes it: a comment line saying how it
/// was made, then the family's scene as ScenarioToYaml
/// writes it with the planner settings that differ from their defaults (randomness from an
/// engine seeded with SceneSeed). path names it in messages. Throws GeneratorError for parameters
/// that do not go together, std::logic_error if the family made a scene that does not load or
/// starts the robot inside an obstacle (a bug in the family).
std::string GenerateScene(const GeneratorDescriptor& family, const ParameterValues& parameters,
                          std::uint64_t seed, int index, int count, const std::string& path);

/// A generated scene without obstacles: its name, dt 0.03 s, its duration and a robot limited
/// to 0.8 m/s (the shipped maps' limits) from start, heading along x, to goal (tolerance 0.05 m).
Scenario LimitedRobotScene(const std::string& name, double duration, engine::Vec2 start,
                           engine::Vec2 goal);

/// An obstacle of a family's: shape, moving as motion says. A shape that does not make one
/// (MakeShape's problem) is a bug in the family: std::logic_error.
ObstacleSpec ObstacleOf(const ShapeSpec& shape, Trajectory motion);

}  // namespace game
