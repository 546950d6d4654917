// Planner descriptors: a planner says once, next to its code, what it is called, what it does,
// which settings it reads, whether it optimises, what it records each tick and how to make its
// brain. The scenario loader and writer, the command line, recordings, reports and the editor
// all read descriptors, so adding a planner is its own .h/.cpp pair plus one line in the
// planners list of game/CMakeLists.txt (see docs/extending.md).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/recording.h"
#include "game/core/settings.h"
#include "game/robot/brain.h"

namespace game {

struct Scenario;  // game/scenario/scenario.h

/// One value a planner records each tick (a column of recordings and `replay --csv`).
struct RecordedValue {
  std::string name;  ///< the column's name, e.g. "mode"
  engine::FieldType type = engine::FieldType::F64;
  std::string help;
  std::vector<std::string> labels = {};  ///< names of the codes 0, 1, ... of an I64 value, or empty
};

/// One name a planner answers to, e.g. Bug0's "bug0+" and "bug0-".
struct PlannerVariant {
  std::string name;
  std::string description;  ///< one line, for --help and the editor
  /// Its column in the paper's comparison (method §5, Tables II-IV); the planners that have one
  /// are what `experiment` runs by default, in this order.
  std::optional<int> paperTable = {};
};

/// What making a brain is given.
struct PlannerContext {
  const std::string& name;  ///< the variant asked for
  const PlannerSettings& settings;
  std::uint64_t seed;
};

/// What one tick of a planner can cost at most, for the work budget (game/world/work_budget.h).
struct WorkEstimate {
  double stepsPerTick = 1.0;  ///< robot steps simulated per tick, each measured against each body
  std::string terms =
      {};  ///< how that comes about, naming the settings ("planner.dbug0: population 20 x ...")
  std::string advice = {};  ///< what to lower to bring it down
};

/// Everything the rest of dbugsim knows of a planner.
struct PlannerDescriptor {
  std::vector<PlannerVariant> variants = {};
  /// Paths of the settings blocks it reads (SettingsBlock::path), in the order recordings
  /// list them; the blocks are registered by whoever owns them.
  std::vector<std::string> settingsBlocks = {};
  /// True if it runs an optimiser (reports then show its optimisations column).
  bool optimises = false;
  std::vector<RecordedValue> values = {};  ///< recorded each tick, in BrainDecision::values order
  /// Full key of the setting its seed defaults to ("planner.dbug0.seed"), or empty (seed 1).
  std::string seedSetting = {};
  std::function<std::unique_ptr<Brain>(const PlannerContext&)> make = {};
  /// The robot models it drives (docs/planners.md says how); a run of it on another is refused.
  std::vector<RobotModel> models = {RobotModel::DifferentialDrive, RobotModel::Unicycle};
  /// Its worst-case cost per tick of dt; empty for one step per tick (a planner that only
  /// reacts).
  std::function<WorkEstimate(const PlannerSettings&, double dt)> work = {};
};

/// Adds a descriptor (at static initialisation, next to the planner). Returns true so it can
/// initialise a static: `static const bool kRegistered = RegisterPlanner(...);`.
bool RegisterPlanner(PlannerDescriptor descriptor);

/// The settings blocks a run of the planner reads, in the order recordings list them: its own
/// (settingsBlocks), then those every planner reads (SettingsBlock::everyPlanner).
std::vector<std::string> SettingsBlocksOf(const PlannerDescriptor& planner);

/// The descriptor of a planner name, or nullptr.
const PlannerDescriptor* FindPlanner(std::string_view name);

/// The descriptor of a planner name. Throws std::invalid_argument naming the known ones.
const PlannerDescriptor& PlannerOf(std::string_view name);

/// The variant of a planner name; the name must be known.
const PlannerVariant& VariantOf(std::string_view name);

/// Every planner name, sorted.
std::vector<std::string> PlannerNames();

/// The planners of the paper's comparison, in its order (method §5).
std::vector<std::string> PaperPlanners();

/// True if the named planner runs an optimiser.
bool PlannerOptimises(std::string_view name);

/// True if the named planner drives robots of this model (its descriptor's models).
bool PlannerDrives(std::string_view planner, RobotModel model);

/// A planner as a benchmark names it: NAME, or NAME:MODEL for NAME driving a robot of that
/// model in every scene (`orca:holonomic`; WithRobotModel), so that one benchmark holds a
/// planner on two robots.
struct PlannerEntry {
  std::string planner;
  std::optional<RobotModel> model;
};
/// The entry text names, or a message saying what is wrong with it (an unknown planner or
/// model).
std::variant<PlannerEntry, std::string> ParsePlannerEntry(std::string_view text);

/// Refuses a run of the named planner on a scenario with a robot of a model it does not drive
/// (robot 1's, planner; or another robot's, with its own planner, PlannerOfRobot), from robot
/// index `from` (0: robot 1) on: throws engine::InputError naming the scenario's file, the
/// robot, its model and the planner.
void CheckPlannerDrives(const Scenario& scenario, std::string_view planner, std::size_t from = 0);

/// A new brain for the named planner with these settings and seed. Throws
/// std::invalid_argument for an unknown name.
std::unique_ptr<Brain> MakeBrain(std::string_view name, const PlannerSettings& settings,
                                 std::uint64_t seed);

/// The seed a run of the named planner takes when none is given.
std::uint64_t DefaultSeed(std::string_view name, const PlannerSettings& settings);

}  // namespace game
