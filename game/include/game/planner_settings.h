// Planner settings as text key-value pairs, so a recording carries the exact settings of its
// run (command-line overrides included) and a replay can restore them bit for bit.
#pragma once

#include <string>

#include "engine/recording.h"
#include "game/scenario.h"

namespace game {

/// Every planner setting as ("planner.<key>", text); doubles round-trip exactly.
engine::Metadata EncodePlannerSettings(const PlannerSpec& planner);

/// Sets planner from metadata written by EncodePlannerSettings. Throws engine::InputError
/// naming file for a missing or malformed value.
void DecodePlannerSettings(const engine::Metadata& metadata, const std::string& file,
                           PlannerSpec& planner);

}  // namespace game
