// What a dbugsim recording holds: one row per state of the robot's run, the scenario text,
// the planner, its settings and seed, so that a replay can re-simulate it bit for bit.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/recording.h"
#include "game/scenario.h"
#include "game/simulation.h"

namespace game {

/// Row k is the state at t_k = k dt: the robot's pose, the obstacles' poses and the contacts
/// of that state, and the command that took the robot there from state k - 1 (v, omega,
/// wheel speeds, Bug0 mode, parameters, whether DE ran, what it sensed at t_{k-1}). Row 0 has
/// no command: mode 0 and zeros. Modes: 0 none, 1 goal, 2 avoid.
std::vector<engine::Field> RecordingFields(std::size_t obstacles);

/// The row of the robot's current state.
std::vector<engine::Value> StateRow(Simulation& simulation, engine::Entity robot);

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

/// Rebuilds the run of a recording from its embedded scenario text and settings. Throws
/// engine::InputError naming file if the recording lacks them or they do not load.
ReplaySource ReplaySourceOf(const engine::Recording& recording, const std::string& file);

/// A run's rows as a recording holds them.
struct RecordedRows {
  std::vector<engine::Field> fields;
  std::vector<engine::Value> values;
};

/// Runs source again and returns its rows.
RecordedRows Resimulate(const ReplaySource& source);

/// Where a replay first differs from its recording.
struct Mismatch {
  std::size_t row = 0;
  std::string field;  ///< a field name, or "row count"
  std::string recorded;
  std::string replayed;
};

/// The first difference, bit for bit, between recorded rows and replayed ones.
std::optional<Mismatch> FirstMismatch(const engine::Recording& recording,
                                      const RecordedRows& replayed);

/// A value as text, as its field's type reads it (shortest exact form for doubles).
std::string FormatValue(const engine::Field& field, engine::Value value);

}  // namespace game
