// What a dbugsim recording holds: one row per state of the robot's run, the scenario text,
// the planner, its settings and seed, so that a replay can re-simulate it bit for bit.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/recording.h"
#include "game/planners/planner.h"
#include "game/scenario/scenario.h"
#include "game/world/simulation.h"

namespace game {

/// Row k is the state at t_k = k dt: the robot's pose, the obstacles' poses and the contacts
/// of that state, and the command that took the robot there from state k - 1 (v, omega as
/// commanded, or vx, vy for a holonomic robot; for a robot with limits also what it applied of
/// them; a differential drive robot's wheel speeds applied), the planner's recorded values of that
/// tick (its descriptor's `values`: Bug0's mode, s, g1, g2, optimised) and what the robot sensed at
/// t_{k-1}. Row 0 has no command.
std::vector<engine::Field> RecordingFields(const PlannerDescriptor& planner,
                                           const Scenario& scenario);

/// The names of a model's command columns: commanded, then applied ("v_mps", "omega_radps",
/// "v_applied_mps", "omega_applied_radps"; "vx_mps", ... for a holonomic robot).
struct CommandColumns {
  const char* first;
  const char* second;
  const char* firstApplied;
  const char* secondApplied;
};
CommandColumns CommandColumnsOf(RobotModel model);

/// The column saying whether obstacle k (from 0) is in the world in each state (1) or not (0),
/// which a recording has for an obstacle not always there (Trajectory::Comes: a recorded
/// person), after its pose.
std::string PresenceField(std::size_t k);

/// A global path in a recording's summary (planner.navigation): entry PlanKey(k) ("plan1", ...)
/// for the robot's k-th path (from 0), "ROW X0 Y0 X1 Y1 ..." (the first state that follows it,
/// PlannedPath::tick, then its points, exactly); ParsePlan reads it back, or gives none for text
/// that is not one.
std::string PlanKey(std::size_t k);
std::string FormatPlan(const PlannedPath& plan);
std::optional<PlannedPath> ParsePlan(std::string_view text);

/// The prefix of the columns and summary keys of the scenario's other robot k (from 1): robot
/// k + 1 of the run, "robot2_" for the first of them.
std::string OtherRobotPrefix(std::size_t k);

/// The row of the robot's current state.
std::vector<engine::Value> StateRow(const PlannerDescriptor& planner, Simulation& simulation,
                                    engine::Entity robot);

/// The scenario text a recording embeds: the file as the user wrote it when it loads to exactly
/// the scene that ran, otherwise the writer's YAML of that scene (edited in the editor, or with
/// command-line overrides), so a recording always holds what was run.
std::string EmbeddedScenarioText(const Scenario& scenario);

/// The header of a recording of scenario run with planner and seed.
engine::RecordingHeader MakeRecordingHeader(const Scenario& scenario, const std::string& planner,
                                            std::uint64_t seed);

/// The run's metrics as the recording's summary.
engine::Metadata SummaryOf(const RunResult& result);

/// What a recording needs to be run again.
struct ReplaySource {
  Scenario scenario;
  std::string planner;
  std::uint64_t seed = 0;
};

/// Rebuilds the run of a recording from its embedded scenario text and settings, validated as
/// a scenario's are (the same limits and messages). Throws engine::InputError naming file if
/// the recording lacks them or they do not load.
ReplaySource ReplaySourceOf(const engine::Recording& recording, const std::string& file,
                            const LoadOptions& options = {});

/// Reads a recording of a run: engine::ReadRecording, then the checks a run's rows allow even
/// when every checksum is valid: ticks 0, 1, 2, ... with none missing, repeated or out of
/// order, and a finished recording holding its summary's ticks + 1 rows.
engine::RecordingRead ReadRunRecording(const std::filesystem::path& path);

/// Those checks on a recording already read; the first problem, or nullopt.
std::optional<engine::InputError> CheckRunRows(const engine::Recording& recording,
                                               const std::string& file);

/// A run's rows as a recording holds them.
struct RecordedRows {
  std::vector<engine::Field> fields;
  std::vector<engine::Value> values;
};

/// A run made again: its rows and its result.
struct Replayed {
  RecordedRows rows;
  RunResult result;
};

/// Runs source again. observe, if given, sees each state as it is made.
Replayed Resimulate(const ReplaySource& source, const StateObserver& observe = {});

/// Where a replay first differs from its recording.
struct Mismatch {
  std::string place;  ///< "header", "tick N" or "summary"
  std::string field;  ///< a header key, a field name, "fields", "row count" or a summary key
  std::string recorded;
  std::string replayed;
};

/// The first difference between a recording and its replay: in the header (every entry but
/// scenario_path, which only says where the scenario was read from), the rows (bit for bit),
/// then the summary (every entry but exec_time_s).
std::optional<Mismatch> FirstMismatch(const engine::Recording& recording,
                                      const ReplaySource& source, const Replayed& replayed);

/// A value as text, as its field's type reads it (shortest exact form for doubles).
std::string FormatValue(const engine::Field& field, engine::Value value);

}  // namespace game
