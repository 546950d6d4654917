// Planner settings as text key-value pairs, so a recording carries the exact settings of its
// run (command-line overrides included) and a replay can restore them bit for bit.
#pragma once

#include <string>
#include <string_view>

#include "engine/recording.h"
#include "game/core/settings.h"
#include "game/planners/planner.h"

namespace game {

/// The settings of the blocks the planner reads, as ("planner.<key>", text) in its blocks'
/// order; an interval is two entries, KEY.lower and KEY.upper. Doubles round-trip exactly. A
/// setting added later (SettingSpec::addedLater) is left out at its default, so that a run with
/// the defaults records what it recorded before the setting existed.
engine::Metadata EncodePlannerSettings(const PlannerDescriptor& planner,
                                       const PlannerSettings& settings);

/// Sets settings from every "planner." entry of metadata, validated as a scenario's are (the
/// same limits and messages); every setting of the planner's blocks must be there, but one
/// added later, which is then its default. Entries of
/// other registered blocks are read too (recordings of format 1 hold every planner's). Throws
/// engine::InputError naming file for an unknown, missing or bad value.
void DecodePlannerSettings(const engine::Metadata& metadata, const std::string& file,
                           const PlannerDescriptor& planner, PlannerSettings& settings);

/// True if key is a setting entry ("planner....") of a block the planner does not read: it
/// does not determine the planner's runs.
bool IsOtherPlannersSetting(std::string_view key, const PlannerDescriptor& planner);

}  // namespace game
